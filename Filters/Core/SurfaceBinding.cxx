#include "SurfaceBinding.h"

#include "HugePages.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>
#include <string>

namespace vesselmorph
{
namespace
{
struct PlaneFit
{
  Vec3 center = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  double maxResidual = 0.0;
  double extent = 0.0;
};

PlaneFit fitPlane(const SurfaceMesh& mesh, const std::vector<int>& triangles)
{
  // The face's points once each, in increasing order (sorting the distinct ones only).
  std::vector<char> seen(mesh.points.size(), 0);
  std::vector<std::int64_t> ids;
  for (int t : triangles)
  {
    for (auto id : mesh.triangles[t])
    {
      if (!seen[id])
      {
        seen[id] = 1;
        ids.push_back(id);
      }
    }
  }
  std::sort(ids.begin(), ids.end());
  PlaneFit fit;
  for (auto id : ids)
  {
    fit.center += mesh.points[id];
  }
  fit.center /= static_cast<double>(ids.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (auto id : ids)
  {
    const Vec3 d = mesh.points[id] - fit.center;
    covariance += d * d.transpose();
    fit.extent = std::max(fit.extent, d.norm());
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  fit.normal = eigen.eigenvectors().col(0);
  for (auto id : ids)
  {
    fit.maxResidual = std::max(fit.maxResidual, std::abs((mesh.points[id] - fit.center).dot(fit.normal)));
  }
  return fit;
}

/** The tree end with its outward tangent: the inlet's points upstream, the others downstream. */
struct End
{
  int node;
  Vec3 position;
  Vec3 outward;
  double radius;
};

std::vector<End> treeEnds(const VesselTree& tree)
{
  std::vector<End> ends;
  for (size_t n = 0; n < tree.nodes().size(); ++n)
  {
    const auto& node = tree.nodes()[n];
    if (!node.isEnd())
    {
      continue;
    }
    const int b = node.branches.front();
    const auto& branch = tree.branches()[b];
    const bool atStart = branch.startNode == static_cast<int>(n);
    const double s = atStart ? 0.0 : branch.length();
    const Vec3 t = tree.tangent(b, s);
    ends.push_back({ static_cast<int>(n), node.position, atStart ? Vec3(-t) : t, tree.radius(b, s) });
  }
  return ends;
}

const End* nearestEnd(const std::vector<End>& ends, const Vec3& p)
{
  const End* best = nullptr;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (const auto& end : ends)
  {
    const double d = (end.position - p).norm() / (std::isfinite(end.radius) ? end.radius : 1.0);
    if (d < bestDistance)
    {
      bestDistance = d;
      best = &end;
    }
  }
  return best;
}

bool isPlanar(const PlaneFit& fit) { return fit.maxResidual <= 1e-3 * fit.extent + 1e-9; }
}

std::vector<Cap> detectCaps(const VesselTree& tree, const SurfaceMesh& mesh, HugeVector<Vec3>* triangleNormals)
{
  const auto ends = treeEnds(tree);
  std::vector<Cap> caps;
  // The unit normals asked for come out of the pass that screens the faces or finds the
  // triangles near the ends (their points loaded once).
  if (triangleNormals)
  {
    triangleNormals->resize(mesh.triangles.size());
  }
  auto crossProduct = [&](size_t t) {
    const auto& tri = mesh.triangles[t];
    return Vec3((mesh.points[tri[1]] - mesh.points[tri[0]]).cross(mesh.points[tri[2]] - mesh.points[tri[0]]));
  };
  if (!mesh.faceIds.empty())
  {
    // A plane's triangle normals add up to its area; a vessel wall's nearly cancel out. Only
    // the faces that pass this screen gather their triangles.
    struct NormalSum
    {
      Vec3 vector = Vec3::Zero();
      double area = 0.0;
    };
    std::map<int, NormalSum> sums;
    auto face = sums.end(); // triangles of a face mostly come in runs
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
    {
      if (face == sums.end() || face->first != mesh.faceIds[t])
      {
        face = sums.try_emplace(mesh.faceIds[t]).first;
      }
      const Vec3 n = crossProduct(t);
      face->second.vector += n;
      face->second.area += n.norm();
      if (triangleNormals)
      {
        (*triangleNormals)[t] = unit(n);
      }
    }
    std::map<int, std::vector<int>> screened; // by face id: the triangles, gathered in one pass
    for (const auto& [faceId, sum] : sums)
    {
      if (sum.vector.norm() > 0.5 * sum.area)
      {
        screened[faceId];
      }
    }
    auto gathering = screened.end();
    int gatheringId = 0;
    for (size_t t = 0; t < mesh.triangles.size() && !screened.empty(); ++t)
    {
      if (t == 0 || mesh.faceIds[t] != gatheringId)
      {
        gatheringId = mesh.faceIds[t];
        gathering = screened.find(gatheringId);
      }
      if (gathering != screened.end())
      {
        gathering->second.push_back(static_cast<int>(t));
      }
    }
    for (auto& [faceId, triangles] : screened)
    {
      const PlaneFit fit = fitPlane(mesh, triangles);
      const End* end = nearestEnd(ends, fit.center);
      if (!end || !isPlanar(fit) || std::abs(fit.normal.dot(end->outward)) < 0.5)
      {
        continue;
      }
      Cap cap;
      cap.node = end->node;
      cap.faceId = faceId;
      cap.center = fit.center;
      cap.normal = fit.normal.dot(end->outward) > 0 ? fit.normal : Vec3(-fit.normal);
      cap.triangles = std::move(triangles);
      caps.push_back(std::move(cap));
    }
    return caps;
  }
  // No face ids: grow the region of triangles facing along each end's tangent, near its axis
  // (within 1.5 radii of it and 2 along it: within 2.5 radii of the end). The triangles are
  // visited once, each tried against the ends within reach along x (sorted by it).
  std::vector<std::vector<int>> candidatesOf(ends.size());
  std::vector<int> seeds(ends.size(), -1); // each end's seed, by its place among the end's candidates
  std::vector<double> seedRadial(ends.size(), std::numeric_limits<double>::infinity());
  std::vector<int> byX;
  double reach = 0.0;
  for (size_t e = 0; e < ends.size(); ++e)
  {
    if (ends[e].radius > 0.0 && std::isfinite(ends[e].radius))
    {
      byX.push_back(static_cast<int>(e));
      reach = std::max(reach, 2.5 * (1.0 + 1e-9) * ends[e].radius);
    }
  }
  std::sort(byX.begin(), byX.end(), [&](int a, int b) { return ends[a].position.x() < ends[b].position.x(); });
  std::vector<double> xs;
  for (int e : byX)
  {
    xs.push_back(ends[e].position.x());
  }
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    if (triangleNormals)
    {
      (*triangleNormals)[t] = unit(crossProduct(t));
    }
    if (byX.empty())
    {
      continue;
    }
    const auto& tri = mesh.triangles[t];
    const Vec3 c = (mesh.points[tri[0]] + mesh.points[tri[1]] + mesh.points[tri[2]]) / 3.0;
    for (size_t k = std::lower_bound(xs.begin(), xs.end(), c.x() - reach) - xs.begin();
         k < xs.size() && xs[k] <= c.x() + reach; ++k)
    {
      const End& end = ends[byX[k]];
      const Vec3 d = c - end.position;
      if (!(d.squaredNorm() < 6.25 * (1.0 + 1e-9) * end.radius * end.radius))
      {
        continue;
      }
      const double axial = d.dot(end.outward);
      const double radial = (d - axial * end.outward).norm();
      if (radial < 1.5 * end.radius && std::abs(axial) < 2.0 * end.radius &&
        std::abs((triangleNormals ? (*triangleNormals)[t] : unit(crossProduct(t))).dot(end.outward)) > 0.95)
      {
        candidatesOf[byX[k]].push_back(static_cast<int>(t));
        if (radial < seedRadial[byX[k]])
        {
          seedRadial[byX[k]] = radial;
          seeds[byX[k]] = static_cast<int>(candidatesOf[byX[k]].size()) - 1;
        }
      }
    }
  }
  constexpr std::uint32_t NoCorner = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> firstCorner; // of each point among an end's corners (reset after each end)
  for (size_t e = 0; e < ends.size(); ++e)
  {
    const End& end = ends[e];
    const std::vector<int>& candidates = candidatesOf[e];
    const int seed = seeds[e];
    if (seed < 0)
    {
      continue;
    }
    // The cap: the candidates connected to the seed through shared points. Corners are (point,
    // place among the candidates), by point: each point's corners follow on from its first.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> corners;
    for (size_t j = 0; j < candidates.size(); ++j)
    {
      for (auto id : mesh.triangles[candidates[j]])
      {
        corners.push_back({ id, static_cast<std::uint32_t>(j) });
      }
    }
    std::sort(corners.begin(), corners.end());
    firstCorner.resize(mesh.points.size(), NoCorner);
    for (size_t k = corners.size(); k-- > 0;)
    {
      firstCorner[corners[k].first] = static_cast<std::uint32_t>(k);
    }
    std::vector<char> reached(candidates.size(), 0);
    reached[seed] = 1;
    std::vector<int> region{ candidates[seed] }, stack{ seed };
    while (!stack.empty())
    {
      const int j = stack.back();
      stack.pop_back();
      for (auto id : mesh.triangles[candidates[j]])
      {
        for (size_t k = firstCorner[id]; k < corners.size() && corners[k].first == id; ++k)
        {
          const std::uint32_t u = corners[k].second;
          if (!reached[u])
          {
            reached[u] = 1;
            region.push_back(candidates[u]);
            stack.push_back(static_cast<int>(u));
          }
        }
      }
    }
    for (const auto& corner : corners)
    {
      firstCorner[corner.first] = NoCorner;
    }
    const PlaneFit fit = fitPlane(mesh, region);
    if (region.size() < 3 || !isPlanar(fit))
    {
      continue;
    }
    Cap cap;
    cap.node = end.node;
    cap.center = fit.center;
    cap.normal = fit.normal.dot(end.outward) > 0 ? fit.normal : Vec3(-fit.normal);
    cap.triangles = std::move(region);
    caps.push_back(std::move(cap));
  }
  return caps;
}

SurfaceBinding SurfaceBinding::bind(const VesselTree& tree, const SurfaceMesh& mesh, bool keepTriangleNormals)
{
  SurfaceBinding binding;
  binding.Caps = detectCaps(tree, mesh, keepTriangleNormals ? &binding.TriangleNormals : nullptr);
  binding.Vertices.resize(mesh.points.size());
  // Cap vertices (rim included) go to the end their cap closes; only the others are searched for.
  for (size_t c = 0; c < binding.Caps.size(); ++c)
  {
    const Cap& cap = binding.Caps[c];
    const auto& node = tree.nodes()[cap.node];
    const int b = node.branches.front();
    const auto& branch = tree.branches()[b];
    const double s = branch.startNode == cap.node ? 0.0 : branch.length();
    for (int t : cap.triangles)
    {
      for (auto id : mesh.triangles[t])
      {
        auto& v = binding.Vertices[id];
        v.cap = static_cast<int>(c);
        v.branch = b;
        v.s = s;
        v.distance = (mesh.points[id] - node.position).norm();
      }
    }
  }
  tree.closestPoints(
    mesh.points, [&](size_t i) { return binding.Vertices[i].cap < 0; },
    [&](size_t i, const TreeLocation& loc) { binding.Vertices[i] = { loc.branch, -1, loc.s, loc.distance }; });
  return binding;
}

double SurfaceBinding::checkFit(const VesselTree& tree) const
{
  // A median of a few thousand evenly spread vertices tells a factor of 4 as well as all of them.
  constexpr size_t Sampled = 8192;
  auto ratiosEvery = [&](size_t stride) {
    std::vector<double> ratios;
    for (size_t i = 0; i < Vertices.size(); i += stride)
    {
      const auto& v = Vertices[i];
      if (v.cap < 0 && v.branch >= 0)
      {
        ratios.push_back(v.distance / tree.radius(v.branch, v.s));
      }
    }
    return ratios;
  };
  const size_t stride = std::max<size_t>(1, Vertices.size() / Sampled);
  std::vector<double> ratios = ratiosEvery(stride);
  if (ratios.empty() && stride > 1)
  {
    ratios = ratiosEvery(1); // the few wall vertices may all fall between the samples
  }
  if (ratios.empty())
  {
    throw InputError("the surface has no wall vertex near the centerlines");
  }
  std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
  const double median = ratios[ratios.size() / 2];
  if (median > 4.0 || median < 0.25)
  {
    std::ostringstream msg;
    msg << "the wall lies a median " << median << " centerline radii from the centerlines (about 1 expected): ";
    const double decades = std::log10(median);
    if (std::abs(std::abs(decades) - 1.0) < 0.2)
    {
      msg << "the centerlines and the surface look like they are in different units (mm versus cm: a factor of "
          << (median > 1.0 ? "10" : "1/10") << "); scale one of them";
    }
    else
    {
      msg << "the centerlines do not lie inside this surface, or their radius array is in other units";
    }
    throw InputError(msg.str());
  }
  return median;
}

std::vector<std::vector<double>> SurfaceBinding::measureRadius(const VesselTree& tree) const
{
  // The wall vertices' distances by the branch point nearest their projection, in one array:
  // the points of a branch in turn, each one's distances together.
  const auto& branches = tree.branches();
  std::vector<size_t> firstSlot(branches.size() + 1, 0);
  for (size_t b = 0; b < branches.size(); ++b)
  {
    firstSlot[b + 1] = firstSlot[b] + branches[b].points.size();
  }
  constexpr size_t NoSlot = std::numeric_limits<size_t>::max();
  HugeBuffer<size_t> slotOf(Vertices.size());
  std::vector<size_t> start(firstSlot.back() + 1, 0);
  for (size_t k = 0; k < Vertices.size(); ++k)
  {
    const auto& v = Vertices[k];
    slotOf[k] = NoSlot;
    if (v.cap >= 0 || v.branch < 0)
    {
      continue;
    }
    const auto& arc = branches[v.branch].arc;
    const auto it = std::lower_bound(arc.begin(), arc.end(), v.s);
    size_t i = std::min<size_t>(it - arc.begin(), arc.size() - 1);
    if (i > 0 && v.s - arc[i - 1] < arc[i] - v.s)
    {
      --i;
    }
    slotOf[k] = firstSlot[v.branch] + i;
    ++start[slotOf[k] + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<double> distances(start.back());
  {
    std::vector<size_t> next(start.begin(), start.end() - 1);
    for (size_t k = 0; k < Vertices.size(); ++k)
    {
      if (slotOf[k] != NoSlot)
      {
        distances[next[slotOf[k]]++] = Vertices[k].distance;
      }
    }
  }
  std::vector<std::vector<double>> radius(branches.size());
  std::vector<double> pool;
  for (size_t b = 0; b < branches.size(); ++b)
  {
    // Neighbouring points pooled, nearest first, until there are 8 distances (sparse meshes
    // still give a value at every point): the median of that run of the array.
    const size_t n = branches[b].points.size(), slot0 = firstSlot[b];
    radius[b].assign(n, std::numeric_limits<double>::quiet_NaN());
    for (size_t i = 0; i < n; ++i)
    {
      size_t lo = i, hi = i + 1; // points [lo, hi)
      for (size_t w = 1; start[slot0 + hi] - start[slot0 + lo] < 8 && w < n; ++w)
      {
        lo = i >= w ? i - w : 0;
        hi = std::min(n, i + w + 1);
      }
      double* first = distances.data() + start[slot0 + lo];
      double* last = distances.data() + start[slot0 + hi];
      if (hi - lo > 1)
      {
        // (a copy: reordering the shared run in place would mix the points' distances)
        pool.assign(first, last);
        first = pool.data(), last = pool.data() + pool.size();
      }
      if (first != last)
      {
        double* const middle = first + (last - first) / 2;
        std::nth_element(first, middle, last);
        radius[b][i] = *middle;
      }
    }
  }
  return radius;
}
}
