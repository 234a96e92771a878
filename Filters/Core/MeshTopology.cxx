#include "MeshTopology.h"

#include "HugePages.h"
#include "Parallel.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>

namespace vesselmorph
{
namespace
{
struct EdgeUse
{
  int forward = 0;  // traversed from the smaller id to the larger
  int backward = 0;
};

std::map<std::pair<std::int64_t, std::int64_t>, EdgeUse> edgeUses(ArrayView<Triangle> triangles)
{
  std::map<std::pair<std::int64_t, std::int64_t>, EdgeUse> uses;
  for (const auto& tri : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t a = tri[k], b = tri[(k + 1) % 3];
      auto& use = uses[{ std::min(a, b), std::max(a, b) }];
      (a < b ? use.forward : use.backward)++;
    }
  }
  return uses;
}
}

EdgeReport edgeReport(ArrayView<Triangle> triangles)
{
  EdgeReport report;
  for (const auto& [edge, use] : edgeUses(triangles))
  {
    const int count = use.forward + use.backward;
    report.boundaryEdges += count == 1;
    report.nonManifoldEdges += count > 2;
    report.inconsistentEdges += count == 2 && use.forward != 1;
  }
  return report;
}

HugeVector<std::array<int, 3>> triangleNeighbours(ArrayView<Triangle> triangles, std::size_t vertices)
{
  HugeVector<std::array<int, 3>> across(triangles.size(), { -1, -1, -1 });
  // Half-edges grouped by their smaller vertex, each with its larger one: the two sides of an
  // edge meet in the group.
  struct HalfEdge
  {
    std::uint32_t larger;
    std::uint32_t id; // 3 t + k
  };
  HugeBuffer<std::uint32_t> start(vertices + 1);
  std::fill_n(&start[0], vertices + 1, 0u);
  for (const auto& tri : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++start[std::min(tri[k], tri[(k + 1) % 3]) + 1];
    }
  }
  for (std::size_t v = 0; v < vertices; ++v)
  {
    start[v + 1] += start[v];
  }
  HugeBuffer<HalfEdge> halfEdges(start[vertices]);
  {
    HugeBuffer<std::uint32_t> next(vertices);
    std::copy_n(&start[0], vertices, &next[0]);
    for (std::size_t t = 0; t < triangles.size(); ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        const std::int64_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
        halfEdges[next[std::min(a, b)]++] = { static_cast<std::uint32_t>(std::max(a, b)), static_cast<std::uint32_t>(3 * t + k) };
      }
    }
  }
  for (std::size_t v = 0; v < vertices; ++v)
  {
    // The group (about six half-edges) sorted by the larger vertex: the two sides of an edge
    // side by side, a run of exactly two.
    HalfEdge* const first = &halfEdges[0] + start[v];
    HalfEdge* const last = &halfEdges[0] + start[v + 1];
    for (HalfEdge* h = first + 1; h < last; ++h)
    {
      const HalfEdge moving = *h;
      HalfEdge* to = h;
      for (; to > first && (to - 1)->larger > moving.larger; --to)
      {
        *to = *(to - 1);
      }
      *to = moving;
    }
    for (HalfEdge* run = first; run < last;)
    {
      HalfEdge* end = run + 1;
      while (end < last && end->larger == run->larger)
      {
        ++end;
      }
      if (end - run == 2)
      {
        across[run[0].id / 3][run[0].id % 3] = static_cast<int>(run[1].id / 3);
        across[run[1].id / 3][run[1].id % 3] = static_cast<int>(run[0].id / 3);
      }
      run = end;
    }
  }
  return across;
}

HugeVector<Eigen::Vector3d> triangleNormals(ArrayView<Eigen::Vector3d> points, ArrayView<Triangle> triangles)
{
  HugeVector<Eigen::Vector3d> normals(triangles.size());
  parallelFor(triangles.size(), [&](size_t begin, size_t end) {
    for (size_t t = begin; t < end; ++t)
    {
      const auto& tri = triangles[t];
      normals[t] = unit((points[tri[1]] - points[tri[0]]).cross(points[tri[2]] - points[tri[0]]));
    }
  });
  return normals;
}

double signedVolume(ArrayView<Eigen::Vector3d> points, ArrayView<Triangle> triangles)
{
  double volume = 0.0;
  for (const auto& tri : triangles)
  {
    volume += points[tri[0]].dot(points[tri[1]].cross(points[tri[2]]));
  }
  return volume / 6.0;
}
}
