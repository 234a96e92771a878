#pragma once
// 0D hemodynamics model description, compatible with svZeroDSolver's JSON input.
// Plain data: built by parseModel() from JSON or directly from C++ (model builder).

#include "InputError.h"

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace vesselmorph::zerod
{

// Invalid model input (malformed JSON, missing or mistyped key, invalid value, inconsistent
// time series or connections) raises vesselmorph::InputError naming the offending block/key.

/// @brief Valid svZeroDSolver input using a block or feature this solver does not implement.
class UnsupportedFeatureError : public InputError
{
public:
  using InputError::InputError;
};

/// @brief The solve failed (singular system, Newton iterations did not converge).
class SolverError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/**
 * @brief A block parameter: a constant, a time series (values at times, periodic with the
 * cardiac period), or a plain list (per-outlet values of a BloodVesselJunction).
 *
 * A time series has `times.size() == values.size()`; a constant or list has empty `times`.
 */
struct ParameterValue
{
  std::vector<double> values;
  std::vector<double> times;
  /// Time series repeat with their period; a non-periodic one holds its end values outside.
  bool periodic = true;

  ParameterValue() = default;
  ParameterValue(double constant)
    : values{ constant }
  {
  }
  ParameterValue(std::vector<double> seriesTimes, std::vector<double> seriesValues)
    : values(std::move(seriesValues))
    , times(std::move(seriesTimes))
  {
  }
  static ParameterValue list(std::vector<double> listValues)
  {
    ParameterValue p;
    p.values = std::move(listValues);
    return p;
  }
  bool isTimeSeries() const { return !times.empty(); }
};

/// Block parameters by svZeroDSolver name (e.g. "R_poiseuille", "Rp", "Q").
using ParameterMap = std::map<std::string, ParameterValue>;

/// @brief A vessel segment (svZeroDSolver `vessels` entry), by default a BloodVessel.
struct Vessel
{
  std::string name;
  int id = -1; ///< `vessel_id` used by junctions' inlet_vessels/outlet_vessels
  std::string type = "BloodVessel";
  double length = 0.0;
  ParameterMap parameters;
  std::string inletBoundary;  ///< boundary-condition name at the inlet, empty if none
  std::string outletBoundary; ///< boundary-condition name at the outlet, empty if none

  /// BloodVessel with Poiseuille resistance R, capacitance C, inductance L, stenosis S.
  static Vessel bloodVessel(const std::string& name, double R, double C = 0.0, double L = 0.0,
    double stenosisCoefficient = 0.0);
};

/// @brief A junction joining blocks (NORMAL_JUNCTION, BloodVesselJunction, resistive_junction).
struct Junction
{
  std::string name;
  std::string type = "NORMAL_JUNCTION";
  std::vector<std::string> inlets;  ///< names of upstream blocks
  std::vector<std::string> outlets; ///< names of downstream blocks
  ParameterMap parameters;          ///< lists per outlet for BloodVesselJunction

  static Junction normal(const std::string& name, std::vector<std::string> inlets,
    std::vector<std::string> outlets);
};

/// @brief An open-loop coronary outlet: Ra – Ca – Ram – Cim(Pim) – Rv – Pv (cgs units).
struct CoronaryValues
{
  double Ra = 0.0, Ca = 0.0, Ram = 0.0, Cim = 0.0, Rv = 0.0;
  double Pim = 0.0; ///< intramyocardial pressure (constant)
  double Pv = 0.0;  ///< venous pressure
};

/// @brief A boundary condition (FLOW, PRESSURE, RESISTANCE, RCR, CORONARY, ...).
struct BoundaryCondition
{
  std::string name;
  std::string type;
  ParameterMap parameters;
  /// ClosedLoopRCR only: the outlet returns to the closed-loop heart's inlet junction.
  bool closedLoopOutlet = false;
  /// svZeroDSolver `external_solver_coupling_blocks` entry: the block this one is attached
  /// to ("ClosedLoopHeartAndPulmonary" for the heart), upstream of it if `coupledAtInlet`.
  std::string coupledBlock;
  bool coupledAtInlet = true;

  /// Prescribed flow Q(t), periodic; one value gives a steady flow.
  static BoundaryCondition flow(
    const std::string& name, std::vector<double> times, std::vector<double> flows);
  static BoundaryCondition steadyFlow(const std::string& name, double flow);
  static BoundaryCondition pressure(const std::string& name, double pressure);
  static BoundaryCondition resistance(
    const std::string& name, double resistance, double distalPressure);
  static BoundaryCondition rcr(const std::string& name, double proximalResistance,
    double capacitance, double distalResistance, double distalPressure);
  /// svZeroDSolver's CORONARY (Ra1, Ca, Ra2, Cc, Rv1, Pim, P_v).
  static BoundaryCondition coronary(const std::string& name, const CoronaryValues& values);
};

/// @brief Chamber activation function (half_cosine, piecewise_cosine, two_hill).
struct ActivationFunction
{
  std::string type;
  std::map<std::string, double> parameters;
};

/// @brief A heart chamber (`chambers` entry), connected through valves and junctions.
struct Chamber
{
  std::string name;
  std::string type;
  ParameterMap parameters;
  std::optional<ActivationFunction> activation;
};

/// @brief A valve (`valves` entry) between an upstream and a downstream block.
struct Valve
{
  std::string name;
  std::string type;
  ParameterMap parameters;
  std::string upstream;
  std::string downstream;
};

/**
 * @brief The closed-loop heart and pulmonary circulation (`closed_loop_blocks`,
 * svZeroDSolver's ClosedLoopHeartAndPulmonary). Named "CLH"; it receives the closed-loop
 * boundary conditions through junction "J_heart_inlet" and feeds `outletBlocks` through
 * junction "J_heart_outlet".
 */
struct ClosedLoopHeart
{
  double cardiacPeriod = 0.0;
  ParameterMap parameters;
  std::vector<std::string> outletBlocks;
};

/// @brief Initial values by variable name ("pressure:A:B", "Vc:ventricle", ...); names that
/// match no variable are ignored, as svZeroDSolver does. Unlisted variables start at 0.
struct InitialCondition
{
  std::map<std::string, double> y;
  std::map<std::string, double> ydot;
  std::optional<double> pressureAll; ///< applied to pressure:* and P_c:* not listed in y
  std::optional<double> flowAll;     ///< applied to flow:* not listed in y
};

/// @brief svZeroDSolver `simulation_parameters` (defaults as svZeroDSolver's).
struct SimulationParameters
{
  int numberOfCardiacCycles = 1;
  int timePointsPerCycle = 2;
  double absoluteTolerance = 1e-8;
  int maximumNonlinearIterations = 30;
  bool steadyInitial = true;
  double rhoInfinity = 0.5;
  std::optional<double> cardiacPeriod; ///< must agree with the periodic inputs if both given
  bool outputAllCycles = false;
  bool outputMeanOnly = false;
  bool outputVariableBased = false;
  bool outputDerivative = false;
  int outputInterval = 1;
  bool useCycleToCycleError = false;
  double cycleToCyclePercentError = 1.0;
};

/**
 * @brief A complete 0D model: simulation settings, blocks and their connections.
 *
 * Connections are by name: vessels name their boundary conditions, junctions name the
 * blocks they join, valves their upstream/downstream blocks.
 */
struct Model
{
  SimulationParameters simulation;
  std::vector<Vessel> vessels;
  std::vector<Junction> junctions;
  std::vector<BoundaryCondition> boundaryConditions;
  std::vector<Chamber> chambers;
  std::vector<Valve> valves;
  std::optional<ClosedLoopHeart> closedLoopHeart;
  InitialCondition initialCondition;
};

/**
 * @brief Checks a model for unknown block types, missing/unknown parameters, negative
 * resistances/capacitances, malformed time series and dangling connections.
 * @throws InputError naming the offending block and parameter.
 */
void validateModel(const Model& model);

} // namespace vesselmorph::zerod
