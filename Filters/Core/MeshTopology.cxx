#include "MeshTopology.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <unordered_map>

namespace vesselmorph
{
namespace
{
struct EdgeUse
{
  int forward = 0;  // traversed from the smaller id to the larger
  int backward = 0;
};

std::map<std::pair<std::int64_t, std::int64_t>, EdgeUse> edgeUses(const std::vector<Triangle>& triangles)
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

EdgeReport edgeReport(const std::vector<Triangle>& triangles)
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

std::vector<std::vector<std::int64_t>> boundaryLoops(const std::vector<Triangle>& triangles)
{
  std::unordered_map<std::int64_t, std::int64_t> next; // boundary edge a -> b as traversed
  for (const auto& [edge, use] : edgeUses(triangles))
  {
    if (use.forward + use.backward == 1)
    {
      if (use.forward == 1)
      {
        next[edge.first] = edge.second;
      }
      else
      {
        next[edge.second] = edge.first;
      }
    }
  }
  std::vector<std::vector<std::int64_t>> loops;
  while (!next.empty())
  {
    std::vector<std::int64_t> loop;
    std::int64_t current = next.begin()->first;
    while (next.count(current))
    {
      loop.push_back(current);
      const std::int64_t following = next[current];
      next.erase(current);
      current = following;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

double signedVolume(const std::vector<Eigen::Vector3d>& points, const std::vector<Triangle>& triangles)
{
  double volume = 0.0;
  for (const auto& tri : triangles)
  {
    volume += points[tri[0]].dot(points[tri[1]].cross(points[tri[2]]));
  }
  return volume / 6.0;
}
}
