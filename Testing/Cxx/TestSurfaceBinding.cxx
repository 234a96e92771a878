// Unit tests of the surface binding, cap detection, radius measurement, mesh topology and huge-page buffers.
#include "HugePages.h"
#include "IdealizedVessel.h"
#include "MeshTopology.h"
#include "SurfaceBinding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

using namespace vesselmorph;

namespace
{
constexpr double Pi = 3.14159265358979323846;

CenterlineInput fromIdealized(const IdealizedCenterline& c, bool withRadius)
{
  CenterlineInput input;
  input.points = c.points;
  if (withRadius)
  {
    input.radius = c.radius;
  }
  for (const auto& line : c.lines)
  {
    input.lines.push_back({ line[0], line[1] });
  }
  return input;
}
}

TEST(MeshTopology, SweptTubeIsClosedAndOutward)
{
  VesselParameters p;
  p.shape = VesselShape::Curved;
  p.radius = 1.0;
  p.length = 12.0;
  p.resolution = 24;
  const auto mesh = sweptTube(idealizedCenterline(p), p.resolution);
  const auto report = edgeReport(mesh.triangles);
  EXPECT_EQ(report.boundaryEdges, 0);
  EXPECT_EQ(report.nonManifoldEdges, 0);
  EXPECT_EQ(report.inconsistentEdges, 0);
  // Volume of the inscribed polygonal tube: (m/2) sin(2 pi/m) r^2 L.
  const double polygon = 0.5 * p.resolution * std::sin(2 * Pi / p.resolution);
  EXPECT_NEAR(signedVolume(mesh.points, mesh.triangles), polygon * p.length, 0.01 * polygon * p.length);
}

TEST(MeshTopology, OpenTubeHasTwoRingsOfBoundaryEdges)
{
  VesselParameters p;
  auto mesh = sweptTube(idealizedCenterline(p), p.resolution);
  std::vector<Triangle> wall;
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    if (mesh.faceIds[t] == 1)
    {
      wall.push_back(mesh.triangles[t]);
    }
  }
  EXPECT_EQ(edgeReport(wall).boundaryEdges, 2 * p.resolution);
  EXPECT_EQ(edgeReport(wall).nonManifoldEdges, 0);
}

TEST(MeshTopology, TriangleNeighboursShareTheirEdge)
{
  VesselParameters p;
  p.resolution = 16;
  auto mesh = sweptTube(idealizedCenterline(p), p.resolution);
  const auto across = triangleNeighbours(mesh.triangles, mesh.points.size());
  ASSERT_EQ(across.size(), mesh.triangles.size());
  auto hasEdge = [&](int t, std::int64_t a, std::int64_t b) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      if ((tri[k] == a && tri[(k + 1) % 3] == b) || (tri[k] == b && tri[(k + 1) % 3] == a))
      {
        return true;
      }
    }
    return false;
  };
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      // Closed: every edge has its one triangle across, and that triangle has the edge.
      const int n = across[t][k];
      ASSERT_GE(n, 0);
      EXPECT_NE(n, static_cast<int>(t));
      EXPECT_TRUE(hasEdge(n, mesh.triangles[t][k], mesh.triangles[t][(k + 1) % 3]));
    }
  }
  // The wall alone is open at both ends; a third triangle on an edge makes it non-manifold.
  std::vector<Triangle> wall;
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    if (mesh.faceIds[t] == 1)
    {
      wall.push_back(mesh.triangles[t]);
    }
  }
  // (an edge between two wall triangles)
  const auto before = triangleNeighbours(wall, mesh.points.size());
  const Triangle inner = wall[before[0][0] >= 0 ? 0 : 1];
  const std::uint32_t a = inner[0], b = inner[1];
  ASSERT_GE(before[before[0][0] >= 0 ? 0 : 1][0], 0);
  wall.push_back({ a, b, static_cast<std::uint32_t>(mesh.points.size()) });
  int open = 0, nonManifold = 0;
  const auto wallAcross = triangleNeighbours(wall, mesh.points.size() + 1);
  for (size_t t = 0; t < wall.size(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t c = wall[t][k], d = wall[t][(k + 1) % 3];
      ((c == a && d == b) || (c == b && d == a) ? nonManifold : open) += wallAcross[t][k] < 0;
    }
  }
  EXPECT_EQ(nonManifold, 3); // all three sides of the edge
  EXPECT_EQ(open, 2 * p.resolution + 2); // the two end rings and the new triangle's other edges
}

TEST(HugePages, BuffersStartOnA2MiBBoundaryAndHoldTheirValues)
{
  for (const size_t n : { size_t(0), size_t(1), size_t(1000), size_t(3) << 20 })
  {
    HugeBuffer<std::uint32_t> buffer(n);
    EXPECT_EQ(buffer.size(), n);
    if (n == 0)
    {
      continue;
    }
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(&buffer[0]) % (std::uintptr_t(1) << 21), 0u);
    for (size_t i = 0; i < n; ++i)
    {
      buffer[i] = static_cast<std::uint32_t>(3 * i + 1);
    }
    std::uint64_t sum = 0;
    for (size_t i = 0; i < n; ++i)
    {
      sum += buffer[i];
    }
    EXPECT_EQ(sum, 3 * (static_cast<std::uint64_t>(n) * (n - 1) / 2) + n);
  }
  // Huge vectors: from a megabyte on on a 2 MiB boundary, growing and shrinking with their
  // contents; advice on odd ranges is harmless.
  HugeVector<double> values{ 1.0, 2.0 };
  values.resize(1 << 20, 2.5); // 8 MiB
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(values.data()) % (std::uintptr_t(1) << 21), 0u);
  EXPECT_EQ(values[0], 1.0);
  EXPECT_EQ(values[1], 2.0);
  EXPECT_EQ(std::count(values.begin(), values.end(), 2.5), (1 << 20) - 2);
  values.resize(10);
  values.shrink_to_fit(); // (back to operator new)
  EXPECT_EQ(std::count(values.begin(), values.end(), 2.5), 8);
  HugeVector<double> copy = values;
  EXPECT_EQ(copy, values);
  adviseHugePages(values.data() + 1, 100);
  adviseHugePages(nullptr, 1 << 22);
}

TEST(SurfaceBinding, TubeVerticesBindAtTheirRadius)
{
  VesselParameters p;
  p.radius = 0.8;
  p.length = 10.0;
  const auto c = idealizedCenterline(p);
  const auto mesh = sweptTube(c, p.resolution);
  const auto tree = VesselTree::fromCenterlines(fromIdealized(c, true));
  const auto binding = SurfaceBinding::bind(tree, mesh);
  ASSERT_EQ(binding.caps().size(), 2u);
  EXPECT_EQ(binding.caps()[0].faceId, 2);
  EXPECT_EQ(binding.caps()[1].faceId, 3);
  EXPECT_NEAR(binding.caps()[0].normal.z(), -1.0, 1e-9);
  EXPECT_NEAR(binding.caps()[1].normal.z(), 1.0, 1e-9);
  int wall = 0;
  for (size_t i = 0; i < mesh.points.size(); ++i)
  {
    const auto& v = binding.vertices()[i];
    if (v.cap < 0)
    {
      ++wall;
      EXPECT_NEAR(v.distance, 0.8, 1e-9);
      EXPECT_NEAR(v.s, mesh.points[i].z(), 1e-9);
    }
  }
  EXPECT_EQ(wall, static_cast<int>(mesh.points.size()) - 2 * (1 + (p.resolution / 8) * p.resolution));
}

TEST(SurfaceBinding, TriangleNormalsComeWithTheCaps)
{
  // Found in the pass that screens the faces, or in the one that looks for the caps without them.
  VesselParameters p;
  p.length = 10.0;
  const auto c = idealizedCenterline(p);
  auto mesh = sweptTube(c, p.resolution);
  const auto tree = VesselTree::fromCenterlines(fromIdealized(c, true));
  for (const bool withFaceIds : { true, false })
  {
    if (!withFaceIds)
    {
      mesh.faceIds.clear();
    }
    const auto binding = SurfaceBinding::bind(tree, mesh);
    const auto expected = triangleNormals(mesh.points, mesh.triangles);
    ASSERT_EQ(binding.triangleNormals().size(), mesh.triangles.size());
    int capTriangles = 0;
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
    {
      EXPECT_EQ(binding.triangleNormals()[t], expected[t]) << "triangle " << t;
      EXPECT_NEAR(binding.triangleNormals()[t].norm(), 1.0, 1e-12);
      // A straight tube: the caps face along it, the wall across it.
      const double along = std::abs(binding.triangleNormals()[t].z());
      capTriangles += along > 1.0 - 1e-12;
      EXPECT_TRUE(along > 1.0 - 1e-12 || along < 1e-9) << "triangle " << t;
    }
    size_t inCaps = 0;
    for (const auto& cap : binding.caps())
    {
      inCaps += cap.triangles.size();
    }
    EXPECT_EQ(capTriangles, static_cast<int>(inCaps));
    EXPECT_EQ(inCaps, static_cast<size_t>(2 * (2 * p.resolution * (p.resolution / 8 - 1) + p.resolution)));
  }
}

TEST(SurfaceBinding, CapsFoundWithoutFaceIds)
{
  VesselParameters p;
  p.shape = VesselShape::Curved;
  p.length = 12.0;
  const auto c = idealizedCenterline(p);
  auto mesh = sweptTube(c, p.resolution);
  mesh.faceIds.clear();
  const auto tree = VesselTree::fromCenterlines(fromIdealized(c, true));
  const auto caps = detectCaps(tree, mesh);
  ASSERT_EQ(caps.size(), 2u);
  for (const auto& cap : caps)
  {
    // Each cap has the ring triangles plus the centre fan: 2 m (rings - 1) + m.
    EXPECT_EQ(cap.triangles.size(), static_cast<size_t>(2 * p.resolution * (p.resolution / 8 - 1) + p.resolution));
  }
}

TEST(SurfaceBinding, RadiusMeasuredFromTheSurface)
{
  VesselParameters p;
  p.radius = 1.3;
  p.length = 15.0;
  const auto c = idealizedCenterline(p);
  const auto mesh = sweptTube(c, p.resolution);
  auto tree = VesselTree::fromCenterlines(fromIdealized(c, false));
  EXPECT_FALSE(tree.hasRadius());
  const auto measured = SurfaceBinding::bind(tree, mesh).measureRadius(tree);
  tree.setBranchRadius(0, measured[0]);
  EXPECT_TRUE(tree.hasRadius());
  for (double r : tree.branches()[0].radius)
  {
    EXPECT_NEAR(r, 1.3, 1e-6);
  }
}

TEST(SurfaceBinding, DaughterWallNearTheJunctionStaysOnTheDaughter)
{
  VesselParameters p;
  p.shape = VesselShape::Bifurcation;
  p.bifurcationAngle = 50.0;
  const auto c = idealizedCenterline(p);
  const auto tree = VesselTree::fromCenterlines(fromIdealized(c, true));
  ASSERT_EQ(tree.branches().size(), 3u);
  SurfaceMesh mesh;
  // Outer wall points of each daughter just past the junction, where the thick trunk is close.
  for (int b = 1; b <= 2; ++b)
  {
    for (double s : { 1.2, 1.6, 2.0, 3.0 })
    {
      const Vec3 x = tree.position(b, s);
      const Vec3 t = tree.tangent(b, s);
      Vec3 outward = Vec3(x.x(), 0, 0).normalized();
      outward = (outward - outward.dot(t) * t).normalized();
      mesh.points.push_back(x + tree.radius(b, s) * outward);
    }
  }
  const auto binding = SurfaceBinding::bind(tree, mesh);
  for (size_t i = 0; i < mesh.points.size(); ++i)
  {
    EXPECT_EQ(binding.vertices()[i].branch, i < 4 ? 1 : 2) << "point " << i;
  }
}
