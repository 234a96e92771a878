#pragma once
// The 0D blocks (internal to the solver): each contributes equations to
// E(y)·ẏ + F(y)·y + c(y,t) = 0 exactly as svZeroDSolver's block of the same name.

#include "ZeroDModel.h"
#include "ZeroDSparseSystem.h"

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <vector>

namespace vesselmorph::zerod
{

/**
 * @brief A block parameter's current value: a constant or a periodic, piecewise-linear time
 * series, with svZeroDSolver's steady mode (the arithmetic mean of the samples).
 */
class Parameter
{
public:
  Parameter(const ParameterValue& input, double cardiacPeriod);

  /// Re-evaluates the current value at `time` (the mean in steady mode).
  void update(double time);
  double value() const { return current_; }

  /// Steady mode: the mean of the series, or `steadyOverride` if given (capacitances → 0).
  void setSteady(bool steady, std::optional<double> steadyOverride = std::nullopt);

private:
  double evaluate(double time) const;

  std::vector<double> times_;
  std::vector<double> values_;
  double period_;
  bool periodic_;
  double mean_;
  bool steady_ = false;
  std::optional<double> steadyOverride_;
  double current_;
};

/**
 * @brief Base of all 0D blocks: connected to nodes (each a pressure and a flow variable),
 * owning internal variables and equations.
 *
 * Variable order inside a block: (P, Q) of each inlet node, (P, Q) of each outlet node, then
 * the internal variables (svZeroDSolver's order).
 */
class Block
{
public:
  explicit Block(std::string name);
  virtual ~Block() = default;

  const std::string& name() const { return name_; }

  std::vector<int> inletNodes;
  std::vector<int> outletNodes;

  virtual int numberOfEquations() const = 0;
  virtual std::vector<std::string> internalVariableNames() const { return {}; }
  /// Global indices of the block's variables (see class comment) and equations.
  void assignDofs(std::vector<int> variables, std::vector<int> equations);

  /// Re-evaluates all time-dependent parameters.
  void updateParameters(double time);
  /// Switches to svZeroDSolver's steady problem (mean inputs, modified equations).
  virtual void setSteady(bool steady);

  virtual void assembleConstant(SparseSystem&) {}
  virtual void assembleTime(SparseSystem&, double /*time*/) {}
  /// Solution-dependent (nonlinear) terms and their Jacobians; only if hasSolutionTerms().
  virtual void assembleSolution(SparseSystem&, const Eigen::VectorXd& /*y*/,
    const Eigen::VectorXd& /*ydot*/)
  {
  }
  virtual bool hasSolutionTerms() const { return false; }
  /// True for discontinuous (switching) solution terms such as diode valves.
  virtual bool switches() const { return false; }
  /// Adjusts the previous Newton iterate before the increment is added (closed heart valves).
  virtual void postSolve(Eigen::VectorXd& /*y*/) {}
  /// Parameters derived from the initial state (open-loop coronary).
  virtual void setupInitialState(const Eigen::VectorXd& /*y*/, const Eigen::VectorXd& /*ydot*/) {}

protected:
  int addParameter(const ParameterValue& input, double cardiacPeriod);
  double param(int id) const { return parameters_[id].value(); }

  std::vector<int> var_;
  std::vector<int> eq_;
  std::vector<Parameter> parameters_;
  bool steady_ = false;

private:
  std::string name_;
};

/// Connects closed-loop coronary blocks to the heart's ventricle pressures (after DOF setup).
void linkClosedLoopCoronaries(const std::vector<std::unique_ptr<Block>>& blocks);

/// Creates the block implementing svZeroDSolver type `type`, or throws InputError.
std::unique_ptr<Block> createBlock(const std::string& type, const std::string& name,
  const ParameterMap& parameters, const std::optional<ActivationFunction>& activation,
  double cardiacPeriod);

} // namespace vesselmorph::zerod
