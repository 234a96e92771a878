#include "ZeroDModel.h"
#include "ZeroDBlockTypes.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace vesselmorph::zerod
{

// ---------------------------------------------------------------------------------------------
// Convenience constructors

Vessel Vessel::bloodVessel(
  const std::string& name, double R, double C, double L, double stenosisCoefficient)
{
  Vessel vessel;
  vessel.name = name;
  vessel.parameters = { { "R_poiseuille", R }, { "C", C }, { "L", L },
    { "stenosis_coefficient", stenosisCoefficient } };
  return vessel;
}

Junction Junction::normal(
  const std::string& name, std::vector<std::string> inlets, std::vector<std::string> outlets)
{
  Junction junction;
  junction.name = name;
  junction.inlets = std::move(inlets);
  junction.outlets = std::move(outlets);
  return junction;
}

namespace
{

BoundaryCondition makeBoundaryCondition(
  const std::string& name, const std::string& type, ParameterMap parameters)
{
  BoundaryCondition bc;
  bc.name = name;
  bc.type = type;
  bc.parameters = std::move(parameters);
  return bc;
}

} // namespace

BoundaryCondition BoundaryCondition::flow(
  const std::string& name, std::vector<double> times, std::vector<double> flows)
{
  return makeBoundaryCondition(
    name, "FLOW", { { "Q", ParameterValue(std::move(times), std::move(flows)) } });
}

BoundaryCondition BoundaryCondition::steadyFlow(const std::string& name, double flow)
{
  return makeBoundaryCondition(name, "FLOW", { { "Q", flow } });
}

BoundaryCondition BoundaryCondition::pressure(const std::string& name, double pressure)
{
  return makeBoundaryCondition(name, "PRESSURE", { { "P", pressure } });
}

BoundaryCondition BoundaryCondition::resistance(
  const std::string& name, double resistance, double distalPressure)
{
  return makeBoundaryCondition(
    name, "RESISTANCE", { { "R", resistance }, { "Pd", distalPressure } });
}

BoundaryCondition BoundaryCondition::rcr(const std::string& name, double proximalResistance,
  double capacitance, double distalResistance, double distalPressure)
{
  return makeBoundaryCondition(name, "RCR",
    { { "Rp", proximalResistance }, { "C", capacitance }, { "Rd", distalResistance },
      { "Pd", distalPressure } });
}

BoundaryCondition BoundaryCondition::coronary(const std::string& name, const CoronaryValues& v)
{
  return makeBoundaryCondition(name, "CORONARY",
    { { "Ra1", v.Ra }, { "Ca", v.Ca }, { "Ra2", v.Ram }, { "Cc", v.Cim }, { "Rv1", v.Rv },
      { "Pim", v.Pim }, { "P_v", v.Pv } });
}

// ---------------------------------------------------------------------------------------------
// Block type catalogue

namespace
{

ParameterSpec required(const std::string& name, bool nonNegative = true)
{
  return { name, ParameterKind::Scalar, false, 0.0, nonNegative };
}

ParameterSpec optional(const std::string& name, bool nonNegative = true)
{
  return { name, ParameterKind::Scalar, true, 0.0, nonNegative };
}

/// A parameter that must be > 0 (the block's equations would be singular otherwise).
ParameterSpec positive(const std::string& name)
{
  return { name, ParameterKind::Scalar, false, 0.0, true, true };
}

ParameterSpec series(const std::string& name)
{
  return { name, ParameterKind::Series, false, 0.0, false };
}

ParameterSpec list(const std::string& name)
{
  return { name, ParameterKind::List, false, 0.0, true };
}

ParameterSpec text(const std::string& name, bool isOptional)
{
  return { name, ParameterKind::Text, isOptional, 0.0, false };
}

const std::vector<BlockTypeSpec>& blockTypes()
{
  static const std::vector<BlockTypeSpec> types = {
    // Stenosis coefficients may be negative: svZeroDSolver's calibration fits them freely
    // (its calibrated VMR models contain small negative values).
    { "BloodVessel", BlockCategory::Vessel,
      { required("R_poiseuille"), optional("C"), optional("L"),
        optional("stenosis_coefficient", false) } },
    { "BloodVesselCRL", BlockCategory::Vessel,
      { required("R_poiseuille"), optional("C"), optional("L"),
        optional("stenosis_coefficient", false) } },
    { "BloodVesselRC", BlockCategory::Vessel, { positive("Rpd"), required("Cp") } },
    { "ChamberSphere", BlockCategory::Vessel,
      { required("rho"), required("thick0"), positive("radius0"), required("W1", false),
        required("W2", false), required("eta", false), required("sigma_max", false),
        required("alpha_max", false), required("alpha_min", false), required("tsys", false),
        required("tdias", false), positive("steepness") } },
    { "NORMAL_JUNCTION", BlockCategory::Junction, {} },
    { "BloodVesselJunction", BlockCategory::Junction,
      { list("R_poiseuille"), list("L"),
        { "stenosis_coefficient", ParameterKind::List, false, 0.0, false } } },
    { "resistive_junction", BlockCategory::Junction, { list("R") } },
    { "FLOW", BlockCategory::BoundaryCondition, { series("Q") } },
    { "PRESSURE", BlockCategory::BoundaryCondition, { series("P") } },
    { "RESISTANCE", BlockCategory::BoundaryCondition,
      { required("R"), required("Pd", false) } },
    { "RCR", BlockCategory::BoundaryCondition,
      { required("Rp"), required("C"), required("Rd"),
        { "Pd", ParameterKind::Series, true, 0.0, false } } }, // Pd(t) as svZeroDSolver allows
    { "CORONARY", BlockCategory::BoundaryCondition,
      { required("Ra1"), required("Ra2"), positive("Rv1"), required("Ca"), positive("Cc"),
        series("Pim"), required("P_v", false), text("closed_loop_outlet", true) } },
    { "CORONARY_VAR_RES", BlockCategory::BoundaryCondition,
      { required("Ra1"), positive("Rv1"), required("Ca"), positive("Cc"), series("Pim"),
        required("P_v", false), required("Ra2_min"), required("Ra2_max"), positive("T_vc"),
        positive("T_vr"), text("closed_loop_outlet", true) } },
    { "ClosedLoopRCR", BlockCategory::BoundaryCondition,
      { required("Rp"), required("C"), required("Rd"), text("closed_loop_outlet", true) } },
    { "ClosedLoopCoronaryLeft", BlockCategory::BoundaryCondition,
      { required("Ra"), required("Ram"), required("Rv"), required("Ca"), required("Cim") } },
    { "ClosedLoopCoronaryRight", BlockCategory::BoundaryCondition,
      { required("Ra"), required("Ram"), required("Rv"), required("Ca"), required("Cim") } },
    { "ClosedLoopHeartAndPulmonary", BlockCategory::Heart,
      { positive("Tsa"), positive("tpwave"), required("Erv_s"), required("Elv_s"),
        required("iml"), required("imr"), required("Lra_v"), required("Rra_v"),
        required("Lrv_a"), required("Rrv_a"), required("Lla_v"), required("Rla_v"),
        required("Llv_a"), required("Rlv_ao"), required("Vrv_u", false),
        required("Vlv_u", false), positive("Rpd"), required("Cp"), required("Cpa"),
        required("Kxp_ra", false), required("Kxv_ra", false), required("Kxp_la", false),
        required("Kxv_la", false), required("Emax_ra"), required("Emax_la"),
        required("Vaso_ra", false), required("Vaso_la", false) } },
    { "ValveTanh", BlockCategory::Valve,
      { required("Rmax"), required("Rmin"), required("Steepness"),
        text("upstream_block", false), text("downstream_block", false) } },
    { "PiecewiseValve", BlockCategory::Valve,
      { required("Rmax"), required("Rmin"), text("upstream_block", false),
        text("downstream_block", false) } },
    { "ChamberElastanceInductor", BlockCategory::Chamber,
      { required("Emax"), required("Emin"), required("Vrd", false), required("Vrs", false),
        required("Impedance") } },
    { "ChamberElastanceInductorExponential", BlockCategory::Chamber,
      { required("Emax"), required("Impedance"), required("Kxp", false), required("Kxv", false),
        required("Vaso", false) } },
    { "LinearElastanceChamber", BlockCategory::Chamber,
      { required("Emax"), required("Epass"), required("Vrest", false) } },
  };
  return types;
}

} // namespace

const ParameterSpec* BlockTypeSpec::find(const std::string& parameterName) const
{
  for (const auto& parameter : parameters)
  {
    if (parameter.name == parameterName)
    {
      return &parameter;
    }
  }
  return nullptr;
}

const BlockTypeSpec* findBlockType(const std::string& type)
{
  for (const auto& spec : blockTypes())
  {
    if (spec.type == type)
    {
      return &spec;
    }
  }
  return nullptr;
}

bool isKnownUnsupportedBlockType(const std::string& type)
{
  static const std::set<std::string> unsupported = { "SimplifiedRCR" };
  return unsupported.count(type) > 0;
}

std::string categoryName(BlockCategory category)
{
  switch (category)
  {
    case BlockCategory::Vessel:
      return "vessel";
    case BlockCategory::Junction:
      return "junction";
    case BlockCategory::BoundaryCondition:
      return "boundary condition";
    case BlockCategory::Chamber:
      return "chamber";
    case BlockCategory::Valve:
      return "valve";
    case BlockCategory::Heart:
      return "closed-loop heart";
  }
  return "block";
}

// ---------------------------------------------------------------------------------------------
// Validation

namespace
{

std::string describe(BlockCategory category, const std::string& type, const std::string& name)
{
  return type + " " + categoryName(category) + " '" + name + "'";
}

std::string formatNumber(double value)
{
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

void checkParameterValue(
  const ParameterSpec& spec, const ParameterValue& value, const std::string& where)
{
  const std::string key = "parameter '" + spec.name + "' of " + where;
  if (spec.kind == ParameterKind::Text)
  {
    return;
  }
  if (value.values.empty())
  {
    throw InputError("Empty " + key);
  }
  for (double v : value.values)
  {
    if (!std::isfinite(v))
    {
      throw InputError("Non-finite value in " + key);
    }
    if (spec.positive && !(v > 0.0))
    {
      throw InputError("Value " + formatNumber(v) + " for " + key + " must be > 0");
    }
    if (spec.nonNegative && v < 0.0)
    {
      throw InputError("Negative value " + formatNumber(v) + " for " + key +
        " (resistances, capacitances and inductances must be >= 0)");
    }
  }
  if (spec.kind == ParameterKind::Scalar && (value.values.size() != 1 || value.isTimeSeries()))
  {
    throw InputError("Expected a single number for " + key);
  }
  if (spec.kind == ParameterKind::List && value.isTimeSeries())
  {
    throw InputError("Expected a plain list (no times) for " + key);
  }
  if (spec.kind == ParameterKind::Series)
  {
    if (value.values.size() > 1 && !value.isTimeSeries())
    {
      throw InputError("Missing time array 't' for time series " + key);
    }
    if (value.isTimeSeries() && value.times.size() != value.values.size())
    {
      throw InputError("Time series " + key + " has " + std::to_string(value.values.size()) +
        " values but 't' has " + std::to_string(value.times.size()) + " entries");
    }
    for (size_t i = 1; i < value.times.size(); ++i)
    {
      if (!(value.times[i] > value.times[i - 1]))
      {
        throw InputError("Time array 't' of " + key + " is not strictly increasing at index " +
          std::to_string(i) + " (" + formatNumber(value.times[i - 1]) + " then " +
          formatNumber(value.times[i]) + ")");
      }
    }
  }
}

/// @brief Tracks the cardiac period implied by periodic inputs so that all of them agree.
class PeriodCheck
{
public:
  void add(double period, const std::string& source)
  {
    if (!period_)
    {
      period_ = period;
      source_ = source;
      return;
    }
    if (std::abs(period - *period_) > 1e-12 * std::max(std::abs(period), std::abs(*period_)))
    {
      throw InputError("Inconsistent cardiac cycle period: " + source_ + " gives " +
        formatNumber(*period_) + " but " + source + " gives " + formatNumber(period));
    }
  }

private:
  std::optional<double> period_;
  std::string source_;
};

void checkBlock(BlockCategory category, const std::string& type, const std::string& name,
  const ParameterMap& parameters, PeriodCheck& periods)
{
  if (name.empty())
  {
    throw InputError("A " + categoryName(category) + " of type " + type + " has no name");
  }
  const BlockTypeSpec* spec = findBlockType(type);
  if (!spec)
  {
    if (isKnownUnsupportedBlockType(type))
    {
      throw UnsupportedFeatureError("Block type " + type + " (" + categoryName(category) +
        " '" + name + "') is not supported by VesselMorph's 0D solver");
    }
    throw InputError(
      "Unknown block type '" + type + "' for " + categoryName(category) + " '" + name + "'");
  }
  const std::string where = describe(category, type, name);
  if (spec->category != category)
  {
    throw InputError("Block type " + type + " cannot be used as a " + categoryName(category) +
      " ('" + name + "')");
  }
  for (const auto& [key, value] : parameters)
  {
    const ParameterSpec* parameter = spec->find(key);
    if (!parameter)
    {
      throw InputError("Unknown parameter '" + key + "' in " + where);
    }
    checkParameterValue(*parameter, value, where);
    if (value.isTimeSeries() && value.values.size() > 1 && value.periodic)
    {
      periods.add(value.times.back() - value.times.front(),
        "time series '" + key + "' of " + where);
    }
  }
  for (const auto& parameter : spec->parameters)
  {
    if (!parameter.optional && parameter.kind != ParameterKind::Text &&
      !parameters.count(parameter.name))
    {
      throw InputError("Missing parameter '" + parameter.name + "' in " + where);
    }
  }
}

} // namespace

void validateModel(const Model& model)
{
  const SimulationParameters& sim = model.simulation;
  if (sim.numberOfCardiacCycles < 1)
  {
    throw InputError("simulation_parameters: number_of_cardiac_cycles must be >= 1");
  }
  if (sim.timePointsPerCycle < 2)
  {
    throw InputError("simulation_parameters: number_of_time_pts_per_cardiac_cycle must be >= 2");
  }
  if (!(sim.absoluteTolerance > 0.0))
  {
    throw InputError("simulation_parameters: absolute_tolerance must be > 0");
  }
  if (sim.maximumNonlinearIterations < 1)
  {
    throw InputError("simulation_parameters: maximum_nonlinear_iterations must be >= 1");
  }
  if (!(sim.rhoInfinity >= 0.0 && sim.rhoInfinity <= 1.0))
  {
    throw InputError("simulation_parameters: rho_infty must be in [0, 1]");
  }
  if (sim.outputInterval < 1)
  {
    throw InputError("simulation_parameters: output_interval must be >= 1");
  }
  if (sim.cardiacPeriod && !(*sim.cardiacPeriod > 0.0))
  {
    throw InputError("simulation_parameters: cardiac_period must be > 0");
  }
  if (sim.useCycleToCycleError)
  {
    if (sim.numberOfCardiacCycles < 2)
    {
      throw InputError("simulation_parameters: use_cycle_to_cycle_error needs "
                       "number_of_cardiac_cycles >= 2");
    }
    if (!(sim.cycleToCyclePercentError > 0.0))
    {
      throw InputError("simulation_parameters: sim_cycle_to_cycle_percent_error must be > 0");
    }
  }
  if (model.boundaryConditions.empty() && model.chambers.empty())
  {
    throw InputError("The model has no boundary conditions");
  }
  PeriodCheck periods;
  std::set<std::string> names;
  auto addName = [&names](const std::string& name, const std::string& what) {
    if (!names.insert(name).second)
    {
      throw InputError("Duplicate block name '" + name + "' (" + what + ")");
    }
  };
  for (const auto& vessel : model.vessels)
  {
    checkBlock(BlockCategory::Vessel, vessel.type, vessel.name, vessel.parameters, periods);
    addName(vessel.name, "vessel");
  }
  for (const auto& bc : model.boundaryConditions)
  {
    checkBlock(BlockCategory::BoundaryCondition, bc.type, bc.name, bc.parameters, periods);
    addName(bc.name, "boundary condition");
  }
  for (const auto& junction : model.junctions)
  {
    checkBlock(
      BlockCategory::Junction, junction.type, junction.name, junction.parameters, periods);
    addName(junction.name, "junction");
  }
  for (const auto& valve : model.valves)
  {
    checkBlock(BlockCategory::Valve, valve.type, valve.name, valve.parameters, periods);
    addName(valve.name, "valve");
  }
  for (const auto& chamber : model.chambers)
  {
    checkBlock(BlockCategory::Chamber, chamber.type, chamber.name, chamber.parameters, periods);
    addName(chamber.name, "chamber");
  }
  if (model.closedLoopHeart)
  {
    const ClosedLoopHeart& heart = *model.closedLoopHeart;
    checkBlock(BlockCategory::Heart, "ClosedLoopHeartAndPulmonary", "CLH", heart.parameters,
      periods);
    if (!(heart.cardiacPeriod > 0.0))
    {
      throw InputError("cardiac_cycle_period of ClosedLoopHeartAndPulmonary must be > 0");
    }
    periods.add(heart.cardiacPeriod, "cardiac_cycle_period of ClosedLoopHeartAndPulmonary");
    for (const char* name : { "CLH", "J_heart_inlet", "J_heart_outlet" })
    {
      addName(name, "closed-loop heart");
    }
    if (sim.steadyInitial)
    {
      throw InputError("steady_initial is not compatible with ClosedLoopHeartAndPulmonary; "
                       "set it to false and give an initial_condition");
    }
  }
  else
  {
    for (const auto& bc : model.boundaryConditions)
    {
      if (bc.type.rfind("ClosedLoop", 0) == 0 && bc.type != "ClosedLoopRCR")
      {
        throw InputError(bc.type + " boundary condition '" + bc.name +
          "' needs a ClosedLoopHeartAndPulmonary block");
      }
    }
  }
  if (sim.cardiacPeriod)
  {
    periods.add(*sim.cardiacPeriod, "simulation_parameters.cardiac_period");
  }

  auto requireBlock = [&names](const std::string& name, const std::string& referrer) {
    if (!names.count(name))
    {
      throw InputError(referrer + " refers to unknown block '" + name + "'");
    }
  };
  for (const auto& bc : model.boundaryConditions)
  {
    if (bc.coupledBlock == "ClosedLoopHeartAndPulmonary")
    {
      if (!model.closedLoopHeart || bc.coupledAtInlet)
      {
        throw InputError("Coupling block '" + bc.name +
          "' can only attach to the outlet of a ClosedLoopHeartAndPulmonary block");
      }
    }
    else if (!bc.coupledBlock.empty())
    {
      requireBlock(bc.coupledBlock, "Coupling block '" + bc.name + "'");
    }
  }
  for (const auto& vessel : model.vessels)
  {
    if (!vessel.inletBoundary.empty())
    {
      requireBlock(vessel.inletBoundary, "Inlet of vessel '" + vessel.name + "'");
    }
    if (!vessel.outletBoundary.empty())
    {
      requireBlock(vessel.outletBoundary, "Outlet of vessel '" + vessel.name + "'");
    }
  }
  for (const auto& junction : model.junctions)
  {
    if (junction.inlets.empty() || junction.outlets.empty())
    {
      throw InputError("Junction '" + junction.name + "' needs at least one inlet and one outlet");
    }
    for (const auto& name : junction.inlets)
    {
      requireBlock(name, "Junction '" + junction.name + "'");
    }
    for (const auto& name : junction.outlets)
    {
      requireBlock(name, "Junction '" + junction.name + "'");
    }
    if (junction.type == "BloodVesselJunction")
    {
      if (junction.inlets.size() != 1)
      {
        throw InputError(
          "BloodVesselJunction '" + junction.name + "' must have exactly one inlet");
      }
      for (const auto& [key, value] : junction.parameters)
      {
        if (value.values.size() != junction.outlets.size())
        {
          throw InputError("Parameter '" + key + "' of BloodVesselJunction '" + junction.name +
            "' has " + std::to_string(value.values.size()) + " values for " +
            std::to_string(junction.outlets.size()) + " outlets");
        }
      }
    }
    if (junction.type == "resistive_junction")
    {
      const size_t ports = junction.inlets.size() + junction.outlets.size();
      if (junction.parameters.at("R").values.size() != ports)
      {
        throw InputError("Parameter 'R' of resistive_junction '" + junction.name +
          "' needs one value per inlet and outlet (" + std::to_string(ports) + ")");
      }
    }
  }
  if (model.closedLoopHeart)
  {
    for (const auto& name : model.closedLoopHeart->outletBlocks)
    {
      requireBlock(name, "outlet_blocks of ClosedLoopHeartAndPulmonary");
    }
  }
  for (const auto& valve : model.valves)
  {
    requireBlock(valve.upstream, "Upstream of valve '" + valve.name + "'");
    requireBlock(valve.downstream, "Downstream of valve '" + valve.name + "'");
  }
  for (const auto& chamber : model.chambers)
  {
    if (!chamber.activation)
    {
      throw InputError("Missing activation_function for chamber '" + chamber.name + "'");
    }
  }
}

} // namespace vesselmorph::zerod
