// Unit tests of the vessel model: merging centerline conventions, frames, control points.
#include "IdealizedVessel.h"
#include "SegmentSearch.h"
#include "VesselTree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace vesselmorph;

namespace
{
CenterlineInput fromIdealized(const IdealizedCenterline& c)
{
  CenterlineInput input;
  input.points = c.points;
  input.radius = c.radius;
  for (const auto& line : c.lines)
  {
    input.lines.push_back({ line[0], line[1] });
  }
  return input;
}

VesselParameters bifurcation()
{
  VesselParameters p;
  p.shape = VesselShape::Bifurcation;
  p.radius = 1.0;
  p.length = 10.0;
  p.daughterLength = 8.0;
  p.bifurcationAngle = 60.0;
  return p;
}

/** VMTK-style: one polyline per outlet, each from the inlet, sharing the trunk geometrically. */
CenterlineInput overlappingPaths(double noise)
{
  const auto c = idealizedCenterline(bifurcation());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-noise, noise);
  CenterlineInput input;
  for (int outlet = 0; outlet < 2; ++outlet)
  {
    std::vector<std::int64_t> line;
    for (size_t i = 0; i < c.points.size(); ++i)
    {
      if (c.centerlineId[i][outlet] != 1)
      {
        continue;
      }
      line.push_back(static_cast<std::int64_t>(input.points.size()));
      input.points.push_back(c.points[i] + Vec3(jitter(rng), jitter(rng), jitter(rng)));
      input.radius.push_back(c.radius[i]);
    }
    input.lines.push_back(line);
  }
  return input;
}
}

TEST(SegmentSearch, MatchesBruteForceByDistanceOverRadius)
{
  // A random polyline with radii from 0.1 to 2, queried near and far: the hierarchy's answer is
  // the brute-force minimum of d / r (and of d with unit radii).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5, 5), radius(0.1, 2.0);
  std::vector<Vec3> pts(300);
  std::vector<double> radii(pts.size());
  for (size_t i = 0; i < pts.size(); ++i)
  {
    pts[i] = (i == 0 ? Vec3::Zero() : pts[i - 1]) + 0.2 * Vec3(u(rng), u(rng), u(rng));
    radii[i] = radius(rng);
  }
  for (const bool weighted : { true, false })
  {
    std::vector<RadiusSegment> segments;
    for (size_t i = 0; i + 1 < pts.size(); ++i)
    {
      segments.push_back({ pts[i], pts[i + 1], weighted ? radii[i] : 1.0, weighted ? radii[i + 1] : 1.0 });
    }
    segments.push_back({ pts[5], pts[5] }); // degenerate
    const SegmentSearch search(segments);
    for (int q = 0; q < 400; ++q)
    {
      const Vec3 x = pts[q % pts.size()] + (q % 4 + 0.5) * Vec3(u(rng), u(rng), u(rng)) / 5.0;
      double bestScore = std::numeric_limits<double>::infinity(), bestDistance = 0.0;
      for (const auto& s : segments)
      {
        const Vec3 ab = s.b - s.a;
        const double t = ab.squaredNorm() > 0 ? std::clamp((x - s.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        const double d = (s.a + t * ab - x).norm();
        if (d / ((1 - t) * s.radiusA + t * s.radiusB) < bestScore)
        {
          bestScore = d / ((1 - t) * s.radiusA + t * s.radiusB);
          bestDistance = d;
        }
      }
      const auto found = search.nearest(x);
      ASSERT_GE(found.segment, 0);
      const auto& s = segments[found.segment];
      const double r = (1 - found.t) * s.radiusA + found.t * s.radiusB;
      EXPECT_NEAR(found.distance / r, bestScore, 1e-12 * (1 + bestScore));
      EXPECT_NEAR(found.distance, bestDistance, 1e-9);
      EXPECT_NEAR((s.a + found.t * (s.b - s.a) - x).norm(), found.distance, 1e-12);
    }
  }
  EXPECT_EQ(SegmentSearch().nearest(Vec3::Zero()).segment, -1);
}

TEST(SegmentSearch, AllPointsAtOnceGiveEachPointsAnswer)
{
  // Points around random polylines (a zigzag that jumps every 11 segments, so that runs of
  // segments following on from one another break) with radii from 0.1 to 2 (a segment of zero
  // radius and one of zero length among them), some unwanted, one not finite: every wanted point
  // gets nearest()'s answer to the bit, once, with cells of the default size, smaller and
  // larger, and with unit radii; then with a radius that is not finite.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1), radius(0.1, 2.0);
  std::vector<RadiusSegment> segments;
  Vec3 at = Vec3::Zero();
  for (int i = 0; i < 400; ++i)
  {
    if (i % 11 == 10)
    {
      at += Vec3(u(rng), u(rng), u(rng));
    }
    const Vec3 next = i == 30 ? at : Vec3(at + 0.3 * Vec3(u(rng), u(rng), u(rng)));
    segments.push_back({ at, next, radius(rng), radius(rng) });
    at = next;
  }
  segments[17].radiusA = segments[17].radiusB = 0.0;
  std::vector<Vec3> points;
  for (int i = 0; i < 20000; ++i)
  {
    const auto& s = segments[i % segments.size()];
    points.push_back(s.a + 0.5 * (s.b - s.a) + (i % 3 + 0.5) * s.radiusA * Vec3(u(rng), u(rng), u(rng)));
  }
  points[123] = Vec3(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  auto check = [&](const SegmentSearch& search, double cellSize) {
    std::vector<int> calls(points.size(), 0);
    std::vector<SegmentSearch::Nearest> answers(points.size());
    search.nearestOfEach(
      points, [](size_t i) { return i % 7 != 3; },
      [&](size_t i, const SegmentSearch::Nearest& nearest) { ++calls[i], answers[i] = nearest; }, cellSize);
    int differ = 0;
    for (size_t i = 0; i < points.size(); ++i)
    {
      ASSERT_EQ(calls[i], i % 7 != 3 ? 1 : 0) << i;
      const auto alone = search.nearest(points[i]);
      if (calls[i] && (answers[i].segment != alone.segment || answers[i].t != alone.t ||
                        !(answers[i].distance == alone.distance || std::isnan(alone.distance))))
      {
        ++differ;
      }
    }
    EXPECT_EQ(differ, 0) << "cells of " << cellSize;
  };
  const SegmentSearch search(segments);
  for (const double cellSize : { 0.0, 0.01, 0.2, 5.0 })
  {
    check(search, cellSize);
  }
  std::vector<RadiusSegment> unitRadii = segments; // (plain distances: a run's radii tell its segments nothing apart)
  for (auto& segment : unitRadii)
  {
    segment.radiusA = segment.radiusB = 1.0;
  }
  check(SegmentSearch(unitRadii), 0.0);
  points[7] = Vec3(1e308, -1e308, 0.0); // (the points' box overflows: no grid)
  check(search, 0.0);
  segments[40].radiusB = std::numeric_limits<double>::infinity();
  check(SegmentSearch(segments), 0.0);
}

TEST(SegmentSearch, RunsAreBoundedByTheirSegmentsNotTheirChords)
{
  // A V of two segments following on from one another (its chord along x through the origin, the
  // V itself 0.71 from the origin) and a straight segment 0.5 below: points near the origin are
  // nearest the straight one, alone and all at once, though the V's chord passes through them.
  const std::vector<RadiusSegment> segments = { { Vec3(-1, 0, 0), Vec3(0, 1, 0) }, { Vec3(0, 1, 0), Vec3(1, 0, 0) },
    { Vec3(-1, -0.5, 0), Vec3(1, -0.5, 0) } };
  const SegmentSearch search(segments);
  std::vector<Vec3> points;
  for (int i = 0; i < 50; ++i)
  {
    points.push_back(Vec3(0.01 * (i % 5) - 0.02, 0.01 * (i % 7) - 0.03, 0.01 * (i % 3)));
  }
  std::vector<SegmentSearch::Nearest> answers(points.size());
  search.nearestOfEach(points, [](size_t) { return true; }, [&](size_t i, const SegmentSearch::Nearest& n) { answers[i] = n; });
  for (size_t i = 0; i < points.size(); ++i)
  {
    EXPECT_EQ(search.nearest(points[i]).segment, 2) << i;
    EXPECT_EQ(answers[i].segment, 2) << i;
    EXPECT_NEAR(answers[i].distance, std::hypot(points[i].y() + 0.5, points[i].z()), 1e-12) << i;
  }
}

TEST(VesselTree, StraightTubeIsOneBranch)
{
  VesselParameters p;
  p.radius = 0.5;
  p.length = 10.0;
  const auto tree = VesselTree::fromCenterlines(fromIdealized(idealizedCenterline(p)));
  ASSERT_EQ(tree.branches().size(), 1u);
  EXPECT_EQ(tree.numberOfJunctions(), 0);
  EXPECT_EQ(tree.numberOfEnds(), 2);
  EXPECT_NEAR(tree.branches()[0].length(), 10.0, 1e-9);
  EXPECT_NEAR(tree.nodes()[tree.inletNode()].position.norm(), 0.0, 1e-12);
  // Spacing of one radius: 10 / 0.5 = 20 intervals.
  EXPECT_EQ(tree.controlPoints().size(), 21u);
  for (const auto& cp : tree.controlPoints())
  {
    EXPECT_NEAR(cp.radius, 0.5, 1e-12);
    EXPECT_NEAR(cp.tangent.z(), 1.0, 1e-9);
    EXPECT_NEAR(cp.normal.norm(), 1.0, 1e-12);
    EXPECT_NEAR(cp.normal.dot(cp.tangent), 0.0, 1e-9);
  }
  EXPECT_TRUE(tree.controlPoints().front().endpoint);
  EXPECT_FALSE(tree.controlPoints()[5].endpoint);
}

TEST(VesselTree, RotationMinimizingFramesOnAPlanarArc)
{
  VesselParameters p;
  p.shape = VesselShape::Curved;
  p.length = 20.0;
  p.bendAngle = 120.0;
  TreeOptions options;
  options.absoluteSpacing = 0.5;
  const auto tree = VesselTree::fromCenterlines(fromIdealized(idealizedCenterline(p)), options);
  ASSERT_EQ(tree.branches().size(), 1u);
  // On a planar curve a rotation-minimizing frame keeps a constant angle to the plane's normal.
  const double first = tree.controlPoints().front().normal.y();
  for (const auto& cp : tree.controlPoints())
  {
    EXPECT_NEAR(cp.normal.y(), first, 2e-3);
    EXPECT_NEAR(cp.normal.dot(cp.tangent), 0.0, 1e-9);
  }
  // The end tangent has turned by the bend angle.
  const auto& last = tree.controlPoints()[tree.branchControlPoints(0).back()];
  EXPECT_NEAR(std::acos(last.tangent.z()) * 180.0 / 3.14159265358979, 120.0, 1.0);
}

TEST(VesselTree, SimVascularGraphBecomesThreeBranches)
{
  const auto c = idealizedCenterline(bifurcation());
  const auto tree = VesselTree::fromCenterlines(fromIdealized(c));
  ASSERT_EQ(tree.branches().size(), 3u);
  EXPECT_EQ(tree.numberOfJunctions(), 1);
  EXPECT_EQ(tree.numberOfEnds(), 3);
  const auto& trunk = tree.branches()[0];
  EXPECT_EQ(trunk.startNode, tree.inletNode());
  EXPECT_NEAR((tree.nodes()[trunk.endNode].position - Vec3(0, 0, 10)).norm(), 0.0, 1e-9);
  for (int b = 1; b < 3; ++b)
  {
    EXPECT_EQ(tree.branches()[b].parent, 0);
    EXPECT_NEAR(tree.branches()[b].length(), 8.0, 1e-9);
    EXPECT_NEAR(tree.radius(b, 6.0), 0.7937005259840998, 1e-6);
  }
  int junctions = 0;
  for (const auto& cp : tree.controlPoints())
  {
    junctions += cp.junction;
    if (cp.junction)
    {
      EXPECT_EQ(cp.neighbours.size(), 3u);
    }
  }
  EXPECT_EQ(junctions, 1);
}

TEST(VesselTree, OverlappingVmtkPathsMergeIntoATree)
{
  const double radius = 1.0;
  const auto input = overlappingPaths(1e-3 * radius);
  const auto tree = VesselTree::fromCenterlines(input);
  ASSERT_EQ(tree.branches().size(), 3u);
  EXPECT_EQ(tree.numberOfJunctions(), 1);
  EXPECT_EQ(tree.numberOfEnds(), 3);
  const auto& junction = tree.nodes()[tree.branches()[0].endNode].position;
  // The paths part where their distance exceeds a fraction of the radius: close to the true split.
  EXPECT_LT((junction - Vec3(0, 0, 10)).norm(), 0.5 * radius);
  // Every input point lies on the merged tree.
  for (const auto& loc : tree.inputLocations())
  {
    EXPECT_LT(loc.distance, 0.3 * radius);
  }
  // Both outlet ends are reached.
  std::vector<Vec3> ends;
  for (const auto& node : tree.nodes())
  {
    if (node.isEnd())
    {
      ends.push_back(node.position);
    }
  }
  ASSERT_EQ(ends.size(), 3u);
}

TEST(VesselTree, BranchSplitTractsMergeLikePaths)
{
  // VMTK's branch extractor: each path cut into tracts (cells) at the bifurcation.
  auto input = overlappingPaths(0.0);
  CenterlineInput tracts;
  tracts.points = input.points;
  tracts.radius = input.radius;
  for (const auto& line : input.lines)
  {
    const size_t cut = line.size() / 2;
    tracts.lines.push_back(std::vector<std::int64_t>(line.begin(), line.begin() + cut + 1));
    tracts.lines.push_back(std::vector<std::int64_t>(line.begin() + cut, line.end()));
  }
  const auto tree = VesselTree::fromCenterlines(tracts);
  EXPECT_EQ(tree.branches().size(), 3u);
  EXPECT_EQ(tree.numberOfJunctions(), 1);
}

TEST(VesselTree, RejectsBadInput)
{
  CenterlineInput empty;
  EXPECT_THROW(VesselTree::fromCenterlines(empty), InputError);
  CenterlineInput input;
  input.points = { Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(0, 0, 2) };
  input.lines = { { 0, 1, 2 } };
  input.radius = { 1.0, -1.0, 1.0 };
  try
  {
    VesselTree::fromCenterlines(input);
    FAIL() << "negative radius accepted";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("radius at point 1"), std::string::npos) << e.what();
  }
  input.radius = { 1.0, 1.0 };
  EXPECT_THROW(VesselTree::fromCenterlines(input), InputError);
  input.radius.clear();
  input.points[1].x() = std::nan("");
  try
  {
    VesselTree::fromCenterlines(input);
    FAIL() << "NaN point accepted";
  }
  catch (const InputError& e)
  {
    EXPECT_NE(std::string(e.what()).find("point 1 is not finite"), std::string::npos) << e.what();
  }
  input.points[1].x() = 0.0;
  input.lines = { { 0, 5 } };
  EXPECT_THROW(VesselTree::fromCenterlines(input), InputError);
  // Found by fuzzing: lines of one repeated point, and an empty line before a good one.
  input.lines = { { 1, 1, 1 } };
  EXPECT_THROW(VesselTree::fromCenterlines(input), InputError);
  input.points = { Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(0, 0, 0) };
  input.lines = { { 0, 1, 2 } };
  EXPECT_THROW(VesselTree::fromCenterlines(input), InputError); // zero length
  input.points = { Vec3(0, 0, 0), Vec3(0, 0, 1), Vec3(0, 0, 2) };
  input.lines = { {}, { 0, 1, 2 } };
  EXPECT_EQ(VesselTree::fromCenterlines(input).branches().size(), 1u);
}
