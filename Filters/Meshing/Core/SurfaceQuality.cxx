#include "SurfaceQuality.h"

#include "SelfIntersections.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

namespace vesselmorph
{
namespace meshing
{
namespace
{
Point sub(const Point& a, const Point& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

Point cross(const Point& a, const Point& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

double dot(const Point& a, const Point& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double norm(const Point& a)
{
  return std::sqrt(dot(a, a));
}

struct EdgeUse
{
  int forward = 0; // traversed from the smaller id to the larger
  int backward = 0;
};

struct PairHash
{
  std::size_t operator()(const std::pair<std::int64_t, std::int64_t>& e) const
  {
    return std::hash<std::int64_t>()(e.first * 0x9E3779B97F4A7C15ull ^ e.second);
  }
};
}

double smallestAngle(const Point& p0, const Point& p1, const Point& p2)
{
  const Point e[3] = { sub(p1, p0), sub(p2, p1), sub(p0, p2) };
  const double len[3] = { norm(e[0]), norm(e[1]), norm(e[2]) };
  double smallest = 180.0;
  for (int k = 0; k < 3; ++k)
  {
    // Angle at the vertex between edge k (outgoing) and edge k-1 (incoming, reversed).
    const double c = -dot(e[k], e[(k + 2) % 3]) / (len[k] * len[(k + 2) % 3]);
    smallest = std::min(smallest, std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI);
  }
  return smallest;
}

bool SurfaceQuality::readyForVolumeMeshing() const
{
  return boundaryEdges == 0 && nonManifoldEdges == 0 && degenerateTriangles == 0 && selfIntersections == 0;
}

SurfaceQuality measureSurface(const std::vector<Point>& points, const std::vector<Triangle>& triangles)
{
  SurfaceQuality q;
  const auto n = static_cast<std::int64_t>(points.size());
  std::unordered_map<std::pair<std::int64_t, std::int64_t>, EdgeUse, PairHash> edges;
  edges.reserve(triangles.size() * 2);
  double minimumAngle = 180.0, maximumAspect = 0.0, sixVolume = 0.0;
  bool anyShape = false;
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const auto& tri = triangles[t];
    for (const auto id : tri)
    {
      if (id < 0 || id >= n)
      {
        throw MeshingError("triangle " + std::to_string(t) + " refers to a point that does not exist");
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      const std::int64_t a = tri[k], b = tri[(k + 1) % 3];
      if (a == b)
      {
        continue;
      }
      auto& use = edges[{ std::min(a, b), std::max(a, b) }];
      (a < b ? use.forward : use.backward)++;
    }
    const Point &p0 = points[tri[0]], &p1 = points[tri[1]], &p2 = points[tri[2]];
    sixVolume += dot(p0, cross(p1, p2));
    const Point e[3] = { sub(p1, p0), sub(p2, p1), sub(p0, p2) };
    const double len[3] = { norm(e[0]), norm(e[1]), norm(e[2]) };
    const double longest = std::max({ len[0], len[1], len[2] });
    const double area = 0.5 * norm(cross(e[0], e[1]));
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0] || !(area > 1e-12 * longest * longest))
    {
      q.degenerateTriangles++;
      continue;
    }
    anyShape = true;
    minimumAngle = std::min(minimumAngle, smallestAngle(p0, p1, p2));
    maximumAspect = std::max(maximumAspect, longest * (len[0] + len[1] + len[2]) / (4.0 * std::sqrt(3.0) * area));
  }
  for (const auto& [edge, use] : edges)
  {
    const int count = use.forward + use.backward;
    q.boundaryEdges += count == 1;
    q.nonManifoldEdges += count > 2;
    q.inconsistentEdges += count == 2 && use.forward != 1;
  }
  q.consistentlyOriented = q.inconsistentEdges == 0 && q.nonManifoldEdges == 0;
  q.volume = sixVolume / 6.0;
  q.minimumAngle = anyShape ? minimumAngle : 0.0;
  q.maximumAspectRatio = maximumAspect;

  auto self = findSelfIntersections(points, triangles);
  q.selfIntersections = self.intersectingPairs;
  q.selfIntersectingTriangles = std::count(self.intersecting.begin(), self.intersecting.end(), 1);
  q.selfIntersecting = std::move(self.intersecting);
  return q;
}

std::string describeProblems(const SurfaceQuality& q)
{
  std::ostringstream msg;
  const char* sep = "";
  auto add = [&](bool bad, const std::string& what) {
    if (bad)
    {
      msg << sep << what;
      sep = "; ";
    }
  };
  add(q.boundaryEdges > 0, std::to_string(q.boundaryEdges) + " boundary edges (the surface is open: cap it)");
  add(q.nonManifoldEdges > 0, std::to_string(q.nonManifoldEdges) + " non-manifold edges");
  add(q.degenerateTriangles > 0, std::to_string(q.degenerateTriangles) + " degenerate triangles");
  add(q.selfIntersections > 0, std::to_string(q.selfIntersections) + " pairs of intersecting triangles (" +
      std::to_string(q.selfIntersectingTriangles) + " triangles; see the SelfIntersecting cell array of VesselQuality)");
  return msg.str();
}

std::string describeDegradation(
  const SurfaceQuality& before, const SurfaceQuality& after, double angleBefore, double angleAfter)
{
  std::ostringstream msg;
  const char* sep = "";
  if (after.selfIntersections > before.selfIntersections)
  {
    msg << sep << after.selfIntersections << " pairs of triangles intersect (" << before.selfIntersections
        << " before; the VesselQuality filter marks them)";
    sep = "; ";
  }
  if (after.degenerateTriangles > before.degenerateTriangles)
  {
    msg << sep << after.degenerateTriangles << " triangles are degenerate (" << before.degenerateTriangles
        << " before)";
    sep = "; ";
  }
  if (angleAfter < 0.5 * angleBefore)
  {
    msg << sep << "the smallest angle of the moved triangles fell to " << angleAfter << " degrees (" << angleBefore
        << " before)";
  }
  return msg.str();
}
}
}
