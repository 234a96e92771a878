// vesselmorph-zerod-bench: solve times of the 0D solver on a patient model (VMR 0080_0001,
// 215 vessels, 3 cycles of 705 points) and on a generated 20-vessel tree over two cardiac
// cycles of 1000 points. Model reading is outside the timed loop.

#include "ZeroDJson.h"
#include "ZeroDSolver.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace zerod = vesselmorph::zerod;

namespace
{

std::string sharedData()
{
  const char* fromEnvironment = std::getenv("VESSELMORPH_SHARED_DATA");
  return fromEnvironment && *fromEnvironment ? fromEnvironment : VESSELMORPH_SHARED_DATA;
}

/// Solves VMR 0080_0001 (215 vessels, 94 resistance outlets): `file` is "calibrate" (linear,
/// the input of svZeroDSolver's calibration) or "optimal" (calibrated, with stenosis terms).
void patientModel(benchmark::State& state, const std::string& file)
{
  const std::string path = sharedData() + "/svzerod/vmr/0080_0001_" + file + "_from_0d.json";
  if (!std::filesystem::exists(path))
  {
    state.SkipWithError(("missing " + path).c_str());
    return;
  }
  const zerod::Model model = zerod::readModelFile(path);
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(zerod::solve(model));
  }
  state.counters["vessels"] = double(model.vessels.size());
}

/// Binary tree of 20 vessels (children of i: 2i+1, 2i+2), RCR outlets, pulsatile inflow.
zerod::Model treeModel()
{
  constexpr int vesselCount = 20;
  zerod::Model model;
  model.simulation.numberOfCardiacCycles = 2;
  model.simulation.timePointsPerCycle = 1000;
  std::vector<double> times, flows;
  for (int i = 0; i <= 100; ++i)
  {
    times.push_back(i / 100.0);
    flows.push_back(5.0 + 4.0 * std::sin(2.0 * M_PI * i / 100.0));
  }
  model.boundaryConditions.push_back(zerod::BoundaryCondition::flow("INFLOW", times, flows));
  for (int i = 0; i < vesselCount; ++i)
  {
    const double generation = std::floor(std::log2(i + 1.0));
    const double stenosis = i % 7 == 3 ? 0.05 : 0.0;
    zerod::Vessel vessel = zerod::Vessel::bloodVessel("vessel" + std::to_string(i),
      50.0 * std::pow(1.6, generation), 1e-5, 0.5, stenosis);
    if (i == 0)
    {
      vessel.inletBoundary = "INFLOW";
    }
    std::vector<std::string> children;
    for (int child : { 2 * i + 1, 2 * i + 2 })
    {
      if (child < vesselCount)
        children.push_back("vessel" + std::to_string(child));
    }
    if (children.empty())
    {
      vessel.outletBoundary = "OUT" + std::to_string(i);
      model.boundaryConditions.push_back(
        zerod::BoundaryCondition::rcr(vessel.outletBoundary, 500.0, 1e-4, 5000.0, 0.0));
    }
    else
    {
      model.junctions.push_back(
        zerod::Junction::normal("J" + std::to_string(i), { vessel.name }, children));
    }
    model.vessels.push_back(vessel);
  }
  return model;
}

void twentyVesselTree(benchmark::State& state)
{
  const zerod::Model model = treeModel();
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(zerod::solve(model));
  }
}

} // namespace

BENCHMARK_CAPTURE(patientModel, calibrate, std::string("calibrate"))
  ->Unit(benchmark::kMillisecond)
  ->Repetitions(5)
  ->ReportAggregatesOnly();
BENCHMARK_CAPTURE(patientModel, optimal, std::string("optimal"))
  ->Unit(benchmark::kMillisecond)
  ->Repetitions(5)
  ->ReportAggregatesOnly();
BENCHMARK(twentyVesselTree)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK_MAIN();
