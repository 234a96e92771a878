// CSV layouts, output options, the command-line program and solver failures.

#include "ZeroDCsv.h"
#include "ZeroDJson.h"
#include "ZeroDSolver.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace vesselmorph::zerod;
namespace fs = std::filesystem;

namespace
{

/// FLOW (steady 5) → BloodVessel R=100 → RESISTANCE R=100, Pd=100.
Model singleVessel()
{
  Model model;
  model.simulation.numberOfCardiacCycles = 2;
  model.simulation.timePointsPerCycle = 5;
  model.simulation.absoluteTolerance = 1e-10;
  Vessel vessel = Vessel::bloodVessel("branch0_seg0", 100.0);
  vessel.inletBoundary = "INFLOW";
  vessel.outletBoundary = "OUT";
  model.vessels = { vessel };
  model.boundaryConditions = { BoundaryCondition::steadyFlow("INFLOW", 5.0),
    BoundaryCondition::resistance("OUT", 100.0, 100.0) };
  return model;
}

std::vector<std::string> lines(const std::string& text)
{
  std::vector<std::string> result;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
  {
    result.push_back(line);
  }
  return result;
}

std::vector<double> numbers(const std::string& line)
{
  std::vector<double> values;
  std::istringstream in(line.substr(line.find(',') + 1));
  for (std::string field; std::getline(in, field, ',');)
  {
    values.push_back(field.empty() ? std::nan("") : std::stod(field));
  }
  return values;
}

std::string csv(const Result& result)
{
  std::ostringstream out;
  writeCsv(result, out);
  return out.str();
}

} // namespace

TEST(ZeroDOutput, VesselCsvHasSvZeroDSolverColumns)
{
  const auto rows = lines(csv(solve(singleVessel())));
  ASSERT_EQ(rows.size(), 1u + 5u);
  EXPECT_EQ(rows[0], "name,time,flow_in,flow_out,pressure_in,pressure_out");
  EXPECT_EQ(rows[1].rfind("branch0_seg0,", 0), 0u);
  const auto last = numbers(rows.back());
  ASSERT_EQ(last.size(), 5u);
  EXPECT_DOUBLE_EQ(last[0], 1.0);
  EXPECT_NEAR(last[1], 5.0, 1e-9);
  EXPECT_NEAR(last[3], 1100.0, 1e-6);
  EXPECT_NEAR(last[4], 600.0, 1e-6);
}

TEST(ZeroDOutput, VariableCsvWithDerivativesAndMeans)
{
  Model model = singleVessel();
  model.simulation.outputVariableBased = true;
  model.simulation.outputDerivative = true;
  model.simulation.outputMeanOnly = true;
  const auto rows = lines(csv(solve(model)));
  ASSERT_EQ(rows.size(), 1u + 4u); // flow and pressure of two nodes
  EXPECT_EQ(rows[0], "name,time,y,ydot");
  EXPECT_EQ(rows[1].rfind("flow:INFLOW:branch0_seg0,,", 0), 0u);
  EXPECT_EQ(rows[4].rfind("pressure:branch0_seg0:OUT,,", 0), 0u);
  EXPECT_NEAR(numbers(rows[4])[1], 600.0, 1e-6);
}

TEST(ZeroDOutput, AllCyclesWithOutputInterval)
{
  Model model = singleVessel();
  model.simulation.outputAllCycles = true;
  model.simulation.outputInterval = 2;
  const Result result = solve(model);
  // 9 time points over two cycles, every second one kept.
  ASSERT_EQ(result.times.size(), 5u);
  EXPECT_DOUBLE_EQ(result.times[1], 0.5);
  EXPECT_DOUBLE_EQ(result.times.back(), 2.0);
}

TEST(ZeroDSolverErrors, NewtonIterationLimitIsReported)
{
  Model model = singleVessel();
  model.vessels[0].parameters["stenosis_coefficient"] = 50.0;
  model.simulation.maximumNonlinearIterations = 1;
  try
  {
    solve(model);
    FAIL() << "no exception";
  }
  catch (const SolverError& error)
  {
    EXPECT_NE(std::string(error.what()).find("Newton iterations did not converge"),
      std::string::npos)
      << error.what();
  }
}

TEST(ZeroDSolverErrors, UndeterminedPressureIsSingular)
{
  // Flow prescribed at both ends: the pressure level is undetermined.
  Model model = singleVessel();
  model.boundaryConditions[1] = BoundaryCondition::steadyFlow("OUT", 5.0);
  try
  {
    solve(model);
    FAIL() << "no exception";
  }
  catch (const SolverError& error)
  {
    EXPECT_NE(std::string(error.what()).find("singular"), std::string::npos) << error.what();
  }
}

TEST(ZeroDCommandLine, WritesCsvAndReportsBadInput)
{
  const fs::path directory = fs::temp_directory_path() / "vesselmorph-zerod-cli-test";
  fs::create_directories(directory);
  const fs::path input = directory / "model.json";
  const fs::path output = directory / "result.csv";
  std::ofstream(input) << R"({
    "simulation_parameters": {"number_of_cardiac_cycles": 2,
                              "number_of_time_pts_per_cardiac_cycle": 5},
    "vessels": [{"vessel_id": 0, "vessel_name": "v0", "zero_d_element_type": "BloodVessel",
                 "zero_d_element_values": {"R_poiseuille": 100.0},
                 "boundary_conditions": {"inlet": "IN", "outlet": "OUT"}}],
    "boundary_conditions": [
      {"bc_name": "IN", "bc_type": "FLOW", "bc_values": {"Q": [5.0], "t": [0.0]}},
      {"bc_name": "OUT", "bc_type": "PRESSURE", "bc_values": {"P": [10.0], "t": [0.0]}}]
  })";
  const std::string program = VESSELMORPH_ZEROD_EXECUTABLE;
  ASSERT_EQ(std::system(("\"" + program + "\" \"" + input.string() + "\" \"" +
                          output.string() + "\"")
                          .c_str()),
    0);
  std::ifstream result(output);
  std::string header;
  std::getline(result, header);
  EXPECT_EQ(header, "name,time,flow_in,flow_out,pressure_in,pressure_out");

  std::ofstream(input) << "{ not json";
  const fs::path errors = directory / "errors.txt";
  EXPECT_NE(std::system(("\"" + program + "\" \"" + input.string() + "\" \"" +
                          output.string() + "\" 2> \"" + errors.string() + "\"")
                          .c_str()),
    0);
  std::ifstream errorText(errors);
  std::stringstream message;
  message << errorText.rdbuf();
  EXPECT_NE(message.str().find("Malformed JSON"), std::string::npos) << message.str();
  fs::remove_all(directory);
}

TEST(ZeroDOutput, CycleToCycleErrorAddsCyclesUntilCapsSettle)
{
  // Slow coronary bed (time constant ≫ period): more cycles than requested are needed.
  Model model = singleVessel();
  model.simulation.numberOfCardiacCycles = 2;
  model.simulation.timePointsPerCycle = 11;
  model.simulation.steadyInitial = false;
  model.simulation.useCycleToCycleError = true;
  model.simulation.cycleToCyclePercentError = 1.0;
  BoundaryCondition coronary;
  coronary.name = "OUT";
  coronary.type = "CORONARY";
  coronary.parameters = { { "Ra1", 100.0 }, { "Ra2", 100.0 }, { "Rv1", 100.0 }, { "Ca", 1e-3 },
    { "Cc", 1e-3 }, { "Pim", ParameterValue({ 0.0, 1.0 }, { 0.0, 0.0 }) }, { "P_v", 0.0 } };
  model.boundaryConditions[1] = coronary;
  const Result result = solve(model);
  EXPECT_TRUE(result.cycleToCycleConverged);
  EXPECT_GT(result.simulatedCycles, 2);
  EXPECT_EQ(result.times.size(), 11u);
}

TEST(ZeroDOutput, ModelBuiltInCppWritesSolvableJson)
{
  Model model = singleVessel();
  model.vessels[0].parameters["stenosis_coefficient"] = 2.0;
  model.boundaryConditions[0] =
    BoundaryCondition::flow("INFLOW", { 0.0, 0.5, 1.0 }, { 4.0, 6.0, 4.0 });
  const Result direct = solve(model);
  const Result viaJson = solve(parseModelText(toJson(model).dump()));
  ASSERT_EQ(direct.y.cols(), viaJson.y.cols());
  EXPECT_EQ((direct.y - viaJson.y).cwiseAbs().maxCoeff(), 0.0);
}
