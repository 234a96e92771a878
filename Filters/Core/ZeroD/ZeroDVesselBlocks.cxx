// Vessel and junction blocks (svZeroDSolver equations).

#include "ZeroDBlockLibrary.h"

#include <algorithm>
#include <cmath>

namespace vesselmorph::zerod
{

namespace
{

double sign(double x)
{
  return (0.0 < x) - (x < 0.0);
}

/// @brief svZeroDSolver BloodVessel: R, C, L and a stenosis term S·|Q_in|·Q_in.
///   P_in − P_out − (R + S|Q_in|)·Q_in − L·dQ_out/dt = 0
///   Q_in − Q_out − C·dP_in/dt + C·(R + 2S|Q_in|)·dQ_in/dt = 0
class BloodVessel : public Block
{
public:
  BloodVessel(const std::string& name, const ParameterReader& p, double period)
    : Block(name)
    , resistance_(addParameter(p["R_poiseuille"], period))
    , capacitance_(addParameter(p["C"], period))
    , inductance_(addParameter(p["L"], period))
    , stenosis_(addParameter(p["stenosis_coefficient"], period))
  {
  }

  int numberOfEquations() const override { return 2; }
  bool hasSolutionTerms() const override { return param(stenosis_) != 0.0; }

  void assembleConstant(SparseSystem& s) override
  {
    const double R = param(resistance_);
    const double C = param(capacitance_);
    s.E(eq_[0], var_[Q_OUT]) = -param(inductance_);
    s.E(eq_[1], var_[P_IN]) = -C;
    s.E(eq_[1], var_[Q_IN]) = C * R;
    s.F(eq_[0], var_[P_IN]) = 1.0;
    s.F(eq_[0], var_[Q_IN]) = -R;
    s.F(eq_[0], var_[P_OUT]) = -1.0;
    s.F(eq_[1], var_[Q_IN]) = 1.0;
    s.F(eq_[1], var_[Q_OUT]) = -1.0;
  }

  void assembleSolution(
    SparseSystem& s, const Eigen::VectorXd& y, const Eigen::VectorXd& ydot) override
  {
    const double C = param(capacitance_);
    const double S = param(stenosis_);
    const double q = y[var_[Q_IN]];
    const double dq = ydot[var_[Q_IN]];
    s.C(eq_[0]) = -S * std::abs(q) * q;
    s.C(eq_[1]) = 2.0 * C * S * std::abs(q) * dq;
    s.dCdy(eq_[0], var_[Q_IN]) = -2.0 * S * std::abs(q);
    s.dCdy(eq_[1], var_[Q_IN]) = 2.0 * C * S * sign(q) * dq;
    s.dCdydot(eq_[1], var_[Q_IN]) = 2.0 * C * S * std::abs(q);
  }

private:
  int resistance_, capacitance_, inductance_, stenosis_;
};

/// @brief svZeroDSolver BloodVesselCRL: capacitor at the inlet, then R, stenosis and L.
///   P_in − P_out − (R + S|Q_out|)·Q_out − L·dQ_out/dt = 0
///   Q_in − Q_out − C·dP_in/dt = 0
class BloodVesselCRL : public Block
{
public:
  BloodVesselCRL(const std::string& name, const ParameterReader& p, double period)
    : Block(name)
    , resistance_(addParameter(p["R_poiseuille"], period))
    , capacitance_(addParameter(p["C"], period))
    , inductance_(addParameter(p["L"], period))
    , stenosis_(addParameter(p["stenosis_coefficient"], period))
  {
  }

  int numberOfEquations() const override { return 2; }
  bool hasSolutionTerms() const override { return param(stenosis_) != 0.0; }

  void assembleConstant(SparseSystem& s) override
  {
    s.E(eq_[0], var_[Q_OUT]) = -param(inductance_);
    s.E(eq_[1], var_[P_IN]) = -param(capacitance_);
    s.F(eq_[0], var_[P_IN]) = 1.0;
    s.F(eq_[0], var_[Q_OUT]) = -param(resistance_);
    s.F(eq_[0], var_[P_OUT]) = -1.0;
    s.F(eq_[1], var_[Q_IN]) = 1.0;
    s.F(eq_[1], var_[Q_OUT]) = -1.0;
  }

  void assembleSolution(SparseSystem& s, const Eigen::VectorXd& y, const Eigen::VectorXd&) override
  {
    const double S = param(stenosis_);
    const double q = y[var_[Q_OUT]];
    s.C(eq_[0]) = -S * std::abs(q) * q;
    s.dCdy(eq_[0], var_[Q_OUT]) = -2.0 * S * std::abs(q);
  }

private:
  int resistance_, capacitance_, inductance_, stenosis_;
};

/// @brief NORMAL_JUNCTION: all pressures equal, inflows sum to outflows.
class NormalJunction : public Block
{
public:
  using Block::Block;

  int numberOfEquations() const override
  {
    return static_cast<int>(inletNodes.size() + outletNodes.size());
  }

  void assembleConstant(SparseSystem& s) override
  {
    const int ports = numberOfEquations();
    const int inlets = static_cast<int>(inletNodes.size());
    for (int i = 0; i + 1 < ports; ++i)
    {
      s.F(eq_[i], var_[0]) = 1.0;
      s.F(eq_[i], var_[2 * i + 2]) = -1.0;
    }
    for (int port = 0; port < ports; ++port)
    {
      s.F(eq_[ports - 1], var_[2 * port + 1]) = port < inlets ? 1.0 : -1.0;
    }
  }
};

/// @brief BloodVesselJunction: one inlet; per outlet i a resistance, inductance and stenosis.
///   Q_in − Σ Q_i = 0;   P_in − P_i − (R_i + S_i|Q_i|)·Q_i − L_i·dQ_i/dt = 0
class BloodVesselJunction : public Block
{
public:
  BloodVesselJunction(const std::string& name, const ParameterReader& p)
    : Block(name)
    , resistances_(p["R_poiseuille"].values)
    , inductances_(p["L"].values)
    , stenoses_(p["stenosis_coefficient"].values)
  {
  }

  int numberOfEquations() const override { return static_cast<int>(outletNodes.size()) + 1; }
  bool hasSolutionTerms() const override
  {
    return std::any_of(stenoses_.begin(), stenoses_.end(), [](double s) { return s != 0.0; });
  }

  void assembleConstant(SparseSystem& s) override
  {
    s.F(eq_[0], var_[Q_IN]) = 1.0;
    for (size_t i = 0; i < outletNodes.size(); ++i)
    {
      const int pOut = var_[2 + 2 * i];
      const int qOut = var_[3 + 2 * i];
      s.F(eq_[0], qOut) = -1.0;
      s.F(eq_[i + 1], var_[P_IN]) = 1.0;
      s.F(eq_[i + 1], pOut) = -1.0;
      s.F(eq_[i + 1], qOut) = -resistances_[i];
      s.E(eq_[i + 1], qOut) = -inductances_[i];
    }
  }

  void assembleSolution(SparseSystem& s, const Eigen::VectorXd& y, const Eigen::VectorXd&) override
  {
    for (size_t i = 0; i < outletNodes.size(); ++i)
    {
      const int qOut = var_[3 + 2 * i];
      const double q = y[qOut];
      s.C(eq_[i + 1]) = -stenoses_[i] * std::abs(q) * q;
      s.dCdy(eq_[i + 1], qOut) = -2.0 * stenoses_[i] * std::abs(q);
    }
  }

private:
  std::vector<double> resistances_, inductances_, stenoses_;
};

/// @brief resistive_junction: every port connects through its own resistance to a common
/// internal pressure; inflows sum to outflows.
class ResistiveJunction : public Block
{
public:
  ResistiveJunction(const std::string& name, const ParameterReader& p)
    : Block(name)
    , resistances_(p["R"].values)
  {
  }

  int numberOfEquations() const override
  {
    return static_cast<int>(inletNodes.size() + outletNodes.size()) + 1;
  }
  std::vector<std::string> internalVariableNames() const override { return { "pressure_c" }; }

  void assembleConstant(SparseSystem& s) override
  {
    const int ports = numberOfEquations() - 1;
    const int inlets = static_cast<int>(inletNodes.size());
    const int centre = var_.back();
    for (int i = 0; i < ports; ++i)
    {
      const double direction = i < inlets ? 1.0 : -1.0;
      s.F(eq_[i], var_[2 * i]) = direction;
      s.F(eq_[i], var_[2 * i + 1]) = -resistances_[i];
      s.F(eq_[i], centre) = -direction;
      s.F(eq_[ports], var_[2 * i + 1]) = direction;
    }
  }

private:
  std::vector<double> resistances_;
};


/// @brief BloodVesselRC: pulmonary-style RC, Cp·dP_in/dt + (P_in − P_out)/Rpd − Q_in = 0,
/// Q_in = Q_out.
class BloodVesselRC : public Block
{
public:
  BloodVesselRC(const std::string& name, const ParameterReader& p, double period)
    : Block(name)
    , resistance_(addParameter(p["Rpd"], period))
    , capacitance_(addParameter(p["Cp"], period))
  {
  }

  int numberOfEquations() const override { return 2; }

  void assembleConstant(SparseSystem& s) override
  {
    const double conductance = 1.0 / param(resistance_);
    s.E(eq_[0], var_[P_IN]) = param(capacitance_);
    s.F(eq_[0], var_[P_IN]) = conductance;
    s.F(eq_[0], var_[Q_IN]) = -1.0;
    s.F(eq_[0], var_[P_OUT]) = -conductance;
    s.F(eq_[1], var_[Q_IN]) = 1.0;
    s.F(eq_[1], var_[Q_OUT]) = -1.0;
  }

private:
  int resistance_, capacitance_;
};

} // namespace

std::unique_ptr<Block> createVesselBlock(
  const std::string& type, const std::string& name, const ParameterReader& p, double period)
{
  if (type == "BloodVessel")
    return std::make_unique<BloodVessel>(name, p, period);
  if (type == "BloodVesselCRL")
    return std::make_unique<BloodVesselCRL>(name, p, period);
  if (type == "BloodVesselRC")
    return std::make_unique<BloodVesselRC>(name, p, period);
  if (type == "NORMAL_JUNCTION")
    return std::make_unique<NormalJunction>(name);
  if (type == "BloodVesselJunction")
    return std::make_unique<BloodVesselJunction>(name, p);
  if (type == "resistive_junction")
    return std::make_unique<ResistiveJunction>(name, p);
  return nullptr;
}

} // namespace vesselmorph::zerod
