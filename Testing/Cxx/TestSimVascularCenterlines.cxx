// Unit tests of the SimVascular-style centerline layout: junction regions, Path, CenterlineId.
#include "SimVascularCenterlines.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace vesselmorph;

namespace
{
constexpr double Pi = 3.14159265358979323846;

/**
 * A Y: trunk from (0, 0, -10) to the origin (radius 1), two straight daughters of length 8 and
 * radius 0.8 leaving it at +-15 degrees in the x-z plane, as three polylines sharing the origin
 * (whose radius, 1, is the trunk's). Points every 0.05.
 */
CenterlineInput yTree()
{
  CenterlineInput input;
  input.points.push_back(Vec3::Zero());
  input.radius.push_back(1.0);
  auto line = [&](const Vec3& direction, double length, double radius) {
    std::vector<std::int64_t> ids{ 0 };
    const int steps = static_cast<int>(std::lround(length / 0.05));
    for (int k = 1; k <= steps; ++k)
    {
      ids.push_back(static_cast<std::int64_t>(input.points.size()));
      input.points.push_back(direction * (length * k / steps));
      input.radius.push_back(radius);
    }
    return ids;
  };
  const double half = 15.0 * Pi / 180.0;
  auto trunk = line(-Vec3::UnitZ(), 10.0, 1.0);
  std::reverse(trunk.begin(), trunk.end()); // from the inlet
  input.lines.push_back(trunk);
  input.lines.push_back(line(Vec3(std::sin(half), 0.0, std::cos(half)), 8.0, 0.8));
  input.lines.push_back(line(Vec3(-std::sin(half), 0.0, std::cos(half)), 8.0, 0.8));
  return input;
}

/** The end points of the input lines keyed by line index. */
std::vector<std::pair<Vec3, int>> lineEnds(const CenterlineInput& input, bool reversed)
{
  std::vector<std::pair<Vec3, int>> ends;
  for (size_t l = 0; l < input.lines.size(); ++l)
  {
    const int key = reversed ? -static_cast<int>(l) : static_cast<int>(l);
    ends.push_back({ input.points[input.lines[l].front()], key });
    ends.push_back({ input.points[input.lines[l].back()], key });
  }
  return ends;
}
}

TEST(SimVascularCenterlines, JunctionRegionEndsWhereEachBranchLeavesTheOthersLumen)
{
  const auto tree = VesselTree::fromCenterlines(yTree());
  ASSERT_EQ(tree.branches().size(), 3u);
  ASSERT_EQ(tree.numberOfJunctions(), 1);
  const auto extents = junctionExtents(tree);
  // Upstream, the trunk leaves the daughters' lumen one junction radius (1) before the junction.
  EXPECT_NEAR(extents[0].first, 0.0, 0.0);
  EXPECT_NEAR(extents[0].second, 1.0, 1e-6);
  // A daughter at distance u from the junction is u sin(30 deg) from its sibling (radius 0.8):
  // it leaves it at u = 1.6, after having left the trunk's lumen (u = 1).
  for (int b : { 1, 2 })
  {
    EXPECT_NEAR(extents[b].first, 1.6, 1e-6) << "branch " << b;
    EXPECT_EQ(extents[b].second, 0.0) << "branch " << b;
  }
}

TEST(SimVascularCenterlines, BranchesRegionsPathsAndOutletPaths)
{
  const auto input = yTree();
  const auto tree = VesselTree::fromCenterlines(input);
  const auto outlets = outletsInInputOrder(tree, lineEnds(input, false));
  ASSERT_EQ(outlets.size(), 2u);
  const auto sv = toSimVascularCenterlines(tree, outlets);
  const size_t n = sv.points.size();
  ASSERT_EQ(sv.lines.size(), n - 1); // a tree: every place once
  ASSERT_EQ(sv.numberOfPaths, 2);
  double maxPath[3] = { 0, 0, 0 }, maxRegionPath = 0.0;
  int regionPoints = 0;
  for (size_t i = 0; i < n; ++i)
  {
    ASSERT_TRUE((sv.branchId[i] >= 0) != (sv.bifurcationId[i] >= 0)) << "point " << i;
    const int b = sv.where[i].branch;
    // The first input line (key 0) goes to the +x daughter: path 0, branch 1.
    const bool trunk = sv.points[i].z() < 1e-12;
    const bool plusX = sv.points[i].x() > 0.0;
    if (sv.branchId[i] >= 0)
    {
      EXPECT_EQ(sv.branchId[i], trunk ? 0 : plusX ? 1 : 2) << "point " << i;
      maxPath[sv.branchId[i]] = std::max(maxPath[sv.branchId[i]], sv.path[i]);
    }
    else
    {
      EXPECT_EQ(sv.bifurcationId[i], 0);
      maxRegionPath = std::max(maxRegionPath, sv.path[i]);
      ++regionPoints;
    }
    EXPECT_EQ(sv.centerlineId[2 * i], trunk || plusX ? 1 : 0) << "point " << i;
    EXPECT_EQ(sv.centerlineId[2 * i + 1], trunk || !plusX ? 1 : 0) << "point " << i;
    EXPECT_NEAR(sv.radius[i], tree.radius(b, sv.where[i].s), 1e-12);
  }
  EXPECT_NEAR(maxPath[0], 9.0, 1e-9);
  EXPECT_NEAR(maxPath[1], 6.4, 1e-9);
  EXPECT_NEAR(maxPath[2], 6.4, 1e-9);
  // The region runs 1 along the trunk and 1.6 along each daughter; its last points lie within a
  // point spacing of its end.
  EXPECT_LT(maxRegionPath, 2.6);
  EXPECT_GT(maxRegionPath, 2.6 - 0.05 - 1e-9);
  EXPECT_GT(regionPoints, 2 * 30);
  // Path grows along every line inside a region and restarts only where the line changes region.
  for (const auto& line : sv.lines)
  {
    const auto a = line[0], b = line[1];
    const bool sameRegion = sv.branchId[a] == sv.branchId[b] && sv.bifurcationId[a] == sv.bifurcationId[b];
    if (sameRegion)
    {
      EXPECT_NEAR(sv.path[b] - sv.path[a], (sv.points[b] - sv.points[a]).norm(), 1e-9);
    }
    else
    {
      EXPECT_TRUE(sv.path[b] == 0.0 || sv.bifurcationId[b] >= 0) << "line " << a << "-" << b;
    }
  }
  // Reversed keys reverse the paths and the daughters' numbers.
  const auto reversed = toSimVascularCenterlines(tree, outletsInInputOrder(tree, lineEnds(input, true)));
  for (size_t i = 0; i < n; ++i)
  {
    EXPECT_EQ(reversed.centerlineId[2 * i], sv.centerlineId[2 * i + 1]);
    EXPECT_EQ(reversed.branchId[i], sv.branchId[i] > 0 ? 3 - sv.branchId[i] : sv.branchId[i]);
  }
  EXPECT_THROW(toSimVascularCenterlines(tree, { outlets[0] }), InputError);
  EXPECT_THROW(toSimVascularCenterlines(tree, { outlets[0], outlets[0] }), InputError);
}
