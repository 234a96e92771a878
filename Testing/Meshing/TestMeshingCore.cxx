// Unit tests of the meshing core (plain C++): surface figures, CGAL self-intersections, TetGen.
#include "RegionRemesher.h"
#include "SelfIntersections.h"
#include "SurfaceQuality.h"
#include "TetMesher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

using namespace vesselmorph::meshing;

namespace
{
// Unit cube [0,1]^3 shifted by `offset`, 12 outward triangles; point ids start at `first`.
// Corners listed in `reuse` (local corner -> existing point id) are shared with earlier cubes.
void addCube(TriangleSoup& soup, const Point& offset, double size = 1.0, std::map<int, std::int64_t> reuse = {})
{
  std::int64_t id[8];
  for (int i = 0; i < 8; ++i)
  {
    if (reuse.count(i))
    {
      id[i] = reuse[i];
      continue;
    }
    id[i] = static_cast<std::int64_t>(soup.points.size());
    soup.points.push_back({ offset[0] + size * (i & 1), offset[1] + size * ((i >> 1) & 1),
      offset[2] + size * ((i >> 2) & 1) });
  }
  // Quads (outward, counter-clockwise seen from outside), split into two triangles each.
  const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 }, { 0, 4, 6, 2 },
    { 1, 3, 7, 5 } };
  int face = 1;
  for (const auto& q : quads)
  {
    soup.triangles.push_back({ id[q[0]], id[q[1]], id[q[2]] });
    soup.triangles.push_back({ id[q[0]], id[q[2]], id[q[3]] });
    soup.faceIds.push_back(face);
    soup.faceIds.push_back(face);
    ++face;
  }
}

// Unit cube with each face split into n x n squares (two triangles each), outward.
TriangleSoup gridCube(int n)
{
  TriangleSoup soup;
  std::map<std::array<int, 3>, std::int64_t> ids;
  auto id = [&](std::array<int, 3> ijk) {
    auto it = ids.find(ijk);
    if (it != ids.end())
    {
      return it->second;
    }
    soup.points.push_back({ double(ijk[0]) / n, double(ijk[1]) / n, double(ijk[2]) / n });
    return ids[ijk] = static_cast<std::int64_t>(soup.points.size() - 1);
  };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int a = 0; a < n; ++a)
      {
        for (int b = 0; b < n; ++b)
        {
          std::array<std::array<int, 3>, 4> q;
          const int corners[4][2] = { { a, b }, { a + 1, b }, { a + 1, b + 1 }, { a, b + 1 } };
          for (int k = 0; k < 4; ++k)
          {
            q[k][axis] = side * n;
            q[k][u] = corners[k][0];
            q[k][v] = corners[k][1];
          }
          // (u, v, axis) is right-handed: counter-clockwise in (u, v) faces +axis.
          if (side == 0)
          {
            std::swap(q[1], q[3]);
          }
          soup.triangles.push_back({ id(q[0]), id(q[1]), id(q[2]) });
          soup.triangles.push_back({ id(q[0]), id(q[2]), id(q[3]) });
        }
      }
    }
  }
  return soup;
}

TriangleSoup cube()
{
  TriangleSoup soup;
  addCube(soup, { 0, 0, 0 });
  return soup;
}

double tetVolume(const TetMesh& mesh, const Tetrahedron& t)
{
  const auto& a = mesh.points[t[0]];
  const auto& b = mesh.points[t[1]];
  const auto& c = mesh.points[t[2]];
  const auto& d = mesh.points[t[3]];
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  return ((u[1] * v[2] - u[2] * v[1]) * w[0] + (u[2] * v[0] - u[0] * v[2]) * w[1] + (u[0] * v[1] - u[1] * v[0]) * w[2]) / 6.0;
}
}

TEST(SurfaceQuality, UnitCubeFigures)
{
  const auto soup = cube();
  const auto q = measureSurface(soup.points, soup.triangles);
  EXPECT_EQ(q.boundaryEdges, 0);
  EXPECT_EQ(q.nonManifoldEdges, 0);
  EXPECT_EQ(q.inconsistentEdges, 0);
  EXPECT_EQ(q.selfIntersections, 0);
  EXPECT_TRUE(q.consistentlyOriented);
  EXPECT_TRUE(q.readyForVolumeMeshing());
  EXPECT_NEAR(q.volume, 1.0, 1e-15);
  EXPECT_NEAR(q.minimumAngle, 45.0, 1e-12);
  // Right isosceles triangle: sqrt(2) (2 + sqrt(2)) / (4 sqrt(3) / 2) = (1 + sqrt(2)) / sqrt(3).
  EXPECT_NEAR(q.maximumAspectRatio, (1.0 + std::sqrt(2.0)) / std::sqrt(3.0), 1e-12);
}

TEST(SurfaceQuality, OpenAndDegenerate)
{
  auto soup = cube();
  soup.triangles.pop_back(); // a hole of three edges
  auto q = measureSurface(soup.points, soup.triangles);
  EXPECT_EQ(q.boundaryEdges, 3);
  EXPECT_FALSE(q.readyForVolumeMeshing());
  EXPECT_NE(describeProblems(q).find("3 boundary edges"), std::string::npos);

  soup = cube();
  soup.triangles.push_back({ 0, 0, 1 });
  q = measureSurface(soup.points, soup.triangles);
  EXPECT_EQ(q.degenerateTriangles, 1);
  EXPECT_NEAR(q.minimumAngle, 45.0, 1e-12) << "degenerate triangles stay out of the angle figure";
  EXPECT_THROW(measureSurface(soup.points, { { 0, 1, 8 } }), MeshingError);
}

TEST(SelfIntersections, OverlappingCubesFoundDisjointCubesNot)
{
  TriangleSoup apart;
  addCube(apart, { 0, 0, 0 });
  addCube(apart, { 3, 0, 0 });
  EXPECT_EQ(findSelfIntersections(apart.points, apart.triangles).intersectingPairs, 0);

  TriangleSoup overlapping;
  addCube(overlapping, { 0, 0, 0 });
  addCube(overlapping, { 0.5, 0.5, 0.5 });
  const auto report = findSelfIntersections(overlapping.points, overlapping.triangles);
  EXPECT_GT(report.intersectingPairs, 0);
  // Only the three faces of each cube that reach into the other can cut: x, y, z = 1 of the first,
  // x, y, z = 0.5 of the second (6 triangles each).
  int first = 0, second = 0;
  for (std::size_t t = 0; t < report.intersecting.size(); ++t)
  {
    (t < 12 ? first : second) += report.intersecting[t];
  }
  EXPECT_EQ(first, 6);
  EXPECT_EQ(second, 6);
}

TEST(SelfIntersections, NonManifoldContactIsNotAnIntersection)
{
  // Two cubes sharing only corner (1,1,1): a non-manifold vertex, no intersection.
  TriangleSoup corner;
  addCube(corner, { 0, 0, 0 });
  addCube(corner, { 1, 1, 1 }, 1.0, { { 0, 7 } });
  ASSERT_EQ(corner.points.size(), 15u);
  auto q = measureSurface(corner.points, corner.triangles);
  EXPECT_EQ(q.selfIntersections, 0);
  EXPECT_EQ(q.nonManifoldEdges, 0);

  // Sharing the edge x = y = 1: a non-manifold edge (four triangles), no intersection.
  TriangleSoup edge;
  addCube(edge, { 0, 0, 0 });
  addCube(edge, { 1, 1, 0 }, 1.0, { { 0, 3 }, { 4, 7 } });
  q = measureSurface(edge.points, edge.triangles);
  EXPECT_EQ(q.selfIntersections, 0);
  EXPECT_EQ(q.nonManifoldEdges, 1);

  // A half-size cube in the corner (1,1,1), sharing that vertex: its faces lie on the big cube's
  // faces, which is an intersection, also between the triangles at the shared vertex.
  TriangleSoup inside;
  addCube(inside, { 0, 0, 0 });
  addCube(inside, { 0.5, 0.5, 0.5 }, 0.5, { { 7, 7 } });
  q = measureSurface(inside.points, inside.triangles);
  EXPECT_GT(q.selfIntersections, 0);
}

TEST(SelfIntersections, VertexPushedThroughTheOppositeFace)
{
  auto soup = cube();
  soup.points[7] = { 0.5, 0.5, -0.5 }; // corner (1,1,1) pushed through the bottom face z = 0
  const auto report = findSelfIntersections(soup.points, soup.triangles);
  EXPECT_GT(report.intersectingPairs, 0);
  EXPECT_TRUE(report.intersecting[0] || report.intersecting[1]) << "the bottom face is cut";
}

TEST(TetMesher, CubeBoundaryKeptVolumeExact)
{
  const auto soup = cube();
  const auto mesh = tetrahedralize(soup, TetMeshOptions{});
  ASSERT_GE(mesh.tetrahedra.size(), 5u);
  double total = 0.0;
  for (const auto& t : mesh.tetrahedra)
  {
    const double v = tetVolume(mesh, t);
    EXPECT_GT(v, 0.0);
    total += v;
  }
  EXPECT_NEAR(total, 1.0, 1e-14);
  for (std::size_t i = 0; i < soup.points.size(); ++i)
  {
    EXPECT_EQ(mesh.points[i], soup.points[i]);
  }
  ASSERT_EQ(mesh.boundaryFaces.size(), 12u);
  for (std::size_t f = 0; f < 12; ++f)
  {
    EXPECT_EQ(mesh.boundaryFaceIds[f], soup.faceIds[f]);
    const auto& tet = mesh.tetrahedra[mesh.boundaryTetrahedron[f]];
    for (const auto id : mesh.boundaryFaces[f])
    {
      EXPECT_NE(std::find(tet.begin(), tet.end(), id), tet.end()) << "face " << f << " belongs to its tetrahedron";
    }
  }
}

TEST(TetMesher, VolumeBoundRefines)
{
  EXPECT_NEAR(regularTetrahedronVolume(1.0), 1.0 / (6.0 * std::sqrt(2.0)), 1e-15);
  const auto soup = gridCube(8);
  const auto quality = measureSurface(soup.points, soup.triangles);
  ASSERT_TRUE(quality.readyForVolumeMeshing() && quality.consistentlyOriented) << describeProblems(quality);
  ASSERT_NEAR(quality.volume, 1.0, 1e-14);

  TetMeshOptions options;
  options.maximumVolume = regularTetrahedronVolume(0.25);
  const auto mesh = tetrahedralize(soup, options);
  const auto unbounded = tetrahedralize(soup, TetMeshOptions{});
  double total = 0.0;
  std::size_t above = 0;
  for (const auto& t : mesh.tetrahedra)
  {
    total += tetVolume(mesh, t);
    above += tetVolume(mesh, t) > options.maximumVolume;
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_GT(mesh.tetrahedra.size(), unbounded.tetrahedra.size());
  EXPECT_GE(mesh.tetrahedra.size(), static_cast<std::size_t>(1.0 / options.maximumVolume));
  EXPECT_LT(above, mesh.tetrahedra.size() / 100 + 1) << "a few may stay above after TetGen's final flips";
  EXPECT_EQ(mesh.boundaryFaces.size(), soup.triangles.size());
  EXPECT_NE(mesh.switches.find("pzQY"), std::string::npos);
}

TEST(TetMesher, RefusesBadInput)
{
  TetMeshOptions bad;
  bad.radiusEdgeRatio = 0.5;
  EXPECT_THROW(tetrahedralize(cube(), bad), MeshingError);
  bad = TetMeshOptions{};
  bad.maximumVolume = -1.0;
  EXPECT_THROW(tetrahedralize(cube(), bad), MeshingError);
  EXPECT_THROW(tetrahedralize(TriangleSoup{}, TetMeshOptions{}), MeshingError);

  TriangleSoup overlapping;
  addCube(overlapping, { 0, 0, 0 });
  addCube(overlapping, { 0.5, 0.5, 0.5 });
  try
  {
    tetrahedralize(overlapping, TetMeshOptions{});
    ADD_FAILURE() << "TetGen meshed intersecting cubes";
  }
  catch (const MeshingError& e)
  {
    EXPECT_NE(std::string(e.what()).find("TetGen failed"), std::string::npos) << e.what();
  }
}

TEST(RegionRemesher, RemeshesOneCubeSideAndKeepsTheRestExactly)
{
  // A 4 x 4 grid on each side, face id per side; the side x = 0 (the first 32 triangles) remeshed.
  const int n = 4;
  TriangleSoup cube = gridCube(n);
  std::vector<std::uint8_t> region(cube.triangles.size(), 0);
  for (std::size_t t = 0; t < cube.triangles.size(); ++t)
  {
    cube.faceIds.push_back(1 + static_cast<int>(t / (2 * n * n)));
    region[t] = t < 2 * n * n;
  }
  const auto out = remeshRegion(cube, region, 0.15, 3);
  // Points inside the side may move (in its plane) or go; all others stay, exactly.
  auto insideSide = [](const Point& p) { return p[0] == 0.0 && p[1] > 0.0 && p[1] < 1.0 && p[2] > 0.0 && p[2] < 1.0; };
  std::vector<bool> kept(cube.points.size(), false);
  for (std::size_t i = 0; i < out.surface.points.size(); ++i)
  {
    const auto source = out.sourcePoint[i];
    if (source >= 0)
    {
      kept[source] = true;
    }
    if (source >= 0 && !insideSide(cube.points[source]))
    {
      EXPECT_EQ(out.surface.points[i], cube.points[source]) << "point " << source << " outside the region moved";
    }
    else
    {
      EXPECT_NEAR(out.surface.points[i][0], 0.0, 1e-12) << "point " << i << " left the side's plane";
    }
  }
  for (std::size_t i = 0; i < cube.points.size(); ++i)
  {
    EXPECT_TRUE(kept[i] || insideSide(cube.points[i])) << "point " << i << " outside the region was lost";
  }
  // The other sides' triangles, in order; the side's new ones keep face id 1 and tile its unit area.
  const std::size_t others = cube.triangles.size() - 2 * n * n;
  double sideArea = 0.0;
  for (std::size_t t = 0; t < out.surface.triangles.size(); ++t)
  {
    if (t < others)
    {
      EXPECT_EQ(out.sourceTriangle[t], static_cast<std::int64_t>(t + 2 * n * n));
      EXPECT_EQ(out.surface.faceIds[t], cube.faceIds[t + 2 * n * n]);
      continue;
    }
    EXPECT_EQ(out.sourceTriangle[t], -1);
    EXPECT_EQ(out.surface.faceIds[t], 1);
    const auto& tri = out.surface.triangles[t];
    const auto& a = out.surface.points[tri[0]];
    const auto& b = out.surface.points[tri[1]];
    const auto& c = out.surface.points[tri[2]];
    sideArea += 0.5 * std::abs((b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]));
  }
  EXPECT_GT(out.surface.triangles.size() - others, 2u * n * n) << "the side was not refined toward 0.15";
  EXPECT_NEAR(sideArea, 1.0, 1e-9);
  const auto q = measureSurface(out.surface.points, out.surface.triangles);
  EXPECT_EQ(q.boundaryEdges, 0);
  EXPECT_EQ(q.nonManifoldEdges, 0);
  EXPECT_TRUE(q.consistentlyOriented);
  EXPECT_EQ(q.selfIntersections, 0);
  EXPECT_NEAR(q.volume, 1.0, 1e-9);
}

TEST(RegionRemesher, RefusesBadArguments)
{
  TriangleSoup cube;
  addCube(cube, { 0.0, 0.0, 0.0 });
  std::vector<std::uint8_t> region(cube.triangles.size(), 1);
  EXPECT_THROW(remeshRegion(cube, std::vector<std::uint8_t>(3, 1), 0.2, 3), MeshingError);
  EXPECT_THROW(remeshRegion(cube, region, 0.0, 3), MeshingError);
  EXPECT_THROW(remeshRegion(cube, region, 0.2, 0), MeshingError);
  // Protected borders (the cube's edges, length 1 and sqrt 2 between faces) longer than twice the target.
  EXPECT_THROW(remeshRegion(cube, region, 0.1, 3), MeshingError);
  TriangleSoup flipped = cube;
  std::swap(flipped.triangles[0][0], flipped.triangles[0][1]);
  EXPECT_THROW(remeshRegion(flipped, region, 0.6, 3), MeshingError);
}
