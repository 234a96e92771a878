// Closed-loop heart, its boundary conditions, valves and chambers (svZeroDSolver equations).

#include "ZeroDBlockLibrary.h"

#include <algorithm>
#include <cmath>

namespace vesselmorph::zerod
{

namespace
{

/// @brief ValveTanh: resistance varying smoothly between Rmin (open) and Rmax (closed),
///   P_in − P_out − ½(Rmax+Rmin)·Q − ½(Rmax−Rmin)·Q·tanh(k(P_out−P_in)) = 0,  Q_in = Q_out,
/// with an internal valve status ½(1 + tanh(k(P_out−P_in))).
class ValveTanh : public Block
{
public:
  ValveTanh(const std::string& name, const ParameterReader& p, double period)
    : Block(name)
    , rMax_(addParameter(p["Rmax"], period))
    , rMin_(addParameter(p["Rmin"], period))
    , steepness_(addParameter(p["Steepness"], period))
  {
  }

  int numberOfEquations() const override { return 3; }
  std::vector<std::string> internalVariableNames() const override { return { "valve_status" }; }
  bool hasSolutionTerms() const override { return true; }

  void assembleConstant(SparseSystem& s) override
  {
    s.F(eq_[0], var_[P_IN]) = 1.0;
    s.F(eq_[0], var_[P_OUT]) = -1.0;
    s.F(eq_[0], var_[Q_IN]) = -0.5 * (param(rMax_) + param(rMin_));
    s.F(eq_[1], var_[Q_IN]) = 1.0;
    s.F(eq_[1], var_[Q_OUT]) = -1.0;
    s.F(eq_[2], var_[4]) = 1.0;
  }

  void assembleSolution(SparseSystem& s, const Eigen::VectorXd& y, const Eigen::VectorXd&) override
  {
    const double pIn = y[var_[P_IN]];
    const double pOut = y[var_[P_OUT]];
    const double q = y[var_[Q_IN]];
    const double dR = param(rMax_) - param(rMin_);
    const double k = param(steepness_);
    const double closing = std::tanh(k * (pOut - pIn));
    const double closingSlope = k * (1.0 - closing * closing);
    s.C(eq_[0]) = -0.5 * q * dR * closing;
    s.C(eq_[2]) = -0.5 * (1.0 + closing);
    s.dCdy(eq_[0], var_[P_IN]) = 0.5 * q * dR * closingSlope;
    s.dCdy(eq_[0], var_[Q_IN]) = -0.5 * dR * closing;
    s.dCdy(eq_[0], var_[P_OUT]) = -0.5 * q * dR * closingSlope;
    s.dCdy(eq_[2], var_[P_IN]) = 0.5 * closingSlope;
    s.dCdy(eq_[2], var_[P_OUT]) = -0.5 * closingSlope;
  }

private:
  int rMax_, rMin_, steepness_;
};

/// @brief PiecewiseValve: resistance Rmin when P_in > P_out, Rmax otherwise; Q_in = Q_out.
class PiecewiseValve : public Block
{
public:
  PiecewiseValve(const std::string& name, const ParameterReader& p, double period)
    : Block(name)
    , rMax_(addParameter(p["Rmax"], period))
    , rMin_(addParameter(p["Rmin"], period))
  {
  }

  int numberOfEquations() const override { return 2; }
  bool hasSolutionTerms() const override { return true; }
  bool switches() const override { return true; }

  void assembleConstant(SparseSystem& s) override
  {
    s.F(eq_[0], var_[P_IN]) = 1.0;
    s.F(eq_[0], var_[P_OUT]) = -1.0;
    s.F(eq_[1], var_[Q_IN]) = 1.0;
    s.F(eq_[1], var_[Q_OUT]) = -1.0;
  }

  void assembleSolution(SparseSystem& s, const Eigen::VectorXd& y, const Eigen::VectorXd&) override
  {
    const bool open = y[var_[P_OUT]] < y[var_[P_IN]];
    s.F(eq_[0], var_[Q_IN]) = -(open ? param(rMin_) : param(rMax_));
  }

private:
  int rMax_, rMin_;
};

/// Atrial activation: a cosine pulse of length Tsa·T wrapping around the cycle start, ending
/// at T/tpwave (Sankaran et al. 2012).

double wrappingCosine(double tCycle, double period, double tsaFraction, double tpwaveDivisor)
{
  const double T = period;
  const double Tsa = T * tsaFraction;
  const double tpwave = T / tpwaveDivisor;
  if (tCycle <= tpwave)
  {
    return 0.5 * (1.0 - std::cos(2.0 * M_PI * (tCycle - tpwave + Tsa) / Tsa));
  }
  if (tCycle >= (T - Tsa) + tpwave && tCycle < T)
  {
    return 0.5 * (1.0 - std::cos(2.0 * M_PI * (tCycle - tpwave - (T - Tsa)) / Tsa));
  }
  return 0.0;
}

/// Ventricular elastance shape: svZeroDSolver's 25-mode Fourier series (not normalized).
double ventricularFourier(double tCycle, double period)
{
  static const double modes[25][2] = { { 0.283748803, 0.000000000 },
    { 0.031830626, -0.374299825 }, { -0.209472400, -0.018127770 },
    { 0.020520047, 0.073971113 }, { 0.008316883, -0.047249597 },
    { -0.041677660, 0.003212163 }, { 0.000867323, 0.019441411 },
    { -0.001675379, -0.005565534 }, { -0.011252277, 0.003401432 },
    { -0.000414677, 0.008376795 }, { 0.000253749, -0.000071880 },
    { -0.002584966, 0.001566861 }, { 0.000584752, 0.003143555 },
    { 0.000028502, -0.000024787 }, { 0.000022961, -0.000007476 },
    { 0.000018735, -0.000001281 }, { 0.000015573, 0.000001781 },
    { 0.000013133, 0.000003494 }, { 0.000011199, 0.000004507 },
    { 0.000009634, 0.000005117 }, { 0.000008343, 0.000005481 },
    { 0.000007265, 0.000005687 }, { 0.000006354, 0.000005789 },
    { 0.000005575, 0.000005821 }, { 0.000004903, 0.000005805 } };
  double elastance = 0.0;
  for (int i = 0; i < 25; ++i)
  {
    const double phase = 2.0 * M_PI * i * tCycle / period;
    elastance += modes[i][0] * std::cos(phase) - modes[i][1] * std::sin(phase);
  }
  return elastance;
}


/// @brief ClosedLoopRCR: RCR Windkessel passing its outflow on (to the closed-loop heart):
///   Q_in − Q_out − C·dPc/dt = 0,  P_in − Rp·Q_in − Pc = 0,  Pc − Rd·Q_out − P_out = 0.
class ClosedLoopRCR : public Block
{
public:
  ClosedLoopRCR(const std::string& name, const ParameterReader& p, double period)
    : Block(name)
    , proximal_(addParameter(p["Rp"], period))
    , capacitance_(addParameter(p["C"], period))
    , distal_(addParameter(p["Rd"], period))
  {
  }
  int numberOfEquations() const override { return 3; }
  std::vector<std::string> internalVariableNames() const override { return { "P_c" }; }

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
    s.F(eq_[0], var_[Q_IN]) = -1.0;
    s.F(eq_[0], var_[Q_OUT]) = 1.0;
    s.E(eq_[0], var_[4]) = param(capacitance_);
    s.F(eq_[1], var_[P_IN]) = 1.0;
    s.F(eq_[1], var_[Q_IN]) = -param(proximal_);
    s.F(eq_[1], var_[4]) = -1.0;
    s.F(eq_[2], var_[P_OUT]) = -1.0;
    s.F(eq_[2], var_[Q_OUT]) = -param(distal_);
    s.F(eq_[2], var_[4]) = 1.0;
  }

private:
  int proximal_, capacitance_, distal_;
};

/**
 * @brief svZeroDSolver's ClosedLoopHeartAndPulmonary (Sankaran et al. 2012): four chambers
 * with Fourier-series ventricular elastance, exponential atrial pressure–volume relations,
 * diode valves and a pulmonary RC. Inlet: venous return; outlet: aorta.
 *
 * Internal variables (after the inlet and outlet node): V_RA, Q_RA, P_RV, V_RV, Q_RV, P_pul,
 * P_LA, V_LA, Q_LA, P_LV, V_LV, Q_LV.
 */
class ClosedLoopHeartPulmonary : public Block
{
public:
  enum Variable
  {
    P_RA = 0,
    P_AORTA = 2,
    V_RA = 4,
    Q_RA = 5,
    P_RV = 6,
    V_RV = 7,
    Q_RV = 8,
    P_PUL = 9,
    P_LA = 10,
    V_LA = 11,
    Q_LA = 12,
    P_LV = 13,
    V_LV = 14,
    Q_LV = 15
  };

  ClosedLoopHeartPulmonary(const std::string& name, const ParameterReader& p, double period)
    : Block(name)
    , period_(period)
  {
    for (const char* parameter : { "Tsa", "tpwave", "Erv_s", "Elv_s", "iml", "imr", "Lra_v",
           "Rra_v", "Lrv_a", "Rrv_a", "Lla_v", "Rla_v", "Llv_a", "Rlv_ao", "Vrv_u", "Vlv_u", "Rpd",
           "Cp", "Cpa", "Kxp_ra", "Kxv_ra", "Kxp_la", "Kxv_la", "Emax_ra", "Emax_la", "Vaso_ra",
           "Vaso_la" })
    {
      addParameter(p[parameter], period);
    }
  }

  int numberOfEquations() const override { return 14; }
  bool switches() const override { return true; }
  std::vector<std::string> internalVariableNames() const override
  {
    return { "V_RA", "Q_RA", "P_RV", "V_RV", "Q_RV", "P_pul", "P_LA", "V_LA", "Q_LA", "P_LV",
      "V_LV", "Q_LV" };
  }
  bool hasSolutionTerms() const override { return true; }

  double intramyocardialScaling(bool left) const { return param(left ? IML : IMR); }
  int ventriclePressureVariable(bool left) const { return var_[left ? P_LV : P_RV]; }

  void assembleConstant(SparseSystem& s) override
  {
    s.F(eq_[0], var_[P_RA]) = 1.0;
    s.E(eq_[1], var_[P_AORTA]) = param(CPA);
    s.F(eq_[1], var_[3]) = 1.0;
    s.E(eq_[2], var_[V_RA]) = 1.0;
    s.F(eq_[2], var_[1]) = -1.0;
    s.E(eq_[3], var_[Q_RA]) = param(LRA_V);
    s.F(eq_[3], var_[P_RA]) = -1.0;
    s.F(eq_[3], var_[P_RV]) = 1.0;
    s.F(eq_[4], var_[P_RV]) = 1.0;
    s.E(eq_[5], var_[V_RV]) = 1.0;
    s.E(eq_[6], var_[Q_RV]) = param(LRV_A);
    s.F(eq_[6], var_[P_RV]) = -1.0;
    s.F(eq_[6], var_[P_PUL]) = 1.0;
    s.E(eq_[7], var_[P_PUL]) = param(CP);
    s.F(eq_[7], var_[P_PUL]) = 1.0 / param(RPD);
    s.F(eq_[7], var_[P_LA]) = -1.0 / param(RPD);
    s.F(eq_[8], var_[P_LA]) = 1.0;
    s.E(eq_[9], var_[V_LA]) = 1.0;
    s.E(eq_[10], var_[Q_LA]) = param(LLA_V);
    s.F(eq_[10], var_[P_LA]) = -1.0;
    s.F(eq_[10], var_[P_LV]) = 1.0;
    s.F(eq_[11], var_[P_LV]) = 1.0;
    s.E(eq_[12], var_[V_LV]) = 1.0;
    s.F(eq_[13], var_[P_AORTA]) = 1.0;
    s.F(eq_[13], var_[P_LV]) = -1.0;
    s.E(eq_[13], var_[Q_LV]) = param(LLV_A);
  }

  void assembleTime(SparseSystem& s, double time) override
  {
    const double tCycle = std::fmod(time, period_);
    atrialActivation_ = wrappingCosine(tCycle, period_, param(TSA), param(TPWAVE));
    const double ventricular = ventricularFourier(tCycle, period_);
    const double Erv = ventricular * param(ERV_S);
    const double Elv = ventricular * param(ELV_S);
    s.F(eq_[0], var_[V_RA]) = -atrialActivation_ * param(EMAX_RA);
    s.F(eq_[4], var_[V_RV]) = -Erv;
    s.C(eq_[4]) = Erv * param(VRV_U);
    s.F(eq_[8], var_[V_LA]) = -atrialActivation_ * param(EMAX_LA);
    s.F(eq_[11], var_[V_LV]) = -Elv;
    s.C(eq_[11]) = Elv * param(VLV_U);
  }

  void assembleSolution(SparseSystem& s, const Eigen::VectorXd& y, const Eigen::VectorXd&) override
  {
    const double A = atrialActivation_;
    // Passive atrial pressure–volume: Kxp·(exp(Kxv·(V − Vaso)) − 1).
    const double raExp = std::exp((y[var_[V_RA]] - param(VASO_RA)) * param(KXV_RA));
    const double laExp = std::exp((y[var_[V_LA]] - param(VASO_LA)) * param(KXV_LA));
    const double psiRa = param(KXP_RA) * (raExp - 1.0);
    const double psiLa = param(KXP_LA) * (laExp - 1.0);
    s.C(eq_[0]) = A * param(EMAX_RA) * param(VASO_RA) + psiRa * (A - 1.0);
    s.dCdy(eq_[0], var_[V_RA]) = param(KXP_RA) * raExp * param(KXV_RA) * (A - 1.0);
    s.C(eq_[8]) = A * param(EMAX_LA) * param(VASO_LA) + psiLa * (A - 1.0);
    s.dCdy(eq_[8], var_[V_LA]) = param(KXP_LA) * laExp * param(KXV_LA) * (A - 1.0);

    // A valve is closed when the pressure does not push forward and there is no forward flow.
    auto open = [&y, this](int upstream, int downstream, int flow) {
      return (y[var_[upstream]] <= y[var_[downstream]] && y[var_[flow]] <= 0.0) ? 0.0 : 1.0;
    };
    tricuspid_ = open(P_RA, P_RV, Q_RA);
    pulmonary_ = open(P_RV, P_PUL, Q_RV);
    mitral_ = open(P_LA, P_LV, Q_LA);
    aortic_ = open(P_LV, P_AORTA, Q_LV);

    s.F(eq_[1], var_[Q_LV]) = -aortic_;
    s.F(eq_[7], var_[Q_RV]) = -pulmonary_;
    s.F(eq_[2], var_[Q_RA]) = tricuspid_;
    s.F(eq_[5], var_[Q_RA]) = -tricuspid_;
    s.F(eq_[5], var_[Q_RV]) = pulmonary_;
    s.F(eq_[9], var_[Q_RV]) = -pulmonary_;
    s.F(eq_[9], var_[Q_LA]) = mitral_;
    s.F(eq_[12], var_[Q_LA]) = -mitral_;
    s.F(eq_[12], var_[Q_LV]) = aortic_;
    s.F(eq_[3], var_[Q_RA]) = param(RRA_V) * tricuspid_;
    s.F(eq_[6], var_[Q_RV]) = param(RRV_A) * pulmonary_;
    s.F(eq_[10], var_[Q_LA]) = param(RLA_V) * mitral_;
    s.F(eq_[13], var_[Q_LV]) = param(RLV_AO) * aortic_;
  }

  void postSolve(Eigen::VectorXd& y) override
  {
    const std::pair<double, int> valves[] = { { tricuspid_, Q_RA }, { pulmonary_, Q_RV },
      { mitral_, Q_LA }, { aortic_, Q_LV } };
    for (const auto& [state, flow] : valves)
    {
      if (state < 0.5)
      {
        y[var_[flow]] = 0.0;
      }
    }
  }

private:
  enum ParameterId
  {
    TSA,
    TPWAVE,
    ERV_S,
    ELV_S,
    IML,
    IMR,
    LRA_V,
    RRA_V,
    LRV_A,
    RRV_A,
    LLA_V,
    RLA_V,
    LLV_A,
    RLV_AO,
    VRV_U,
    VLV_U,
    RPD,
    CP,
    CPA,
    KXP_RA,
    KXV_RA,
    KXP_LA,
    KXV_LA,
    EMAX_RA,
    EMAX_LA,
    VASO_RA,
    VASO_LA
  };

  double period_;
  double atrialActivation_ = 0.0;
  double tricuspid_ = 1.0, pulmonary_ = 1.0, mitral_ = 1.0, aortic_ = 1.0;
};

/// @brief ClosedLoopCoronaryLeft/Right: coronary bed Ra – Ca – Ram – Cim – Rv returning to
/// the heart, intramyocardial pressure = im·(left or right ventricular pressure).
class ClosedLoopCoronary : public Block
{
public:
  ClosedLoopCoronary(const std::string& name, const ParameterReader& p, double period, bool left)
    : Block(name)
    , left_(left)
    , ra_(addParameter(p["Ra"], period))
    , ram_(addParameter(p["Ram"], period))
    , rv_(addParameter(p["Rv"], period))
    , ca_(addParameter(p["Ca"], period))
    , cim_(addParameter(p["Cim"], period))
  {
  }

  int numberOfEquations() const override { return 3; }
  std::vector<std::string> internalVariableNames() const override { return { "volume_im" }; }

  void link(const ClosedLoopHeartPulmonary& heart)
  {
    intramyocardialScaling_ = heart.intramyocardialScaling(left_);
    ventricle_ = heart.ventriclePressureVariable(left_);
  }

  void assembleConstant(SparseSystem& s) override
  {
    const double Ra = param(ra_);
    const double Ram = param(ram_);
    const double Rv = param(rv_);
    const double Ca = param(ca_);
    const double Cim = param(cim_);
    s.E(eq_[0], var_[P_IN]) = -Ram * Ca;
    s.E(eq_[0], var_[Q_IN]) = Ram * Ra * Ca;
    s.E(eq_[1], var_[P_IN]) = -Ca;
    s.E(eq_[1], var_[Q_IN]) = Ca * Ra;
    s.E(eq_[1], var_[4]) = -1.0;
    s.F(eq_[0], var_[P_IN]) = -1.0;
    s.F(eq_[0], var_[Q_IN]) = Ra + Ram;
    s.F(eq_[0], var_[P_OUT]) = 1.0;
    s.F(eq_[0], var_[Q_OUT]) = Rv;
    s.F(eq_[1], var_[Q_IN]) = 1.0;
    s.F(eq_[1], var_[Q_OUT]) = -1.0;
    s.F(eq_[2], var_[P_OUT]) = Cim;
    s.F(eq_[2], var_[Q_OUT]) = Cim * Rv;
    s.F(eq_[2], var_[4]) = -1.0;
  }

  bool hasSolutionTerms() const override { return true; }

  /// Intramyocardial pressure im·P_ventricle. Deliberately without its Jacobian entry, as in
  /// svZeroDSolver: with the heart's switching valves the converged state depends on the
  /// Newton path, and matching svZeroDSolver's results needs its exact iteration.
  void assembleSolution(SparseSystem& s, const Eigen::VectorXd& y, const Eigen::VectorXd&) override
  {
    s.C(eq_[2]) = -param(cim_) * (intramyocardialScaling_ * y[ventricle_]);
  }

private:
  bool left_;
  int ra_, ram_, rv_, ca_, cim_;
  double intramyocardialScaling_ = 0.0;
  int ventricle_ = -1;
};


/// @brief Chamber activation in [0, 1] over the cardiac cycle (svZeroDSolver's functions).
class Activation
{
public:
  Activation(const ActivationFunction& input, double period, const std::string& chamber)
    : type_(input.type)
    , period_(period)
  {
    std::vector<std::string> names;
    if (type_ == "half_cosine")
    {
      names = { "t_active", "t_twitch" };
    }
    else if (type_ == "piecewise_cosine")
    {
      names = { "contract_start", "relax_start", "contract_duration", "relax_duration" };
    }
    else if (type_ == "two_hill")
    {
      names = { "t_shift", "tau_1", "tau_2", "m1", "m2" };
    }
    else if (type_ == "wrapping_cosine")
    {
      names = { "Tsa", "tpwave" };
    }
    else if (type_ != "fourier")
    {
      throw InputError("Unknown activation_function type '" + type_ + "' for chamber '" +
        chamber + "' (half_cosine, piecewise_cosine, two_hill, wrapping_cosine or fourier)");
    }
    for (const auto& [key, value] : input.parameters)
    {
      if (std::find(names.begin(), names.end(), key) == names.end())
      {
        throw InputError("Unknown parameter '" + key + "' in " + type_ +
          " activation_function of chamber '" + chamber + "'");
      }
    }
    for (const auto& name : names)
    {
      auto it = input.parameters.find(name);
      if (it == input.parameters.end())
      {
        throw InputError("Missing parameter '" + name + "' in " + type_ +
          " activation_function of chamber '" + chamber + "'");
      }
      values_.push_back(it->second);
    }
    if (type_ == "two_hill")
    {
      normalizeTwoHill(chamber);
    }
    if (type_ == "fourier")
    {
      normalizeFourier();
    }
  }

  double operator()(double time) const
  {
    if (type_ == "half_cosine")
    {
      const double tActive = values_[0];
      const double tTwitch = values_[1];
      const double tCycle = std::fmod(time, period_);
      const double tContract = tCycle >= tActive ? tCycle - tActive : 0.0;
      return tContract <= tTwitch ? 0.5 - 0.5 * std::cos(2.0 * M_PI * tContract / tTwitch) : 0.0;
    }
    if (type_ == "piecewise_cosine")
    {
      const double contract = std::fmod(time - values_[0], period_);
      if (0.0 <= contract && contract < values_[2])
      {
        return 0.5 * (1.0 - std::cos(M_PI * contract / values_[2]));
      }
      const double relax = std::fmod(time - values_[1], period_);
      if (0.0 <= relax && relax < values_[3])
      {
        return 0.5 * (1.0 + std::cos(M_PI * relax / values_[3]));
      }
      return 0.0;
    }
    if (type_ == "wrapping_cosine")
    {
      return wrappingCosine(std::fmod(time, period_), period_, values_[0], values_[1]);
    }
    if (type_ == "fourier")
    {
      return (ventricularFourier(std::fmod(time, period_), period_) - fourierMin_) / fourierRange_;
    }
    double shifted = std::fmod(std::fmod(time, period_) - values_[0], period_);
    shifted = shifted >= 0.0 ? shifted : shifted + period_;
    return twoHillNormalization_ * twoHill(shifted);
  }

private:
  double twoHill(double t) const
  {
    const double g1 = std::pow(t / values_[1], values_[3]);
    const double g2 = std::pow(t / values_[2], values_[4]);
    return (g1 / (1.0 + g1)) * (1.0 / (1.0 + g2));
  }

  void normalizeTwoHill(const std::string& chamber)
  {
    // Scan the cycle at svZeroDSolver's resolution (1e-5 s) so the peak matches its
    // normalization; coarser only for absurdly long periods, to bound the work.
    const double step = std::max(1e-5, period_ * 1e-7);
    double peak = 0.0;
    for (double t = 0.0; t < period_; t += step)
    {
      peak = std::max(peak, twoHill(t));
    }
    if (!(peak > 0.0) || !std::isfinite(peak))
    {
      throw InputError("two_hill activation_function of chamber '" + chamber +
        "' has no positive peak; check tau_1, tau_2, m1, m2");
    }
    twoHillNormalization_ = 1.0 / peak;
  }

  void normalizeFourier()
  {
    // Min/max over svZeroDSolver's 10000 samples of the cycle.
    constexpr int samples = 10000;
    double low = 1e30;
    double high = -1e30;
    for (int k = 0; k < samples; ++k)
    {
      const double value = ventricularFourier(k * (period_ / samples), period_);
      low = std::min(low, value);
      high = std::max(high, value);
    }
    fourierMin_ = low;
    fourierRange_ = high - low > 0.0 ? high - low : 1.0;
  }

  std::string type_;
  double period_;
  std::vector<double> values_;
  double twoHillNormalization_ = 1.0;
  double fourierMin_ = 0.0;
  double fourierRange_ = 1.0;
};

// Variables of a chamber: inlet/outlet nodes and the internal volume.
constexpr int CHAMBER_VOLUME = 4;

/// @brief ChamberElastanceInductor: time-varying elastance E(t) and rest volume, an outlet
/// inductance, internal volume Vc:  P_in = E(t)·(Vc − Vrest(t)),
/// P_in − P_out − L·dQ_out/dt = 0,  Q_in − Q_out − dVc/dt = 0.
class ChamberElastanceInductor : public Block
{
public:
  ChamberElastanceInductor(
    const std::string& name, const ParameterReader& p, double period, Activation activation)
    : Block(name)
    , emax_(addParameter(p["Emax"], period))
    , emin_(addParameter(p["Emin"], period))
    , vrd_(addParameter(p["Vrd"], period))
    , vrs_(addParameter(p["Vrs"], period))
    , inductance_(addParameter(p["Impedance"], period))
    , activation_(std::move(activation))
  {
  }

  int numberOfEquations() const override { return 3; }
  std::vector<std::string> internalVariableNames() const override { return { "Vc" }; }

  void assembleConstant(SparseSystem& s) override
  {
    s.F(eq_[0], var_[P_IN]) = 1.0;
    s.F(eq_[1], var_[P_IN]) = 1.0;
    s.F(eq_[1], var_[P_OUT]) = -1.0;
    s.E(eq_[1], var_[Q_OUT]) = -param(inductance_);
    s.F(eq_[2], var_[Q_IN]) = 1.0;
    s.F(eq_[2], var_[Q_OUT]) = -1.0;
    s.E(eq_[2], var_[CHAMBER_VOLUME]) = -1.0;
  }

  void assembleTime(SparseSystem& s, double time) override
  {
    const double a = activation_(time);
    const double restVolume = (1.0 - a) * (param(vrd_) - param(vrs_)) + param(vrs_);
    const double elastance = (param(emax_) - param(emin_)) * a + param(emin_);
    s.F(eq_[0], var_[CHAMBER_VOLUME]) = -elastance;
    s.C(eq_[0]) = elastance * restVolume;
  }

private:
  int emax_, emin_, vrd_, vrs_, inductance_;
  Activation activation_;
};

/// @brief ChamberElastanceInductorExponential: like ChamberElastanceInductor with active
/// elastance act(t)·Emax and an exponential passive pressure–volume relation
///   P_in = act·Emax·(Vc − Vaso) + (1 − act)·Kxp·(exp(Kxv·(Vc − Vaso)) − 1).
class ChamberElastanceInductorExponential : public Block
{
public:
  ChamberElastanceInductorExponential(
    const std::string& name, const ParameterReader& p, double period, Activation activation)
    : Block(name)
    , emax_(addParameter(p["Emax"], period))
    , kxp_(addParameter(p["Kxp"], period))
    , kxv_(addParameter(p["Kxv"], period))
    , vaso_(addParameter(p["Vaso"], period))
    , inductance_(addParameter(p["Impedance"], period))
    , activation_(std::move(activation))
  {
  }

  int numberOfEquations() const override { return 3; }
  std::vector<std::string> internalVariableNames() const override { return { "Vc" }; }
  bool hasSolutionTerms() const override { return true; }

  void assembleConstant(SparseSystem& s) override
  {
    s.F(eq_[0], var_[P_IN]) = 1.0;
    s.F(eq_[1], var_[P_IN]) = 1.0;
    s.F(eq_[1], var_[P_OUT]) = -1.0;
    s.E(eq_[1], var_[Q_OUT]) = -param(inductance_);
    s.F(eq_[2], var_[Q_IN]) = 1.0;
    s.F(eq_[2], var_[Q_OUT]) = -1.0;
    s.E(eq_[2], var_[CHAMBER_VOLUME]) = -1.0;
  }

  void assembleTime(SparseSystem& s, double time) override
  {
    activationValue_ = activation_(time);
    s.F(eq_[0], var_[CHAMBER_VOLUME]) = -activationValue_ * param(emax_);
  }

  void assembleSolution(SparseSystem& s, const Eigen::VectorXd& y, const Eigen::VectorXd&) override
  {
    const double a = activationValue_;
    const double growth = std::exp(param(kxv_) * (y[var_[CHAMBER_VOLUME]] - param(vaso_)));
    const double passive = param(kxp_) * (growth - 1.0);
    s.C(eq_[0]) = a * param(emax_) * param(vaso_) + passive * (a - 1.0);
    s.dCdy(eq_[0], var_[CHAMBER_VOLUME]) = param(kxp_) * param(kxv_) * growth * (a - 1.0);
  }

private:
  int emax_, kxp_, kxv_, vaso_, inductance_;
  Activation activation_;
  double activationValue_ = 0.0;
};


/**
 * @brief ChamberSphere: spherical thick-walled ventricle with active stress (svZeroDSolver's
 * block): wall momentum, hyperelastic + viscous passive stress, active stress τ driven by a
 * tanh systole/diastole activation, volume and flow balance.
 *
 * Internal variables: radius (change from radius0), velo, stress, tau, volume.
 */
class ChamberSphere : public Block
{
public:
  ChamberSphere(const std::string& name, const ParameterReader& p, double period)
    : Block(name)
    , period_(period)
  {
    for (const char* parameter : { "rho", "thick0", "radius0", "W1", "W2", "eta", "sigma_max",
           "alpha_max", "alpha_min", "tsys", "tdias", "steepness" })
    {
      addParameter(p[parameter], period);
    }
  }

  int numberOfEquations() const override { return 7; }
  std::vector<std::string> internalVariableNames() const override
  {
    return { "radius", "velo", "stress", "tau", "volume" };
  }
  bool hasSolutionTerms() const override { return true; }

  void assembleConstant(SparseSystem& s) override
  {
    s.E(eq_[0], var_[VELOCITY]) = param(RHO) * param(THICK0);
    s.F(eq_[1], var_[STRESS]) = -1.0;
    s.F(eq_[1], var_[TAU]) = 1.0;
    s.E(eq_[2], var_[VOLUME]) = -1.0;
    s.E(eq_[3], var_[TAU]) = 1.0;
    s.E(eq_[4], var_[RADIUS]) = 1.0;
    s.F(eq_[4], var_[VELOCITY]) = -1.0;
    s.F(eq_[5], var_[Q_IN]) = 1.0;
    s.F(eq_[5], var_[Q_OUT]) = -1.0;
    s.E(eq_[5], var_[VOLUME]) = -1.0;
    s.F(eq_[6], var_[P_IN]) = 1.0;
    s.F(eq_[6], var_[P_OUT]) = -1.0;
  }

  void assembleTime(SparseSystem& s, double time) override
  {
    const double tCycle = std::fmod(time, period_);
    const double systole = 0.5 * (1.0 + std::tanh((tCycle - param(TSYS)) / param(STEEPNESS)));
    const double diastole = 0.5 * (1.0 - std::tanh((tCycle - param(TDIAS)) / param(STEEPNESS)));
    const double f = systole * diastole;
    const double activation = param(ALPHA_MAX) * f + param(ALPHA_MIN) * (1.0 - f);
    activationMagnitude_ = std::abs(activation);
    activationPositive_ = std::max(activation, 0.0);
    s.F(eq_[3], var_[TAU]) = activationMagnitude_;
  }

  void assembleSolution(
    SparseSystem& s, const Eigen::VectorXd& y, const Eigen::VectorXd& ydot) override
  {
    const double W1 = param(W1_);
    const double W2 = param(W2_);
    const double eta = param(ETA);
    const double h0 = param(THICK0);
    const double r0 = param(RADIUS0);
    const double velocity = y[var_[VELOCITY]];
    const double pOut = y[var_[P_OUT]];
    const double stress = y[var_[STRESS]];
    const double dr = ydot[var_[RADIUS]];
    const double r = y[var_[RADIUS]];
    const double R = r + r0; // current radius
    const double r0sq = r0 * r0;

    s.C(eq_[0]) = R * (-pOut * R + stress * h0) / r0sq;
    s.dCdy(eq_[0], var_[P_OUT]) = -R * R / r0sq;
    s.dCdy(eq_[0], var_[RADIUS]) = (-2.0 * pOut * R + stress * h0) / r0sq;
    s.dCdy(eq_[0], var_[STRESS]) = h0 * R / r0sq;

    const double r0_12 = std::pow(r0, 12);
    const double R12 = std::pow(R, 12);
    s.C(eq_[1]) = 2.0 *
      (dr * eta * (2.0 * r0_12 + R12) +
        2.0 * std::pow(R, 5) * (-std::pow(r0, 6) + std::pow(R, 6)) * (W1 * r0sq + W2 * R * R)) /
      (r0sq * std::pow(R, 11));
    s.dCdy(eq_[1], var_[RADIUS]) = 24.0 * W1 * std::pow(r0, 6) / std::pow(R, 7) +
      8.0 * W2 * r / r0sq + 16.0 * W2 * std::pow(r0, 4) / std::pow(R, 5) + 8.0 * W2 / r0 -
      44.0 * dr * eta * std::pow(r0, 10) / R12 + 2.0 * dr * eta / r0sq;
    s.dCdydot(eq_[1], var_[RADIUS]) = 2.0 * eta * (2.0 * r0_12 + R12) / (r0sq * std::pow(R, 11));

    s.C(eq_[2]) = 4.0 * M_PI * velocity * R * R;
    s.dCdy(eq_[2], var_[RADIUS]) = 8.0 * M_PI * velocity * R;
    s.dCdy(eq_[2], var_[VELOCITY]) = 4.0 * M_PI * R * R;

    s.C(eq_[3]) = -activationPositive_ * param(SIGMA_MAX);
  }

private:
  enum Variable
  {
    RADIUS = 4,
    VELOCITY = 5,
    STRESS = 6,
    TAU = 7,
    VOLUME = 8
  };
  enum ParameterId
  {
    RHO,
    THICK0,
    RADIUS0,
    W1_,
    W2_,
    ETA,
    SIGMA_MAX,
    ALPHA_MAX,
    ALPHA_MIN,
    TSYS,
    TDIAS,
    STEEPNESS
  };

  double period_;
  double activationMagnitude_ = 0.0;
  double activationPositive_ = 0.0;
};

/// @brief LinearElastanceChamber: E(t) = Epass + Emax·φ(t), P_in = E(t)·(Vc − Vrest),
/// P_in = P_out, Q_in − Q_out − dVc/dt = 0.
class LinearElastanceChamber : public Block
{
public:
  LinearElastanceChamber(
    const std::string& name, const ParameterReader& p, double period, Activation activation)
    : Block(name)
    , emax_(addParameter(p["Emax"], period))
    , epass_(addParameter(p["Epass"], period))
    , vrest_(addParameter(p["Vrest"], period))
    , activation_(std::move(activation))
  {
  }

  int numberOfEquations() const override { return 3; }
  std::vector<std::string> internalVariableNames() const override { return { "Vc" }; }

  void assembleConstant(SparseSystem& s) override
  {
    s.F(eq_[0], var_[P_IN]) = 1.0;
    s.F(eq_[1], var_[P_IN]) = 1.0;
    s.F(eq_[1], var_[P_OUT]) = -1.0;
    s.F(eq_[2], var_[Q_IN]) = 1.0;
    s.F(eq_[2], var_[Q_OUT]) = -1.0;
    s.E(eq_[2], var_[CHAMBER_VOLUME]) = -1.0;
  }

  void assembleTime(SparseSystem& s, double time) override
  {
    const double elastance = param(epass_) + param(emax_) * activation_(time);
    s.F(eq_[0], var_[CHAMBER_VOLUME]) = -elastance;
    s.C(eq_[0]) = elastance * param(vrest_);
  }

private:
  int emax_, epass_, vrest_;
  Activation activation_;
};

} // namespace

std::unique_ptr<Block> createHeartBlock(const std::string& type, const std::string& name,
  const ParameterReader& p, double period, const std::optional<ActivationFunction>& activation)
{
  auto chamberActivation = [&]() {
    if (!activation)
    {
      throw InputError("Missing activation_function for chamber '" + name + "'");
    }
    return Activation(*activation, period, name);
  };
  if (type == "ClosedLoopRCR")
    return std::make_unique<ClosedLoopRCR>(name, p, period);
  if (type == "ClosedLoopCoronaryLeft")
    return std::make_unique<ClosedLoopCoronary>(name, p, period, true);
  if (type == "ClosedLoopCoronaryRight")
    return std::make_unique<ClosedLoopCoronary>(name, p, period, false);
  if (type == "ClosedLoopHeartAndPulmonary")
    return std::make_unique<ClosedLoopHeartPulmonary>(name, p, period);
  if (type == "ValveTanh")
    return std::make_unique<ValveTanh>(name, p, period);
  if (type == "PiecewiseValve")
    return std::make_unique<PiecewiseValve>(name, p, period);
  if (type == "ChamberElastanceInductor")
    return std::make_unique<ChamberElastanceInductor>(name, p, period, chamberActivation());
  if (type == "ChamberElastanceInductorExponential")
    return std::make_unique<ChamberElastanceInductorExponential>(
      name, p, period, chamberActivation());
  if (type == "LinearElastanceChamber")
    return std::make_unique<LinearElastanceChamber>(name, p, period, chamberActivation());
  if (type == "ChamberSphere")
    return std::make_unique<ChamberSphere>(name, p, period);
  return nullptr;
}

void linkClosedLoopCoronaries(const std::vector<std::unique_ptr<Block>>& blocks)
{
  const ClosedLoopHeartPulmonary* heart = nullptr;
  for (const auto& block : blocks)
  {
    if (auto* candidate = dynamic_cast<const ClosedLoopHeartPulmonary*>(block.get()))
    {
      heart = candidate;
    }
  }
  for (const auto& block : blocks)
  {
    if (auto* coronary = dynamic_cast<ClosedLoopCoronary*>(block.get()))
    {
      if (!heart)
      {
        throw InputError("Closed-loop coronary '" + coronary->name() +
          "' needs a ClosedLoopHeartAndPulmonary block");
      }
      coronary->link(*heart);
    }
  }
}

} // namespace vesselmorph::zerod
