// The 0D model built from a vessel tree: Poiseuille resistances, stenosis terms, Murray split.
#include "ZeroDModelBuilder.h"
#include "ZeroDSolver.h"

#include "IdealizedVessel.h"
#include "LumenMorphs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

using namespace vesselmorph;
using namespace vesselmorph::zerod;

namespace
{
constexpr double Pi = 3.14159265358979323846;

/** A vessel tree from the idealized centerline, with the radius narrowed by a stenosis profile. */
VesselTree tree(VesselShape shape, double radius, double areaReduction)
{
  VesselParameters p;
  p.shape = shape;
  p.radius = radius;
  p.length = 10.0;
  p.daughterLength = 6.0;
  auto c = idealizedCenterline(p);
  StenosisParameters s;
  s.areaReduction = areaReduction;
  s.width = 0.8;
  CenterlineInput input{ c.points, {}, c.radius };
  for (size_t i = 0; i < c.points.size(); ++i)
  {
    if (c.branchId[i] == 0)
    {
      input.radius[i] *= stenosisScale(c.points[i].z() - 5.0, s);
    }
  }
  for (const auto& line : c.lines)
  {
    input.lines.push_back({ line[0], line[1] });
  }
  return VesselTree::fromCenterlines(input);
}

/** Steady inlet pressure over the model's outlets' distal pressure. */
double inletPressure(const BuiltModel& built)
{
  const Result result = solve(built.model);
  const auto* v = result.findVessel(built.segments.front().name);
  return result.y(v->pressureIn, static_cast<int>(result.times.size()) - 1);
}
}

TEST(ZeroDModelBuilder, PoiseuilleTube)
{
  BuilderOptions options;
  options.inflow = 5.0;
  options.totalResistance = 1000.0;
  const auto built = buildFromTree(tree(VesselShape::Straight, 0.5, 0.0), options);
  ASSERT_EQ(built.model.vessels.size(), 1u);
  const auto& values = built.model.vessels[0].parameters;
  const double R = 8.0 * 0.04 * 10.0 / (Pi * std::pow(0.5, 4));
  EXPECT_NEAR(values.at("R_poiseuille").values.at(0), R, 1e-9 * R);
  EXPECT_NEAR(values.at("L").values.at(0), 1.06 * 10.0 / (Pi * 0.25), 1e-9);
  EXPECT_NEAR(values.at("C").values.at(0), 3.0 * 10.0 * Pi * 0.25 / (2.0 * (std::exp(-22.5267 * 0.5) * 0.0 + 1e7)), 1e-15);
  EXPECT_NEAR(values.at("stenosis_coefficient").values.at(0), 0.0, 1e-12);
  EXPECT_NEAR(inletPressure(built), (R + 1000.0) * 5.0, 1e-6 * (R + 1000.0) * 5.0);
}

TEST(ZeroDModelBuilder, StenosisIsItsOwnVesselAndRaisesThePressureDrop)
{
  BuilderOptions options;
  options.inflow = 5.0;
  options.totalResistance = 100.0;
  double previous = 0.0;
  for (double p : { 0.0, 50.0, 75.0 })
  {
    const auto built = buildFromTree(tree(VesselShape::Straight, 0.5, p), options);
    EXPECT_EQ(built.model.vessels.size(), p > 0.0 ? 3u : 1u) << p;
    // Steady flow: the drop is Q * sum(R_i + S_i Q) over the vessels in series.
    double expected = 100.0 * 5.0;
    for (const auto& v : built.model.vessels)
    {
      expected += 5.0 * (v.parameters.at("R_poiseuille").values.at(0) + v.parameters.at("stenosis_coefficient").values.at(0) * 5.0);
    }
    const double pressure = inletPressure(built);
    EXPECT_NEAR(pressure, expected, 1e-6 * expected) << p;
    EXPECT_GT(pressure, previous) << p;
    previous = pressure;
    if (p > 0.0)
    {
      // The narrowed vessel carries S = Kt rho / (2 A0^2) (A0/As - 1)^2, A0 the healthy area and
      // As about (1 - p/100) A0 (the profile's minimum lies between centerline samples).
      const auto& middle = built.model.vessels[1].parameters;
      const double A0 = Pi * 0.25;
      const double S = 1.52 * 1.06 / (2 * A0 * A0) * std::pow(1.0 / (1.0 - p / 100.0) - 1.0, 2);
      EXPECT_NEAR(middle.at("stenosis_coefficient").values.at(0), S, 0.1 * S) << p;
    }
  }
}

TEST(ZeroDModelBuilder, MurraySplitsTheFlowOfASymmetricBifurcation)
{
  BuilderOptions options;
  options.inflow = 6.0;
  const auto built = buildFromTree(tree(VesselShape::Bifurcation, 0.5, 0.0), options);
  ASSERT_EQ(built.outlets.size(), 2u);
  const Result result = solve(built.model);
  const int last = static_cast<int>(result.times.size()) - 1;
  double total = 0.0;
  for (const auto& segment : built.segments)
  {
    if (segment.branch > 0 && segment.begin == 0.0)
    {
      const auto* v = result.findVessel(segment.name);
      EXPECT_NEAR(result.y(v->flowIn, last), 3.0, 1e-6);
      total += result.y(v->flowIn, last);
    }
  }
  EXPECT_NEAR(total, 6.0, 1e-6);
}

TEST(ZeroDModelBuilder, RejectsTreesWithoutRadius)
{
  VesselParameters p;
  const auto c = idealizedCenterline(p);
  CenterlineInput input{ c.points, {}, {} };
  for (const auto& line : c.lines)
  {
    input.lines.push_back({ line[0], line[1] });
  }
  EXPECT_THROW(buildFromTree(VesselTree::fromCenterlines(input), {}), vesselmorph::InputError);
}

TEST(ZeroDModelBuilder, FlowFiles)
{
  std::istringstream good("# t Q\n0.0 1.5\n0.5 3.0\n\n1.0 1.5\n");
  const auto w = readFlowFile(good);
  ASSERT_EQ(w.times.size(), 3u);
  EXPECT_DOUBLE_EQ(w.flows[1], 3.0);
  std::istringstream words("0.0 1.0\n0.5 many\n");
  try
  {
    readFlowFile(words);
    FAIL() << "malformed line accepted";
  }
  catch (const vesselmorph::InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  std::istringstream backwards("0.0 1.0\n0.5 2.0\n0.4 1.0\n");
  EXPECT_THROW(readFlowFile(backwards), vesselmorph::InputError);
  std::istringstream single("0.0 1.0\n");
  EXPECT_THROW(readFlowFile(single), vesselmorph::InputError);
}

TEST(ZeroDModelBuilder, PhysiologicalWaveformHasTheRequestedMean)
{
  const auto w = physiologicalWaveform(5.0, 0.8, 101);
  double integral = 0.0;
  for (size_t k = 1; k < w.times.size(); ++k)
  {
    integral += 0.5 * (w.flows[k] + w.flows[k - 1]) * (w.times[k] - w.times[k - 1]);
  }
  EXPECT_NEAR(integral / 0.8, 5.0, 1e-12);
  EXPECT_DOUBLE_EQ(w.flows.front(), w.flows.back());
  EXPECT_GT(*std::max_element(w.flows.begin(), w.flows.end()), 2.0 * 5.0); // a systolic peak
}

TEST(ZeroDModelBuilder, PulsatileMeanPressureIsTheSteadyOne)
{
  // Linear tube (no stenosis term): the cycle-mean inlet pressure is (R + R_out) times the mean flow.
  BuilderOptions options;
  options.totalResistance = 1000.0;
  const auto w = physiologicalWaveform(5.0, 1.0, 101);
  options.inflowTimes = w.times;
  options.inflowValues = w.flows;
  options.cardiacCycles = 6;
  options.pointsPerCycle = 400;
  const auto built = buildFromTree(tree(VesselShape::Straight, 0.5, 0.0), options);
  const Result result = solve(built.model);
  const auto* v = result.findVessel(built.segments.front().name);
  const double R = 8.0 * 0.04 * 10.0 / (Pi * std::pow(0.5, 4));
  EXPECT_NEAR(result.y.row(v->pressureIn).mean(), (R + 1000.0) * 5.0, 0.02 * (R + 1000.0) * 5.0);
}

TEST(ZeroDModelBuilder, RcrOutletsSmoothThePressurePulse)
{
  // Same mean pressure as resistance outlets, but the compliance damps the pulse.
  BuilderOptions options;
  options.totalResistance = 1000.0;
  const auto w = physiologicalWaveform(5.0, 1.0, 101);
  options.inflowTimes = w.times;
  options.inflowValues = w.flows;
  options.cardiacCycles = 8;
  options.pointsPerCycle = 400;
  auto pulse = [&](double compliance, double& mean) {
    options.totalCompliance = compliance;
    const auto built = buildFromTree(tree(VesselShape::Straight, 0.5, 0.0), options);
    EXPECT_EQ(built.model.boundaryConditions.back().type, compliance > 0.0 ? "RCR" : "RESISTANCE");
    const Result result = solve(built.model);
    const auto row = result.y.row(result.findVessel(built.segments.front().name)->pressureIn);
    mean = row.mean();
    return row.maxCoeff() - row.minCoeff();
  };
  double steadyMean, rcrMean;
  const double resistive = pulse(0.0, steadyMean);
  const double compliant = pulse(1e-3, rcrMean);
  EXPECT_LT(compliant, 0.5 * resistive);
  EXPECT_NEAR(rcrMean, steadyMean, 0.02 * steadyMean);
}
