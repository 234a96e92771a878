#include "ZeroDJson.h"
#include "ZeroDBlockTypes.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace vesselmorph::zerod
{

namespace
{

using nlohmann::json;

std::string typeName(const json& value)
{
  return value.type_name();
}

const json& member(const json& object, const std::string& key, const std::string& where)
{
  auto it = object.find(key);
  if (it == object.end())
  {
    throw InputError("Missing key '" + key + "' in " + where);
  }
  return *it;
}

const json& objectMember(const json& object, const std::string& key, const std::string& where)
{
  const json& value = member(object, key, where);
  if (!value.is_object())
  {
    throw InputError(
      "Key '" + key + "' in " + where + " must be an object, not " + typeName(value));
  }
  return value;
}

double toNumber(const json& value, const std::string& key, const std::string& where)
{
  if (!value.is_number())
  {
    throw InputError(
      "Key '" + key + "' in " + where + " must be a number, not " + typeName(value));
  }
  return value.get<double>();
}

int toInteger(const json& value, const std::string& key, const std::string& where)
{
  if (!value.is_number_integer())
  {
    throw InputError(
      "Key '" + key + "' in " + where + " must be an integer, not " + typeName(value));
  }
  const long long integer = value.get<long long>();
  if (integer < std::numeric_limits<int>::min() || integer > std::numeric_limits<int>::max() ||
    (value.is_number_unsigned() && value.get<unsigned long long>() >
        static_cast<unsigned long long>(std::numeric_limits<int>::max())))
  {
    throw InputError("Key '" + key + "' in " + where + " is out of range");
  }
  return static_cast<int>(integer);
}

bool toBoolean(const json& value, const std::string& key, const std::string& where)
{
  if (!value.is_boolean())
  {
    throw InputError(
      "Key '" + key + "' in " + where + " must be true or false, not " + typeName(value));
  }
  return value.get<bool>();
}

std::string toString(const json& value, const std::string& key, const std::string& where)
{
  if (!value.is_string())
  {
    throw InputError(
      "Key '" + key + "' in " + where + " must be a string, not " + typeName(value));
  }
  return value.get<std::string>();
}

std::vector<double> toNumbers(const json& value, const std::string& key, const std::string& where)
{
  if (!value.is_array())
  {
    throw InputError(
      "Key '" + key + "' in " + where + " must be an array of numbers, not " + typeName(value));
  }
  std::vector<double> numbers;
  numbers.reserve(value.size());
  for (size_t i = 0; i < value.size(); ++i)
  {
    numbers.push_back(toNumber(value[i], key + "[" + std::to_string(i) + "]", where));
  }
  return numbers;
}

std::string stringMember(const json& object, const std::string& key, const std::string& where)
{
  return toString(member(object, key, where), key, where);
}

const json& arrayMember(const json& object, const std::string& key, const std::string& where)
{
  const json& value = member(object, key, where);
  if (!value.is_array())
  {
    throw InputError(
      "Key '" + key + "' in " + where + " must be an array, not " + typeName(value));
  }
  return value;
}

const BlockTypeSpec& requireBlockType(
  const std::string& type, BlockCategory category, const std::string& name)
{
  const BlockTypeSpec* spec = findBlockType(type);
  if (spec)
  {
    return *spec;
  }
  if (isKnownUnsupportedBlockType(type))
  {
    throw UnsupportedFeatureError("Block type " + type + " (" + categoryName(category) + " '" +
      name + "') is not supported by VesselMorph's 0D solver");
  }
  throw InputError(
    "Unknown block type '" + type + "' for " + categoryName(category) + " '" + name + "'");
}

/// Reads a block's parameter object following its type's catalogue entry.
ParameterMap readParameters(const json& values, const BlockTypeSpec& spec, const std::string& where)
{
  if (!values.is_object())
  {
    throw InputError("Parameters of " + where + " must be an object, not " + typeName(values));
  }
  bool hasSeries = false;
  for (const auto& parameter : spec.parameters)
  {
    hasSeries = hasSeries || parameter.kind == ParameterKind::Series;
  }
  ParameterMap parameters;
  for (const auto& [key, value] : values.items())
  {
    if (!key.empty() && key[0] == '_')
    {
      continue; // svZeroDSolver's convention for comments
    }
    if (key == "t" && hasSeries)
    {
      continue; // read together with the time series it belongs to
    }
    const ParameterSpec* parameter = spec.find(key);
    if (!parameter)
    {
      throw InputError("Unknown parameter '" + key + "' in " + where);
    }
    switch (parameter->kind)
    {
      case ParameterKind::Scalar:
        parameters[key] = toNumber(value, key, where);
        break;
      case ParameterKind::List:
        parameters[key] = ParameterValue::list(toNumbers(value, key, where));
        break;
      case ParameterKind::Series:
        if (value.is_number())
        {
          parameters[key] = value.get<double>();
        }
        else
        {
          std::vector<double> series = toNumbers(value, key, where);
          auto times = values.find("t");
          if (times == values.end())
          {
            if (series.size() != 1)
            {
              throw InputError("Missing time array 't' for time series '" + key + "' in " + where);
            }
            parameters[key] = series.front();
          }
          else
          {
            parameters[key] = ParameterValue(toNumbers(*times, "t", where), std::move(series));
          }
        }
        break;
      case ParameterKind::Text:
        break; // names and flags: handled by the caller
    }
  }
  return parameters;
}

SimulationParameters readSimulationParameters(const json& input)
{
  const std::string where = "simulation_parameters";
  const json& sim = objectMember(input, where, "the input");
  SimulationParameters p;
  if (sim.contains("coupled_simulation") &&
    toBoolean(sim["coupled_simulation"], "coupled_simulation", where))
  {
    throw UnsupportedFeatureError("Coupled simulations (coupled_simulation) are not supported");
  }
  p.numberOfCardiacCycles =
    toInteger(member(sim, "number_of_cardiac_cycles", where), "number_of_cardiac_cycles", where);
  p.timePointsPerCycle = toInteger(member(sim, "number_of_time_pts_per_cardiac_cycle", where),
    "number_of_time_pts_per_cardiac_cycle", where);
  auto readNumber = [&](const char* key, double& target) {
    if (sim.contains(key))
    {
      target = toNumber(sim[key], key, where);
    }
  };
  auto readInteger = [&](const char* key, int& target) {
    if (sim.contains(key))
    {
      target = toInteger(sim[key], key, where);
    }
  };
  auto readBoolean = [&](const char* key, bool& target) {
    if (sim.contains(key))
    {
      target = toBoolean(sim[key], key, where);
    }
  };
  readNumber("absolute_tolerance", p.absoluteTolerance);
  readInteger("maximum_nonlinear_iterations", p.maximumNonlinearIterations);
  readBoolean("steady_initial", p.steadyInitial);
  readNumber("rho_infty", p.rhoInfinity);
  readBoolean("output_all_cycles", p.outputAllCycles);
  readBoolean("output_mean_only", p.outputMeanOnly);
  readBoolean("output_variable_based", p.outputVariableBased);
  readBoolean("output_derivative", p.outputDerivative);
  readInteger("output_interval", p.outputInterval);
  readBoolean("use_cycle_to_cycle_error", p.useCycleToCycleError);
  readNumber("sim_cycle_to_cycle_percent_error", p.cycleToCyclePercentError);
  if (sim.contains("cardiac_period"))
  {
    p.cardiacPeriod = toNumber(sim["cardiac_period"], "cardiac_period", where);
  }
  return p;
}

std::string entryName(const json& entry, const char* nameKey, const std::string& section, size_t i)
{
  const std::string where = section + "[" + std::to_string(i) + "]";
  if (!entry.is_object())
  {
    throw InputError(where + " must be an object, not " + typeName(entry));
  }
  return stringMember(entry, nameKey, where);
}

void readVessels(const json& input, Model& model, std::map<int, std::string>& namesById)
{
  if (!input.contains("vessels"))
  {
    return;
  }
  const json& vessels = arrayMember(input, "vessels", "the input");
  for (size_t i = 0; i < vessels.size(); ++i)
  {
    const json& entry = vessels[i];
    Vessel vessel;
    vessel.name = entryName(entry, "vessel_name", "vessels", i);
    const std::string where = "vessel '" + vessel.name + "'";
    vessel.id = toInteger(member(entry, "vessel_id", where), "vessel_id", where);
    if (!namesById.emplace(vessel.id, vessel.name).second)
    {
      throw InputError("Duplicate vessel_id " + std::to_string(vessel.id) + " (" + where + ")");
    }
    vessel.type = stringMember(entry, "zero_d_element_type", where);
    if (entry.contains("vessel_length"))
    {
      vessel.length = toNumber(entry["vessel_length"], "vessel_length", where);
    }
    const BlockTypeSpec& spec = requireBlockType(vessel.type, BlockCategory::Vessel, vessel.name);
    vessel.parameters = readParameters(
      objectMember(entry, "zero_d_element_values", where), spec, vessel.type + " " + where);
    if (entry.contains("boundary_conditions"))
    {
      const json& bcs = objectMember(entry, "boundary_conditions", where);
      if (bcs.contains("inlet"))
      {
        vessel.inletBoundary = toString(bcs["inlet"], "boundary_conditions.inlet", where);
      }
      if (bcs.contains("outlet"))
      {
        vessel.outletBoundary = toString(bcs["outlet"], "boundary_conditions.outlet", where);
      }
    }
    model.vessels.push_back(std::move(vessel));
  }
}

void readBoundaryConditions(const json& input, Model& model)
{
  const json& bcs = arrayMember(input, "boundary_conditions", "the input");
  for (size_t i = 0; i < bcs.size(); ++i)
  {
    const json& entry = bcs[i];
    BoundaryCondition bc;
    bc.name = entryName(entry, "bc_name", "boundary_conditions", i);
    const std::string where = "boundary condition '" + bc.name + "'";
    bc.type = stringMember(entry, "bc_type", where);
    const BlockTypeSpec& spec =
      requireBlockType(bc.type, BlockCategory::BoundaryCondition, bc.name);
    const json& values = member(entry, "bc_values", where);
    bc.parameters = readParameters(values, spec, bc.type + " " + where);
    if (values.is_object() && values.contains("closed_loop_outlet"))
    {
      bc.closedLoopOutlet = toBoolean(values["closed_loop_outlet"], "closed_loop_outlet", where);
    }
    model.boundaryConditions.push_back(std::move(bc));
  }
}

std::vector<std::string> vesselNames(const json& ids, const std::string& key,
  const std::string& where, const std::map<int, std::string>& namesById)
{
  if (!ids.is_array())
  {
    throw InputError("Key '" + key + "' in " + where + " must be an array of vessel ids");
  }
  std::vector<std::string> names;
  for (const auto& id : ids)
  {
    const int vesselId = toInteger(id, key, where);
    auto it = namesById.find(vesselId);
    if (it == namesById.end())
    {
      throw InputError(where + " refers to unknown vessel_id " + std::to_string(vesselId));
    }
    names.push_back(it->second);
  }
  return names;
}

std::vector<std::string> blockNames(const json& names, const std::string& key, const std::string& where)
{
  if (!names.is_array())
  {
    throw InputError("Key '" + key + "' in " + where + " must be an array of block names");
  }
  std::vector<std::string> result;
  for (const auto& name : names)
  {
    result.push_back(toString(name, key, where));
  }
  return result;
}

void readJunctions(const json& input, Model& model, const std::map<int, std::string>& namesById)
{
  if (!input.contains("junctions"))
  {
    return;
  }
  const json& junctions = arrayMember(input, "junctions", "the input");
  for (size_t i = 0; i < junctions.size(); ++i)
  {
    const json& entry = junctions[i];
    Junction junction;
    junction.name = entryName(entry, "junction_name", "junctions", i);
    const std::string where = "junction '" + junction.name + "'";
    junction.type = stringMember(entry, "junction_type", where);
    const BlockTypeSpec& spec =
      requireBlockType(junction.type, BlockCategory::Junction, junction.name);
    if (entry.contains("junction_values"))
    {
      junction.parameters =
        readParameters(entry["junction_values"], spec, junction.type + " " + where);
    }
    if (entry.contains("inlet_vessels") || entry.contains("outlet_vessels"))
    {
      junction.inlets =
        vesselNames(member(entry, "inlet_vessels", where), "inlet_vessels", where, namesById);
      junction.outlets =
        vesselNames(member(entry, "outlet_vessels", where), "outlet_vessels", where, namesById);
    }
    else
    {
      junction.inlets = blockNames(member(entry, "inlet_blocks", where), "inlet_blocks", where);
      junction.outlets = blockNames(member(entry, "outlet_blocks", where), "outlet_blocks", where);
    }
    model.junctions.push_back(std::move(junction));
  }
}

void readValves(const json& input, Model& model)
{
  if (!input.contains("valves"))
  {
    return;
  }
  const json& valves = arrayMember(input, "valves", "the input");
  for (size_t i = 0; i < valves.size(); ++i)
  {
    const json& entry = valves[i];
    Valve valve;
    valve.name = entryName(entry, "name", "valves", i);
    const std::string where = "valve '" + valve.name + "'";
    valve.type = stringMember(entry, "type", where);
    const BlockTypeSpec& spec = requireBlockType(valve.type, BlockCategory::Valve, valve.name);
    const json& params = objectMember(entry, "params", where);
    valve.parameters = readParameters(params, spec, valve.type + " " + where);
    valve.upstream = stringMember(params, "upstream_block", where);
    valve.downstream = stringMember(params, "downstream_block", where);
    model.valves.push_back(std::move(valve));
  }
}

void readChambers(const json& input, Model& model)
{
  if (!input.contains("chambers"))
  {
    return;
  }
  const json& chambers = arrayMember(input, "chambers", "the input");
  for (size_t i = 0; i < chambers.size(); ++i)
  {
    const json& entry = chambers[i];
    Chamber chamber;
    chamber.name = entryName(entry, "name", "chambers", i);
    const std::string where = "chamber '" + chamber.name + "'";
    chamber.type = stringMember(entry, "type", where);
    const BlockTypeSpec& spec =
      requireBlockType(chamber.type, BlockCategory::Chamber, chamber.name);
    chamber.parameters =
      readParameters(objectMember(entry, "values", where), spec, chamber.type + " " + where);
    if (entry.contains("activation_function"))
    {
      const std::string activationWhere = "activation_function of " + where;
      const json& activation = objectMember(entry, "activation_function", where);
      ActivationFunction function;
      function.type = stringMember(activation, "type", activationWhere);
      for (const auto& [key, value] : activation.items())
      {
        if (key != "type" && !(key.size() > 0 && key[0] == '_'))
        {
          function.parameters[key] = toNumber(value, key, activationWhere);
        }
      }
      chamber.activation = std::move(function);
    }
    model.chambers.push_back(std::move(chamber));
  }
}

void readInitialCondition(const json& input, Model& model)
{
  auto readValues = [&](const char* section, std::map<std::string, double>& target) {
    if (!input.contains(section))
    {
      return;
    }
    const json& values = objectMember(input, section, "the input");
    for (const auto& [key, value] : values.items())
    {
      target[key] = toNumber(value, key, section);
    }
  };
  InitialCondition& ic = model.initialCondition;
  readValues("initial_condition", ic.y);
  readValues("initial_condition_d", ic.ydot);
  if (auto it = ic.y.find("pressure_all"); it != ic.y.end())
  {
    ic.pressureAll = it->second;
    ic.y.erase(it);
  }
  if (auto it = ic.y.find("flow_all"); it != ic.y.end())
  {
    ic.flowAll = it->second;
    ic.y.erase(it);
  }
}

/// external_solver_coupling_blocks: boundary-condition blocks attached to another block.
void readCouplingBlocks(const json& input, Model& model)
{
  if (!input.contains("external_solver_coupling_blocks"))
  {
    return;
  }
  const json& blocks = arrayMember(input, "external_solver_coupling_blocks", "the input");
  std::vector<BoundaryCondition> coupling;
  for (size_t i = 0; i < blocks.size(); ++i)
  {
    const json& entry = blocks[i];
    BoundaryCondition bc;
    bc.name = entryName(entry, "name", "external_solver_coupling_blocks", i);
    const std::string where = "coupling block '" + bc.name + "'";
    bc.type = stringMember(entry, "type", where);
    const BlockTypeSpec& spec =
      requireBlockType(bc.type, BlockCategory::BoundaryCondition, bc.name);
    bc.parameters = readParameters(member(entry, "values", where), spec, bc.type + " " + where);
    if (entry.contains("periodic") && !toBoolean(entry["periodic"], "periodic", where))
    {
      for (auto& [key, value] : bc.parameters)
      {
        value.periodic = false;
      }
    }
    bc.coupledBlock = stringMember(entry, "connected_block", where);
    const std::string location = stringMember(entry, "location", where);
    if (location != "inlet" && location != "outlet")
    {
      throw InputError("Key 'location' in " + where + " must be \"inlet\" or \"outlet\"");
    }
    bc.coupledAtInlet = location == "inlet";
    coupling.push_back(std::move(bc));
  }
  // svZeroDSolver creates coupling blocks before the boundary conditions.
  model.boundaryConditions.insert(
    model.boundaryConditions.begin(), coupling.begin(), coupling.end());
}

void readClosedLoop(const json& input, Model& model)
{
  if (!input.contains("closed_loop_blocks"))
  {
    return;
  }
  const json& blocks = arrayMember(input, "closed_loop_blocks", "the input");
  for (size_t i = 0; i < blocks.size(); ++i)
  {
    const std::string where = "closed_loop_blocks[" + std::to_string(i) + "]";
    const json& entry = blocks[i];
    const std::string type = stringMember(entry, "closed_loop_type", where);
    if (type != "ClosedLoopHeartAndPulmonary")
    {
      throw InputError("Unknown closed_loop_type '" + type + "' in " + where);
    }
    if (model.closedLoopHeart)
    {
      throw InputError("Only one ClosedLoopHeartAndPulmonary block is allowed (" + where + ")");
    }
    ClosedLoopHeart heart;
    heart.cardiacPeriod = toNumber(
      member(entry, "cardiac_cycle_period", where), "cardiac_cycle_period", where);
    heart.parameters = readParameters(
      objectMember(entry, "parameters", where), *findBlockType(type), type + " " + where);
    heart.outletBlocks = blockNames(member(entry, "outlet_blocks", where), "outlet_blocks", where);
    model.closedLoopHeart = std::move(heart);
  }
}

} // namespace

Model parseModel(const json& input)
{
  if (!input.is_object())
  {
    throw InputError("The 0D model input must be a JSON object, not " + typeName(input));
  }
  Model model;
  model.simulation = readSimulationParameters(input);
  if (!input.contains("boundary_conditions"))
  {
    throw InputError("Missing key 'boundary_conditions' in the input");
  }
  std::map<int, std::string> vesselNamesById;
  readClosedLoop(input, model);
  readVessels(input, model, vesselNamesById);
  readBoundaryConditions(input, model);
  readCouplingBlocks(input, model);
  readJunctions(input, model, vesselNamesById);
  readValves(input, model);
  readChambers(input, model);
  readInitialCondition(input, model);
  validateModel(model);
  return model;
}

Model parseModelText(const std::string& text)
{
  json input;
  try
  {
    input = json::parse(text);
  }
  catch (const json::exception& error) // syntax errors, and numbers out of range (found by fuzzing)
  {
    throw InputError(std::string("Malformed JSON: ") + error.what());
  }
  return parseModel(input);
}

Model readModelFile(const std::string& path)
{
  std::ifstream file(path);
  if (!file)
  {
    throw InputError("Cannot open 0D model file '" + path + "'");
  }
  std::ostringstream text;
  text << file.rdbuf();
  try
  {
    return parseModelText(text.str());
  }
  catch (const UnsupportedFeatureError& error)
  {
    throw UnsupportedFeatureError(path + ": " + error.what());
  }
  catch (const InputError& error)
  {
    throw InputError(path + ": " + error.what());
  }
}

namespace
{

json parametersToJson(const ParameterMap& parameters, const BlockTypeSpec& spec)
{
  json values = json::object();
  for (const auto& [key, value] : parameters)
  {
    const ParameterSpec* parameter = spec.find(key);
    // An optional series given as a constant (RCR's Pd) is a plain number, as svZeroDSolver writes it.
    const bool constant = !value.isTimeSeries() && value.values.size() == 1;
    const bool array = parameter &&
      (parameter->kind == ParameterKind::List ||
        (parameter->kind == ParameterKind::Series && !(parameter->optional && constant)));
    if (array)
    {
      values[key] = value.values;
      if (value.isTimeSeries())
      {
        values["t"] = value.times;
      }
    }
    else
    {
      values[key] = value.values.front();
    }
  }
  return values;
}

json simulationToJson(const SimulationParameters& p)
{
  json sim = { { "number_of_cardiac_cycles", p.numberOfCardiacCycles },
    { "number_of_time_pts_per_cardiac_cycle", p.timePointsPerCycle },
    { "absolute_tolerance", p.absoluteTolerance },
    { "maximum_nonlinear_iterations", p.maximumNonlinearIterations },
    { "steady_initial", p.steadyInitial }, { "rho_infty", p.rhoInfinity },
    { "output_all_cycles", p.outputAllCycles }, { "output_mean_only", p.outputMeanOnly },
    { "output_variable_based", p.outputVariableBased },
    { "output_derivative", p.outputDerivative }, { "output_interval", p.outputInterval },
    { "use_cycle_to_cycle_error", p.useCycleToCycleError },
    { "sim_cycle_to_cycle_percent_error", p.cycleToCyclePercentError } };
  if (p.cardiacPeriod)
  {
    sim["cardiac_period"] = *p.cardiacPeriod;
  }
  return sim;
}

} // namespace

json toJson(const Model& model)
{
  validateModel(model);
  json output;
  output["simulation_parameters"] = simulationToJson(model.simulation);

  std::map<std::string, int> vesselIds;
  std::set<int> usedIds;
  json vessels = json::array();
  for (size_t i = 0; i < model.vessels.size(); ++i)
  {
    const Vessel& vessel = model.vessels[i];
    // Vessels built in C++ may leave the id unset: number them by position.
    const int id = vessel.id >= 0 ? vessel.id : static_cast<int>(i);
    if (!usedIds.insert(id).second)
    {
      throw InputError("Duplicate vessel_id " + std::to_string(id) + " (vessel '" + vessel.name +
        "'); vessel ids must be unique to write svZeroDSolver JSON");
    }
    vesselIds[vessel.name] = id;
    json entry = { { "vessel_id", id }, { "vessel_name", vessel.name },
      { "vessel_length", vessel.length }, { "zero_d_element_type", vessel.type },
      { "zero_d_element_values",
        parametersToJson(vessel.parameters, requireBlockType(vessel.type, BlockCategory::Vessel, vessel.name)) } };
    json bcs = json::object();
    if (!vessel.inletBoundary.empty())
      bcs["inlet"] = vessel.inletBoundary;
    if (!vessel.outletBoundary.empty())
      bcs["outlet"] = vessel.outletBoundary;
    if (!bcs.empty())
      entry["boundary_conditions"] = bcs;
    vessels.push_back(std::move(entry));
  }
  output["vessels"] = std::move(vessels);

  json bcs = json::array();
  json coupling = json::array();
  for (const auto& bc : model.boundaryConditions)
  {
    json values =
      parametersToJson(bc.parameters, requireBlockType(bc.type, BlockCategory::BoundaryCondition, bc.name));
    if (bc.closedLoopOutlet)
      values["closed_loop_outlet"] = true;
    if (bc.coupledBlock.empty())
    {
      bcs.push_back({ { "bc_name", bc.name }, { "bc_type", bc.type }, { "bc_values", values } });
      continue;
    }
    const bool periodic = std::all_of(bc.parameters.begin(), bc.parameters.end(),
      [](const auto& parameter) { return parameter.second.periodic; });
    coupling.push_back({ { "name", bc.name }, { "type", bc.type },
      { "location", bc.coupledAtInlet ? "inlet" : "outlet" },
      { "connected_block", bc.coupledBlock }, { "periodic", periodic }, { "values", values } });
  }
  output["boundary_conditions"] = std::move(bcs);
  if (!coupling.empty())
    output["external_solver_coupling_blocks"] = std::move(coupling);

  json junctions = json::array();
  for (const auto& junction : model.junctions)
  {
    json entry = { { "junction_name", junction.name }, { "junction_type", junction.type } };
    auto allVessels = [&](const std::vector<std::string>& names) {
      return std::all_of(names.begin(), names.end(),
        [&](const std::string& name) { return vesselIds.count(name) > 0; });
    };
    auto ids = [&](const std::vector<std::string>& names) {
      std::vector<int> result;
      for (const auto& name : names)
        result.push_back(vesselIds.at(name));
      return result;
    };
    if (allVessels(junction.inlets) && allVessels(junction.outlets))
    {
      entry["inlet_vessels"] = ids(junction.inlets);
      entry["outlet_vessels"] = ids(junction.outlets);
    }
    else
    {
      entry["inlet_blocks"] = junction.inlets;
      entry["outlet_blocks"] = junction.outlets;
    }
    if (!junction.parameters.empty())
    {
      entry["junction_values"] = parametersToJson(
        junction.parameters, requireBlockType(junction.type, BlockCategory::Junction, junction.name));
    }
    junctions.push_back(std::move(entry));
  }
  output["junctions"] = std::move(junctions);

  if (!model.valves.empty())
  {
    json valves = json::array();
    for (const auto& valve : model.valves)
    {
      json params =
        parametersToJson(valve.parameters, requireBlockType(valve.type, BlockCategory::Valve, valve.name));
      params["upstream_block"] = valve.upstream;
      params["downstream_block"] = valve.downstream;
      valves.push_back({ { "type", valve.type }, { "name", valve.name }, { "params", params } });
    }
    output["valves"] = std::move(valves);
  }
  if (!model.chambers.empty())
  {
    json chambers = json::array();
    for (const auto& chamber : model.chambers)
    {
      json entry = { { "type", chamber.type }, { "name", chamber.name },
        { "values",
          parametersToJson(
            chamber.parameters, requireBlockType(chamber.type, BlockCategory::Chamber, chamber.name)) } };
      if (chamber.activation)
      {
        json activation = { { "type", chamber.activation->type } };
        for (const auto& [key, value] : chamber.activation->parameters)
          activation[key] = value;
        entry["activation_function"] = std::move(activation);
      }
      chambers.push_back(std::move(entry));
    }
    output["chambers"] = std::move(chambers);
  }
  if (model.closedLoopHeart)
  {
    const ClosedLoopHeart& heart = *model.closedLoopHeart;
    output["closed_loop_blocks"] = json::array({ { { "closed_loop_type", "ClosedLoopHeartAndPulmonary" },
      { "cardiac_cycle_period", heart.cardiacPeriod },
      { "parameters",
        parametersToJson(heart.parameters, *findBlockType("ClosedLoopHeartAndPulmonary")) },
      { "outlet_blocks", heart.outletBlocks } } });
  }
  const InitialCondition& ic = model.initialCondition;
  if (!ic.y.empty() || ic.pressureAll || ic.flowAll)
  {
    json initial = json::object();
    for (const auto& [name, value] : ic.y)
      initial[name] = value;
    if (ic.pressureAll)
      initial["pressure_all"] = *ic.pressureAll;
    if (ic.flowAll)
      initial["flow_all"] = *ic.flowAll;
    output["initial_condition"] = std::move(initial);
  }
  if (!ic.ydot.empty())
  {
    output["initial_condition_d"] = ic.ydot;
  }
  return output;
}

void writeModelFile(const Model& model, const std::string& path)
{
  std::ofstream file(path);
  file << toJson(model).dump(2) << '\n';
  if (!file.flush())
  {
    throw InputError("Cannot write 0D model file '" + path + "'");
  }
}

} // namespace vesselmorph::zerod
