#include "MeshTopology.h"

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
