#pragma once
// Time integration of a 0D model (svZeroDSolver-compatible generalized-α + Newton).

#include "ZeroDModel.h"

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace vesselmorph::zerod
{

/**
 * @brief Solution of a 0D simulation: every variable at every output time, plus which
 * variables are each vessel's inlet/outlet flow and pressure.
 *
 * Column j of `y`/`ydot` is the state at `times[j]`. Variables are named as svZeroDSolver
 * names them: "flow:<upstream>:<downstream>", "pressure:<upstream>:<downstream>" for the
 * node between two blocks, "<internal>:<block>" for internal variables ("pressure_c:OUT").
 */
struct Result
{
  /// @brief Variable indices of a vessel-like block's inlet and outlet node.
  struct VesselVariables
  {
    std::string name;
    int flowIn;
    int flowOut;
    int pressureIn;
    int pressureOut;
  };

  std::vector<double> times;
  std::vector<std::string> variableNames;
  Eigen::MatrixXd y;
  Eigen::MatrixXd ydot;
  std::vector<VesselVariables> vessels;

  /// Output options the model asked for (used by writeCsv).
  bool meanOnly = false;
  bool variableBased = false;
  bool derivative = false;

  /// Cardiac period and number of simulated cycles (after cycle-to-cycle extension).
  double cardiacPeriod = 0.0;
  int simulatedCycles = 0;
  /// False if `use_cycle_to_cycle_error` was requested but the cap means still changed by more
  /// than `sim_cycle_to_cycle_percent_error` after 10× the requested cycles (at least 100).
  bool cycleToCycleConverged = true;

  /// Index of a variable by name, or -1.
  int variableIndex(const std::string& name) const;
  /// Vessel entry by name, or nullptr.
  const VesselVariables* findVessel(const std::string& name) const;
};

/**
 * @brief Runs the simulation described by `model` (validated first).
 *
 * Generalized-α (Jansen, Whiting & Hulbert 2000) with svZeroDSolver's coefficients, Newton
 * iterations on the fixed-pattern sparse system, optional steady initial solve, output of the
 * last or all cycles and cycle-to-cycle convergence control.
 * @throws InputError for an invalid model, SolverError if the solve fails.
 */
Result solve(const Model& model);

} // namespace vesselmorph::zerod
