// Analytic checks of the 0D solver on models built in C++.

#include "ZeroDJson.h"
#include "ZeroDSolver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

using namespace vesselmorph::zerod;

namespace
{

Model steadyModel()
{
  Model model;
  model.simulation.numberOfCardiacCycles = 2;
  model.simulation.timePointsPerCycle = 5;
  model.simulation.absoluteTolerance = 1e-10;
  return model;
}

double last(const Result& result, int variable)
{
  return result.y(variable, result.y.cols() - 1);
}

} // namespace

TEST(ZeroDAnalytic, SeriesResistancesGiveExactPressureDrops)
{
  Model model = steadyModel();
  Vessel first = Vessel::bloodVessel("first", 100.0);
  first.inletBoundary = "INFLOW";
  Vessel second = Vessel::bloodVessel("second", 50.0);
  second.outletBoundary = "OUT";
  model.vessels = { first, second };
  model.junctions = { Junction::normal("J0", { "first" }, { "second" }) };
  model.boundaryConditions = { BoundaryCondition::steadyFlow("INFLOW", 5.0),
    BoundaryCondition::resistance("OUT", 200.0, 10.0) };

  const Result result = solve(model);
  const auto* a = result.findVessel("first");
  const auto* b = result.findVessel("second");
  ASSERT_TRUE(a && b);
  EXPECT_NEAR(last(result, a->flowIn), 5.0, 1e-9);
  EXPECT_NEAR(last(result, b->flowOut), 5.0, 1e-9);
  EXPECT_NEAR(last(result, b->pressureOut), 10.0 + 5.0 * 200.0, 1e-7);
  EXPECT_NEAR(last(result, b->pressureIn), 10.0 + 5.0 * 250.0, 1e-7);
  EXPECT_NEAR(last(result, a->pressureIn), 10.0 + 5.0 * 350.0, 1e-7);
  EXPECT_DOUBLE_EQ(last(result, a->pressureOut), last(result, b->pressureIn));
}

TEST(ZeroDAnalytic, ParallelResistancesSplitFlowInverselyToResistance)
{
  Model model = steadyModel();
  Vessel trunk = Vessel::bloodVessel("trunk", 0.0);
  trunk.inletBoundary = "INFLOW";
  Vessel left = Vessel::bloodVessel("left", 100.0);
  left.outletBoundary = "OUT_LEFT";
  Vessel right = Vessel::bloodVessel("right", 300.0);
  right.outletBoundary = "OUT_RIGHT";
  model.vessels = { trunk, left, right };
  model.junctions = { Junction::normal("J0", { "trunk" }, { "left", "right" }) };
  model.boundaryConditions = { BoundaryCondition::steadyFlow("INFLOW", 8.0),
    BoundaryCondition::pressure("OUT_LEFT", 0.0), BoundaryCondition::pressure("OUT_RIGHT", 0.0) };

  const Result result = solve(model);
  EXPECT_NEAR(last(result, result.findVessel("left")->flowIn), 8.0 * 300.0 / 400.0, 1e-9);
  EXPECT_NEAR(last(result, result.findVessel("right")->flowIn), 8.0 * 100.0 / 400.0, 1e-9);
  EXPECT_NEAR(last(result, result.findVessel("trunk")->pressureIn),
    8.0 * 100.0 * 300.0 / 400.0, 1e-7);
}

TEST(ZeroDAnalytic, StenosisPressureDropIsQuadraticInFlow)
{
  for (double flow : { 4.0, -4.0 })
  {
    Model model = steadyModel();
    const double R = 10.0;
    const double S = 3.0;
    Vessel vessel = Vessel::bloodVessel("stenosed", R, 0.0, 0.0, S);
    vessel.inletBoundary = "INFLOW";
    vessel.outletBoundary = "OUT";
    model.vessels = { vessel };
    model.boundaryConditions = { BoundaryCondition::steadyFlow("INFLOW", flow),
      BoundaryCondition::pressure("OUT", 100.0) };

    const Result result = solve(model);
    const auto* v = result.findVessel("stenosed");
    EXPECT_NEAR(last(result, v->pressureIn) - last(result, v->pressureOut),
      R * flow + S * flow * std::abs(flow), 1e-7)
      << "flow " << flow;
  }
}

TEST(ZeroDAnalytic, RcDecayFollowsTimeConstant)
{
  // Windkessel capacitor discharging through Rd with no inflow: Pc(t) = P0·exp(−t/(Rd·C)).
  Model model;
  const double Rd = 1000.0;
  const double C = 1e-3;
  const double P0 = 100.0;
  model.simulation.numberOfCardiacCycles = 1;
  model.simulation.timePointsPerCycle = 2001;
  model.simulation.cardiacPeriod = 2.0;
  model.simulation.steadyInitial = false;
  model.simulation.outputAllCycles = true;
  model.simulation.absoluteTolerance = 1e-12;
  Vessel vessel = Vessel::bloodVessel("vessel", 10.0);
  vessel.inletBoundary = "INFLOW";
  vessel.outletBoundary = "OUT";
  model.vessels = { vessel };
  model.boundaryConditions = { BoundaryCondition::steadyFlow("INFLOW", 0.0),
    BoundaryCondition::rcr("OUT", 0.0, C, Rd, 0.0) };
  model.initialCondition.y["pressure_c:OUT"] = P0;

  const Result result = solve(model);
  const int pc = result.variableIndex("pressure_c:OUT");
  ASSERT_GE(pc, 0);
  const double tau = Rd * C;
  for (int j : { 500, 1000, 2000 })
  {
    const double t = result.times[j];
    EXPECT_NEAR(result.y(pc, j), P0 * std::exp(-t / tau), 1e-3 * P0) << "t = " << t;
  }
  EXPECT_NEAR(result.times[1000], tau, 1e-12);
}

TEST(ZeroDAnalytic, OutputsLastCycleStartingAtZeroByDefault)
{
  Model model = steadyModel();
  model.simulation.numberOfCardiacCycles = 3;
  Vessel vessel = Vessel::bloodVessel("vessel", 1.0);
  vessel.inletBoundary = "INFLOW";
  vessel.outletBoundary = "OUT";
  model.vessels = { vessel };
  model.boundaryConditions = { BoundaryCondition::flow("INFLOW", { 0.0, 0.5, 1.0 },
                                 { 1.0, 2.0, 1.0 }),
    BoundaryCondition::pressure("OUT", 0.0) };

  const Result result = solve(model);
  ASSERT_EQ(result.times.size(), 5u);
  EXPECT_DOUBLE_EQ(result.times.front(), 0.0);
  EXPECT_DOUBLE_EQ(result.times.back(), 1.0);
  // Generalized-α enforces the inflow at t + alpha_f·dt, so the node value is close, not exact.
  EXPECT_NEAR(result.y(result.findVessel("vessel")->flowIn, 2), 2.0, 1e-3);
  EXPECT_EQ(result.simulatedCycles, 3);
}

TEST(ZeroDAnalytic, PatientModelsConserveMass)
{
  // VMR models (svZeroDSolver's tests/cases/vmr): the mean inflow leaves through the outlets.
  const char* fromEnvironment = std::getenv("VESSELMORPH_SHARED_DATA");
  const std::string shared =
    fromEnvironment && *fromEnvironment ? fromEnvironment : VESSELMORPH_SHARED_DATA;
  const std::string directory = shared + "/svzerod/vmr/";
  if (!std::ifstream(directory + "0104_0001_calibrate_from_0d.json"))
  {
    GTEST_SKIP() << "VMR models not found in " << directory;
  }
  for (const char* name : { "0080_0001", "0104_0001", "0140_2001" })
  {
    const Model model = readModelFile(directory + name + "_optimal_from_0d.json");
    const Result result = solve(model);
    double inflow = 0.0;
    double outflow = 0.0;
    for (const auto& vessel : model.vessels)
    {
      const auto* variables = result.findVessel(vessel.name);
      ASSERT_NE(variables, nullptr);
      if (!vessel.inletBoundary.empty())
        inflow += result.y.row(variables->flowIn).mean();
      if (!vessel.outletBoundary.empty())
        outflow += result.y.row(variables->flowOut).mean();
    }
    EXPECT_GT(inflow, 0.0) << name;
    // Capacitances store volume within a cycle; over a periodic cycle the means nearly agree.
    EXPECT_NEAR(outflow, inflow, 0.02 * inflow) << name;
  }
}
