// Open-loop boundary-condition blocks (svZeroDSolver equations).

#include "ZeroDBlockLibrary.h"

#include <cmath>

namespace vesselmorph::zerod
{

namespace
{

/// @brief FLOW: prescribed flow Q(t) at the node.
class FlowBC : public Block
{
public:
  FlowBC(const std::string& name, const ParameterReader& p, double period)
    : Block(name)
    , flow_(addParameter(p["Q"], period))
  {
  }
  int numberOfEquations() const override { return 1; }
  void assembleConstant(SparseSystem& s) override { s.F(eq_[0], var_[1]) = 1.0; }
  void assembleTime(SparseSystem& s, double) override { s.C(eq_[0]) = -param(flow_); }

private:
  int flow_;
};

/// @brief PRESSURE: prescribed pressure P(t) at the node.
class PressureBC : public Block
{
public:
  PressureBC(const std::string& name, const ParameterReader& p, double period)
    : Block(name)
    , pressure_(addParameter(p["P"], period))
  {
  }
  int numberOfEquations() const override { return 1; }
  void assembleConstant(SparseSystem& s) override { s.F(eq_[0], var_[0]) = 1.0; }
  void assembleTime(SparseSystem& s, double) override { s.C(eq_[0]) = -param(pressure_); }

private:
  int pressure_;
};

/// @brief RESISTANCE: P − R·Q − Pd = 0.
class ResistanceBC : public Block
{
public:
  ResistanceBC(const std::string& name, const ParameterReader& p, double period)
    : Block(name)
    , resistance_(addParameter(p["R"], period))
    , distalPressure_(addParameter(p["Pd"], period))
  {
  }
  int numberOfEquations() const override { return 1; }
  void assembleConstant(SparseSystem& s) override { s.F(eq_[0], var_[0]) = 1.0; }
  void assembleTime(SparseSystem& s, double) override
  {
    s.F(eq_[0], var_[1]) = -param(resistance_);
    s.C(eq_[0]) = -param(distalPressure_);
  }

private:
  int resistance_, distalPressure_;
};

/// @brief RCR Windkessel with internal capacitor pressure Pc:
///   P − Rp·Q − Pc = 0;   Rd·Q − Pc − Rd·C·dPc/dt + Pd = 0
/// The steady problem drops the capacitance, as svZeroDSolver does.
class WindkesselBC : public Block
{
public:
  WindkesselBC(const std::string& name, const ParameterReader& p, double period)
    : Block(name)
    , proximal_(addParameter(p["Rp"], period))
    , capacitance_(addParameter(p["C"], period))
    , distal_(addParameter(p["Rd"], period))
    , distalPressure_(addParameter(p["Pd"], period))
  {
  }
  int numberOfEquations() const override { return 2; }
  std::vector<std::string> internalVariableNames() const override { return { "pressure_c" }; }

  void setSteady(bool steady) override
  {
    Block::setSteady(steady);
    if (steady)
    {
      parameters_[capacitance_].setSteady(true, 0.0);
    }
  }

  void assembleConstant(SparseSystem& s) override
  {
    s.F(eq_[0], var_[0]) = 1.0;
    s.F(eq_[0], var_[2]) = -1.0;
    s.F(eq_[1], var_[2]) = -1.0;
  }

  void assembleTime(SparseSystem& s, double) override
  {
    s.E(eq_[1], var_[2]) = -param(distal_) * param(capacitance_);
    s.F(eq_[0], var_[1]) = -param(proximal_);
    s.F(eq_[1], var_[1]) = param(distal_);
    s.C(eq_[1]) = param(distalPressure_);
  }

private:
  int proximal_, capacitance_, distal_, distalPressure_;
};

/// @brief CORONARY (open loop): Ra – Ca – Ram – Cim(Pim) – Rv – Pv with internal
/// intramyocardial volume, written as svZeroDSolver does (equations scaled by Cim·Rv,
/// intramyocardial pressure relative to its initial value). CORONARY_VAR_RES varies Ram
/// over the cycle.
class OpenLoopCoronaryBC : public Block
{
public:
  OpenLoopCoronaryBC(const std::string& name, const ParameterReader& p, double period,
    bool variableResistance)
    : Block(name)
    , period_(period)
    , variableResistance_(variableResistance)
    , ra_(addParameter(p["Ra1"], period))
    , rv_(addParameter(p["Rv1"], period))
    , ca_(addParameter(p["Ca"], period))
    , cim_(addParameter(p["Cc"], period))
    , pim_(addParameter(p["Pim"], period))
    , pv_(addParameter(p["P_v"], period))
  {
    if (variableResistance_)
    {
      ramMin_ = addParameter(p["Ra2_min"], period);
      ramMax_ = addParameter(p["Ra2_max"], period);
      contraction_ = addParameter(p["T_vc"], period);
      relaxation_ = addParameter(p["T_vr"], period);
    }
    else
    {
      ram_ = addParameter(p["Ra2"], period);
    }
  }

  int numberOfEquations() const override { return 2; }
  std::vector<std::string> internalVariableNames() const override { return { "volume_im" }; }

  void assembleConstant(SparseSystem& s) override
  {
    const double Ra = param(ra_);
    const double Rv = param(rv_);
    const double Ca = param(ca_);
    const double Cim = param(cim_);
    if (steady_)
    {
      s.F(eq_[0], var_[2]) = 1.0;
      s.F(eq_[1], var_[0]) = -1.0;
      s.F(eq_[1], var_[1]) = Ra + microvascularResistance(0.0) + Rv;
      return;
    }
    s.F(eq_[0], var_[1]) = Cim * Rv;
    s.F(eq_[0], var_[2]) = -1.0;
    s.F(eq_[1], var_[0]) = Cim * Rv;
    s.F(eq_[1], var_[1]) = -Cim * Rv * Ra;
    s.E(eq_[0], var_[0]) = -Ca * Cim * Rv;
    s.E(eq_[0], var_[1]) = Ra * Ca * Cim * Rv;
    s.E(eq_[0], var_[2]) = -Cim * Rv;
  }

  void assembleTime(SparseSystem& s, double time) override
  {
    const double Pv = param(pv_);
    if (steady_)
    {
      s.C(eq_[1]) = Pv;
      return;
    }
    const double Ram = microvascularResistance(time);
    const double Rv = param(rv_);
    const double Cim = param(cim_);
    const double Pim = param(pim_);
    s.C(eq_[0]) = Cim * (-Pim + Pv + initialPim_ - initialCimPressure_);
    s.C(eq_[1]) = Ram * Cim * Pv - Cim * (Rv + Ram) * (Pim + initialCimPressure_ - initialPim_);
    s.F(eq_[1], var_[2]) = -(Rv + Ram);
    s.E(eq_[1], var_[2]) = -Cim * Rv * Ram;
  }

  void setupInitialState(const Eigen::VectorXd& y, const Eigen::VectorXd& ydot) override
  {
    const double Ra = param(ra_);
    const double pressureCa = y[var_[0]] - Ra * y[var_[1]];
    const double pressureCaRate = ydot[var_[0]] - Ra * ydot[var_[1]];
    const double flowRam = y[var_[1]] - param(ca_) * pressureCaRate;
    initialCimPressure_ = pressureCa - microvascularResistance(0.0) * flowRam;
    initialPim_ = param(pim_);
  }

private:
  double microvascularResistance(double time) const
  {
    if (!variableResistance_)
    {
      return param(ram_);
    }
    // Ram(t) interpolates sqrt(Ram) between min and max with a contraction/relaxation cosine.
    const double tCycle = std::fmod(time, period_);
    const double Tvc = param(contraction_);
    const double Tvr = param(relaxation_);
    double activation = 0.0;
    if (tCycle <= Tvc)
    {
      activation = 0.5 * (1.0 - std::cos(M_PI * tCycle / Tvc));
    }
    else if (tCycle <= Tvc + Tvr)
    {
      activation = 0.5 * (1.0 + std::cos(M_PI * (tCycle - Tvc) / Tvr));
    }
    const double sqrtMin = std::sqrt(param(ramMin_));
    const double sqrtMax = std::sqrt(param(ramMax_));
    const double sqrtRam = sqrtMin + (sqrtMax - sqrtMin) * activation;
    return sqrtRam * sqrtRam;
  }

  double period_;
  bool variableResistance_;
  int ra_, rv_, ca_, cim_, pim_, pv_;
  int ram_ = -1, ramMin_ = -1, ramMax_ = -1, contraction_ = -1, relaxation_ = -1;
  double initialCimPressure_ = 0.0;
  double initialPim_ = 0.0;
};

} // namespace

std::unique_ptr<Block> createBoundaryBlock(
  const std::string& type, const std::string& name, const ParameterReader& p, double period)
{
  if (type == "FLOW")
    return std::make_unique<FlowBC>(name, p, period);
  if (type == "PRESSURE")
    return std::make_unique<PressureBC>(name, p, period);
  if (type == "RESISTANCE")
    return std::make_unique<ResistanceBC>(name, p, period);
  if (type == "RCR")
    return std::make_unique<WindkesselBC>(name, p, period);
  if (type == "CORONARY")
    return std::make_unique<OpenLoopCoronaryBC>(name, p, period, false);
  if (type == "CORONARY_VAR_RES")
    return std::make_unique<OpenLoopCoronaryBC>(name, p, period, true);
  return nullptr;
}

} // namespace vesselmorph::zerod
