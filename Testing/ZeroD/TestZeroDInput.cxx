// Invalid input must raise InputError with a message naming the problem.

#include "ZeroDJson.h"
#include "ZeroDSolver.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

using namespace vesselmorph::zerod;
using vesselmorph::InputError;
using nlohmann::json;

namespace
{

json validInput()
{
  return json::parse(R"({
    "simulation_parameters": {"number_of_cardiac_cycles": 2,
                              "number_of_time_pts_per_cardiac_cycle": 5},
    "vessels": [{"vessel_id": 0, "vessel_name": "branch0_seg0", "vessel_length": 10.0,
                 "zero_d_element_type": "BloodVessel",
                 "zero_d_element_values": {"R_poiseuille": 100.0},
                 "boundary_conditions": {"inlet": "INFLOW", "outlet": "OUT"}}],
    "boundary_conditions": [
      {"bc_name": "INFLOW", "bc_type": "FLOW", "bc_values": {"Q": [5.0, 5.0], "t": [0.0, 1.0]}},
      {"bc_name": "OUT", "bc_type": "RESISTANCE", "bc_values": {"R": 100.0, "Pd": 100.0}}]
  })");
}

/// The InputError message raised for `input` (empty if none is raised).
std::string inputError(const json& input)
{
  try
  {
    solve(parseModel(input));
  }
  catch (const InputError& error)
  {
    return error.what();
  }
  return {};
}

#define EXPECT_MESSAGE_CONTAINS(message, text)                                                 \
  EXPECT_NE((message).find(text), std::string::npos) << "message: '" << (message) << "'"

} // namespace

TEST(ZeroDInput, ValidInputSolves)
{
  const Result result = solve(parseModel(validInput()));
  EXPECT_NEAR(result.y(result.findVessel("branch0_seg0")->pressureIn, 0), 1100.0, 1e-6);
}

TEST(ZeroDInput, MalformedJson)
{
  // The second is a number too large for a double: found by fuzzing (it escaped as json::out_of_range).
  for (const char* text : { "{\"simulation_parameters\": {", "{\"vessels\": [1e99999]}" })
  {
    try
    {
      parseModelText(text);
      FAIL() << "no exception for " << text;
    }
    catch (const InputError& error)
    {
      EXPECT_MESSAGE_CONTAINS(std::string(error.what()), "Malformed JSON");
    }
  }
}

TEST(ZeroDInput, MissingKeys)
{
  json input = validInput();
  input.erase("boundary_conditions");
  EXPECT_MESSAGE_CONTAINS(inputError(input), "Missing key 'boundary_conditions'");

  input = validInput();
  input["boundary_conditions"][1].erase("bc_type");
  EXPECT_MESSAGE_CONTAINS(inputError(input), "Missing key 'bc_type' in boundary condition 'OUT'");

  input = validInput();
  input["boundary_conditions"][1]["bc_values"].erase("R");
  EXPECT_MESSAGE_CONTAINS(
    inputError(input), "Missing parameter 'R' in RESISTANCE boundary condition 'OUT'");

  input = validInput();
  input["simulation_parameters"].erase("number_of_cardiac_cycles");
  EXPECT_MESSAGE_CONTAINS(inputError(input), "Missing key 'number_of_cardiac_cycles'");
}

TEST(ZeroDInput, WrongTypes)
{
  json input = validInput();
  input["vessels"][0]["zero_d_element_values"]["R_poiseuille"] = "large";
  EXPECT_MESSAGE_CONTAINS(inputError(input),
    "Key 'R_poiseuille' in BloodVessel vessel 'branch0_seg0' must be a number, not string");

  input = validInput();
  input["simulation_parameters"]["steady_initial"] = 1;
  EXPECT_MESSAGE_CONTAINS(inputError(input), "'steady_initial'");
}

TEST(ZeroDInput, NegativeResistance)
{
  json input = validInput();
  input["vessels"][0]["zero_d_element_values"]["R_poiseuille"] = -100.0;
  const std::string message = inputError(input);
  EXPECT_MESSAGE_CONTAINS(message, "Negative value -100");
  EXPECT_MESSAGE_CONTAINS(message, "'R_poiseuille' of BloodVessel vessel 'branch0_seg0'");

  input = validInput();
  input["boundary_conditions"][1]["bc_values"]["R"] = -1.0;
  EXPECT_MESSAGE_CONTAINS(inputError(input), "'R' of RESISTANCE boundary condition 'OUT'");
}

TEST(ZeroDInput, MismatchedTimeSeries)
{
  json input = validInput();
  input["boundary_conditions"][0]["bc_values"]["Q"] = { 5.0, 6.0, 5.0 };
  EXPECT_MESSAGE_CONTAINS(inputError(input), "has 3 values but 't' has 2 entries");

  input = validInput();
  input["boundary_conditions"][0]["bc_values"]["Q"] = { 5.0, 6.0, 5.0 };
  input["boundary_conditions"][0]["bc_values"]["t"] = { 0.0, 0.7, 0.5 };
  EXPECT_MESSAGE_CONTAINS(inputError(input), "not strictly increasing");

  input = validInput();
  input["boundary_conditions"][0]["bc_values"]["Q"] = json::array();
  input["boundary_conditions"][0]["bc_values"]["t"] = json::array();
  EXPECT_MESSAGE_CONTAINS(inputError(input), "Empty parameter 'Q' of FLOW boundary condition");
}

TEST(ZeroDInput, InconsistentPeriod)
{
  json input = validInput();
  input["simulation_parameters"]["cardiac_period"] = 1.2;
  EXPECT_MESSAGE_CONTAINS(inputError(input), "Inconsistent cardiac cycle period");
}

TEST(ZeroDInput, UnknownNames)
{
  json input = validInput();
  input["boundary_conditions"][1]["bc_type"] = "WINDKESSEL";
  EXPECT_MESSAGE_CONTAINS(inputError(input), "Unknown block type 'WINDKESSEL'");

  input = validInput();
  input["boundary_conditions"][1]["bc_values"]["Rp"] = 1.0;
  EXPECT_MESSAGE_CONTAINS(
    inputError(input), "Unknown parameter 'Rp' in RESISTANCE boundary condition 'OUT'");

  input = validInput();
  input["vessels"][0]["boundary_conditions"]["outlet"] = "OUTLET";
  EXPECT_MESSAGE_CONTAINS(
    inputError(input), "Outlet of vessel 'branch0_seg0' refers to unknown block 'OUTLET'");
}

TEST(ZeroDInput, DanglingVessel)
{
  json input = validInput();
  input["vessels"][0]["boundary_conditions"].erase("outlet");
  const std::string message = inputError(input);
  EXPECT_MESSAGE_CONTAINS(message, "Block 'branch0_seg0' has 1 inlet and 0 outlet connections");
}

TEST(ZeroDInput, ProgrammaticModelIsValidatedToo)
{
  Model model;
  model.simulation.numberOfCardiacCycles = 1;
  model.simulation.timePointsPerCycle = 3;
  Vessel vessel = Vessel::bloodVessel("v", 1.0, -1e-6);
  vessel.inletBoundary = "IN";
  vessel.outletBoundary = "OUT";
  model.vessels = { vessel };
  model.boundaryConditions = { BoundaryCondition::steadyFlow("IN", 1.0),
    BoundaryCondition::pressure("OUT", 0.0) };
  EXPECT_THROW(solve(model), InputError);
}

TEST(ZeroDInput, ZeroWhereTheEquationsNeedPositive)
{
  json input = validInput();
  input["boundary_conditions"][1] = json::parse(R"({"bc_name": "OUT", "bc_type": "CORONARY",
    "bc_values": {"Ra1": 100.0, "Ra2": 100.0, "Rv1": 100.0, "Ca": 1e-4, "Cc": 0.0,
                  "Pim": [0.0, 0.0], "t": [0.0, 1.0], "P_v": 0.0}})");
  EXPECT_MESSAGE_CONTAINS(
    inputError(input), "Value 0 for parameter 'Cc' of CORONARY boundary condition 'OUT' must be > 0");
}

TEST(ZeroDInput, IntegerOutOfRange)
{
  json input = validInput();
  input["simulation_parameters"]["number_of_time_pts_per_cardiac_cycle"] = 1e3;
  EXPECT_MESSAGE_CONTAINS(inputError(input), "must be an integer, not number");
  input["simulation_parameters"]["number_of_time_pts_per_cardiac_cycle"] = 5000000000LL;
  EXPECT_MESSAGE_CONTAINS(inputError(input), "is out of range");
}
