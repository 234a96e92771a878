#include "LumenMorphs.h"

#include "Parallel.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <queue>
#include <cstdint>
#include <sstream>

namespace vesselmorph
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double Infinity = std::numeric_limits<double>::infinity();

/** Shortest arc-length distance from one node to every node (Dijkstra over branches). */
std::vector<double> nodeDistances(const VesselTree& tree, int source)
{
  std::vector<double> distance(tree.nodes().size(), Infinity);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  distance[source] = 0.0;
  queue.push({ 0.0, source });
  while (!queue.empty())
  {
    auto [d, n] = queue.top();
    queue.pop();
    if (d > distance[n])
    {
      continue;
    }
    for (int b : tree.nodes()[n].branches)
    {
      const auto& branch = tree.branches()[b];
      const int other = branch.startNode == n ? branch.endNode : branch.startNode;
      const double next = d + branch.length();
      if (next < distance[other])
      {
        distance[other] = next;
        queue.push({ next, other });
      }
    }
  }
  return distance;
}

void fail(const std::ostringstream& msg) { throw InputError(msg.str()); }
}

TreeDistance::TreeDistance(const VesselTree& tree, TreePoint origin)
  : Tree(tree)
  , Origin(origin)
{
  const auto& branch = tree.branches().at(origin.branch);
  FromStart = nodeDistances(tree, branch.startNode);
  FromEnd = nodeDistances(tree, branch.endNode);
}

double TreeDistance::operator()(TreePoint p) const
{
  if (p.branch == Origin.branch)
  {
    return std::abs(p.s - Origin.s);
  }
  const auto& from = Tree.branches()[Origin.branch];
  const auto& to = Tree.branches()[p.branch];
  const double toStart = p.s, toEnd = to.length() - p.s;
  const double viaStart = Origin.s + std::min(FromStart[to.startNode] + toStart, FromStart[to.endNode] + toEnd);
  const double viaEnd =
    from.length() - Origin.s + std::min(FromEnd[to.startNode] + toStart, FromEnd[to.endNode] + toEnd);
  return std::min(viaStart, viaEnd);
}

void validate(const StenosisParameters& p)
{
  std::ostringstream msg;
  if (!(p.areaReduction >= 0.0 && p.areaReduction < 100.0))
  {
    msg << "AreaReduction must be in [0, 100) percent (got " << p.areaReduction << ")";
    fail(msg);
  }
  if (!(p.width > 0.0) || !std::isfinite(p.width))
  {
    msg << "Width (sigma) must be positive (got " << p.width << ")";
    fail(msg);
  }
}

double stenosisScale(double u, const StenosisParameters& p)
{
  const double x = std::abs(u) / p.width;
  double g = 0.0;
  if (p.profile == StenosisProfile::Gaussian)
  {
    // Shifted so that it reaches zero at 4 sigma: nothing beyond moves at all.
    const double floor = std::exp(-8.0);
    g = x < 4.0 ? (std::exp(-0.5 * x * x) - floor) / (1.0 - floor) : 0.0;
  }
  else
  {
    g = x < 2.0 ? 0.5 * (1.0 + std::cos(Pi * x / 2.0)) : 0.0;
  }
  const double centre = std::sqrt(1.0 - p.areaReduction / 100.0);
  return 1.0 - (1.0 - centre) * g;
}

std::vector<Vec3> applyStenosis(const VesselTree& tree, const SurfaceBinding& binding,
  const SurfaceMesh& mesh, const StenosisParameters& p, std::vector<Vec3> storage)
{
  validate(p);
  const TreeDistance along(tree, p.center);
  std::vector<Vec3> points = std::move(storage);
  points.resize(mesh.points.size()); // every point is written in the parallel loop
  const auto& vertices = binding.vertices();
  parallelFor(points.size(), [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i)
    {
      const auto& v = vertices[i];
      const double f = v.cap >= 0 || v.branch < 0 ? 1.0 : stenosisScale(along({ v.branch, v.s }), p);
      if (f == 1.0)
      {
        points[i] = mesh.points[i];
        continue;
      }
      const Vec3 projection = tree.position(v.branch, v.s);
      points[i] = projection + f * (mesh.points[i] - projection);
    }
  });
  return points;
}

void validate(const AneurysmParameters& p)
{
  std::ostringstream msg;
  if (!p.center.allFinite())
  {
    msg << "Center is not finite";
    fail(msg);
  }
  if (!(p.radius > 0.0) || !std::isfinite(p.radius))
  {
    msg << "Radius (of the sphere of influence) must be positive (got " << p.radius << ")";
    fail(msg);
  }
  if (!(p.exponent > 0.0) || !std::isfinite(p.exponent))
  {
    msg << "Exponent must be positive (got " << p.exponent << ")";
    fail(msg);
  }
  if (!std::isfinite(p.height))
  {
    msg << "Height must be finite (got " << p.height << ")";
    fail(msg);
  }
}

std::vector<Vec3> vertexNormals(
  ArrayView<Vec3> points, ArrayView<Triangle> triangles, int smoothing, const Pieces& pieces)
{
  std::vector<Vec3> normals(points.size(), Vec3::Zero());
  for (const auto& tri : triangles)
  {
    // The cross product's length is twice the area: an area-weighted sum.
    const Vec3 n = (points[tri[1]] - points[tri[0]]).cross(points[tri[2]] - points[tri[0]]);
    for (auto id : tri)
    {
      normals[id] += n;
    }
  }
  pieces.sumShared(normals);
  for (int round = 0; round < smoothing; ++round)
  {
    // Sums over the triangles around each vertex, completed across pieces, then added.
    std::vector<Vec3> ring(normals.size(), Vec3::Zero());
    for (const auto& tri : triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        ring[tri[k]] += normals[tri[(k + 1) % 3]].normalized() * normals[tri[k]].norm();
      }
    }
    pieces.sumShared(ring);
    for (size_t i = 0; i < normals.size(); ++i)
    {
      normals[i] += ring[i];
    }
  }
  for (auto& n : normals)
  {
    const double len = n.norm();
    n = len > 0.0 ? Vec3(n / len) : Vec3::Zero();
  }
  return normals;
}

std::vector<Vec3> outwardWallNormals(
  const VesselTree& tree, const SurfaceBinding& binding, const SurfaceMesh& mesh, const Pieces& pieces)
{
  auto normals = vertexNormals(mesh.points, mesh.triangles, 2, pieces);
  const auto& vertices = binding.vertices();
  std::vector<double> facing{ 0.0 };
  for (size_t i = 0; i < mesh.points.size(); ++i)
  {
    const auto& v = vertices[i];
    if (v.cap < 0 && v.branch >= 0)
    {
      facing[0] += normals[i].dot(mesh.points[i] - tree.position(v.branch, v.s)) > 0.0 ? 1.0 : -1.0;
    }
  }
  pieces.sum(facing);
  if (facing[0] < 0.0)
  {
    for (auto& n : normals)
    {
      n = -n;
    }
  }
  return normals;
}

std::vector<Vec3> applyAneurysm(const SurfaceBinding& binding, const SurfaceMesh& mesh,
  const std::vector<Vec3>& outwardNormals, const AneurysmParameters& p, const Pieces& pieces,
  std::vector<Vec3> storage)
{
  validate(p);
  const auto& vertices = binding.vertices();
  std::vector<double> nearestOfAll{ Infinity };
  for (size_t i = 0; i < mesh.points.size(); ++i)
  {
    if (vertices[i].cap < 0)
    {
      nearestOfAll[0] = std::min(nearestOfAll[0], (mesh.points[i] - p.center).squaredNorm());
    }
  }
  pieces.min(nearestOfAll);
  const double nearest = std::sqrt(nearestOfAll[0]);
  if (!(nearest < p.radius))
  {
    std::ostringstream msg;
    msg << "no wall vertex lies within Radius " << p.radius << " of Center (nearest at " << nearest
        << "): increase Radius or move Center onto the vessel";
    throw InputError(msg.str());
  }
  const double wMax = std::pow(1.0 - nearest / p.radius, p.exponent);
  std::vector<Vec3> points = std::move(storage);
  points.resize(mesh.points.size()); // every point is written in the parallel loop
  const double radius2 = p.radius * p.radius;
  parallelFor(points.size(), [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i)
    {
      points[i] = mesh.points[i];
      const double d2 = (mesh.points[i] - p.center).squaredNorm();
      if (vertices[i].cap >= 0 || d2 >= radius2)
      {
        continue;
      }
      const double w = std::pow(1.0 - std::sqrt(d2) / p.radius, p.exponent);
      points[i] += (p.height * w / wMax) * outwardNormals[i];
    }
  });
  return points;
}

int invertedTriangles(const SurfaceMesh& mesh, ArrayView<Vec3> after)
{
  std::atomic<int> count{ 0 };
  parallelFor(mesh.triangles.size(), [&](size_t begin, size_t end) {
    int inverted = 0;
    for (size_t t = begin; t < end; ++t)
    {
      const auto& tri = mesh.triangles[t];
      if (after[tri[0]] == mesh.points[tri[0]] && after[tri[1]] == mesh.points[tri[1]] &&
        after[tri[2]] == mesh.points[tri[2]])
      {
        continue; // (a degenerate triangle that stays is not one that turned)
      }
      const Vec3 n0 = (mesh.points[tri[1]] - mesh.points[tri[0]]).cross(mesh.points[tri[2]] - mesh.points[tri[0]]);
      const Vec3 n1 = (after[tri[1]] - after[tri[0]]).cross(after[tri[2]] - after[tri[0]]);
      inverted += n0.dot(n1) <= 0.0;
    }
    count += inverted;
  });
  return count;
}

namespace
{
/**
 * The triangles a section plane can cut span its place along the branch, give or take a
 * fraction of the radius: the plane's normal is the smoothed tangent, while vertices project
 * onto the polyline's segments (and real meshes have triangles much longer than the point
 * spacing). The narrow margins are tried first (on curved real centerlines the cut often reaches
 * 0.1-0.35 radii off the place): when their triangles close up around the place they are the
 * section (the wide margin's extra triangles lie beside the plane), else the wide one is.
 */
constexpr double NarrowSectionMargins[] = { 0.05, 0.2 };
constexpr double WideSectionMargin = 0.5;

/** Area and nearest wall distance of a plane section through c (normal n) of some triangles. */
PlaneSection planeSection(ArrayView<Vec3> points, ArrayView<Triangle> triangles,
  const std::vector<int>& selected, const Vec3& c, const Vec3& n)
{
  PlaneSection section;
  for (int t : selected)
  {
    const auto& tri = triangles[t];
    double d[3];
    for (int k = 0; k < 3; ++k)
    {
      d[k] = (points[tri[k]] - c).dot(n);
    }
    Vec3 crossing[2];
    int found = 0;
    for (int k = 0; k < 3 && found < 2; ++k)
    {
      const double a = d[k], b = d[(k + 1) % 3];
      if ((a >= 0.0) != (b >= 0.0)) // a point exactly on the plane counts as above it
      {
        const double w = a / (a - b);
        crossing[found++] = points[tri[k]] + w * (points[tri[(k + 1) % 3]] - points[tri[k]]);
      }
    }
    if (found < 2)
    {
      continue;
    }
    // Orient the segment like the section loop of an outward-facing surface, then add the
    // signed area of the triangle it spans with the centre.
    const Vec3 normal = (points[tri[1]] - points[tri[0]]).cross(points[tri[2]] - points[tri[0]]);
    if ((crossing[1] - crossing[0]).dot(n.cross(normal)) < 0.0)
    {
      std::swap(crossing[0], crossing[1]);
    }
    section.area += 0.5 * (crossing[0] - c).cross(crossing[1] - c).dot(n);
    const Vec3 ab = crossing[1] - crossing[0];
    section.gap += ab;
    section.perimeter += ab.norm();
    const double u = ab.squaredNorm() > 0.0 ? std::clamp((c - crossing[0]).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    section.nearest = std::min(section.nearest, (crossing[0] + u * ab - c).norm());
  }
  return section;
}

/** The section at a tree place: from the narrow span when `narrowFirst` and it closes up, else
 * from the wide one. `place` receives the plane and the triangles cut. */
PlaneSection sectionAt(const VesselTree& tree, const SectionIndex& index, ArrayView<Vec3> points,
  ArrayView<Triangle> triangles, int branch, double s, bool narrowFirst, SectionPlace& place)
{
  const double r = tree.radius(branch, s);
  place.center = tree.position(branch, s);
  place.normal = tree.tangent(branch, s);
  for (const double margin : NarrowSectionMargins)
  {
    if (!narrowFirst)
    {
      break;
    }
    place.margin = margin * r;
    index.triangles(branch, s, place.margin, place.triangles);
    const PlaneSection narrow = planeSection(points, triangles, place.triangles, place.center, place.normal);
    if (narrow.closed())
    {
      return narrow;
    }
  }
  place.margin = WideSectionMargin * r;
  index.triangles(branch, s, place.margin, place.triangles);
  return planeSection(points, triangles, place.triangles, place.center, place.normal);
}
}

SectionIndex::SectionIndex(const VesselTree& tree, const SurfaceBinding& binding, const SurfaceMesh& mesh)
  : Binding(binding)
  , Mesh(mesh)
  , Branches(tree.branches().size())
{
  const auto& vertices = binding.vertices();
  // Calls visit(triangle, branch, span begin, span end) once for each branch a wall triangle
  // touches (caps are not sections).
  auto forEachBranch = [&](auto&& visit) {
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
    {
      const auto& tri = mesh.triangles[t];
      const VertexBinding* v[3] = { &vertices[tri[0]], &vertices[tri[1]], &vertices[tri[2]] };
      if (v[0]->branch == v[1]->branch && v[1]->branch == v[2]->branch)
      {
        if (v[0]->branch >= 0 && (v[0]->cap < 0 || v[1]->cap < 0 || v[2]->cap < 0))
        {
          // The usual case: all three on one branch.
          visit(static_cast<int>(t), v[0]->branch, std::min({ v[0]->s, v[1]->s, v[2]->s }),
            std::max({ v[0]->s, v[1]->s, v[2]->s }));
        }
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        if (v[k]->cap < 0 && v[k]->branch >= 0 && !(k > 0 && v[0]->branch == v[k]->branch) &&
          !(k > 1 && v[1]->branch == v[k]->branch))
        {
          double begin, end;
          span(static_cast<int>(t), v[k]->branch, begin, end);
          visit(static_cast<int>(t), v[k]->branch, begin, end);
        }
      }
    }
  };
  // A counting sort into buckets of about four triangles each (sized by the branches' share of
  // the tree's length): bucket sizes, then place.
  double treeLength = 0.0;
  for (const auto& branch : tree.branches())
  {
    treeLength += branch.length();
  }
  for (size_t b = 0; b < Branches.size(); ++b)
  {
    auto& branch = Branches[b];
    const double length = tree.branches()[b].length();
    const double share = treeLength > 0.0 ? length / treeLength : 1.0;
    const size_t buckets = std::max<size_t>(1, static_cast<size_t>(share * static_cast<double>(mesh.triangles.size()) / 4.0));
    branch.inverseBucketWidth = length > 0.0 ? static_cast<double>(buckets) / length : 1.0;
    branch.bucketStart.assign(buckets + 1, 0);
  }
  forEachBranch([&](int, int b, double begin, double end) {
    auto& branch = Branches[b];
    branch.widest = std::max(branch.widest, end - begin);
    ++branch.bucketStart[bucket(b, begin) + 1];
  });
  std::vector<std::vector<size_t>> next(Branches.size());
  for (size_t b = 0; b < Branches.size(); ++b)
  {
    auto& start = Branches[b].bucketStart;
    std::partial_sum(start.begin(), start.end(), start.begin());
    next[b].assign(start.begin(), start.end() - 1);
    Branches[b].triangles.resize(start.back());
  }
  forEachBranch([&](int t, int b, double begin, double) { Branches[b].triangles[next[b][bucket(b, begin)]++] = t; });
}

void SectionIndex::span(int t, int b, double& begin, double& end) const
{
  const auto& vertices = Binding.vertices();
  begin = std::numeric_limits<double>::infinity(), end = -begin;
  for (auto id : Mesh.triangles[t])
  {
    if (vertices[id].branch == b)
    {
      begin = std::min(begin, vertices[id].s);
      end = std::max(end, vertices[id].s);
    }
  }
}

size_t SectionIndex::bucket(int b, double s) const
{
  const auto& branch = Branches[b];
  const double k = std::floor(s * branch.inverseBucketWidth);
  const size_t last = branch.bucketStart.size() - 2;
  return k <= 0.0 ? 0 : std::min(last, static_cast<size_t>(k));
}

void SectionIndex::triangles(int b, double s, double margin, std::vector<int>& out) const
{
  out.clear();
  const auto& branch = Branches[b];
  const double lo = s - branch.widest - margin, hi = s + margin;
  const size_t first = branch.bucketStart[bucket(b, lo)], last = branch.bucketStart[bucket(b, hi) + 1];
  for (size_t k = first; k < last; ++k)
  {
    double begin, end;
    const int t = branch.triangles[k];
    span(t, b, begin, end);
    if (begin >= lo && begin <= hi && end >= s - margin)
    {
      out.push_back(t);
    }
  }
}

SectionMonitor::SectionMonitor(
  const VesselTree& tree, const SurfaceBinding& binding, const SurfaceMesh& mesh, std::vector<TreeLocation> where)
  : Tree(tree)
  , Binding(binding)
  , Mesh(mesh)
  , Index(tree, binding, mesh)
  , Where(std::move(where))
  , Rest(Where.size())
  , Places(Where.size())
  , Measured(Where.size(), 0)
{
}

std::vector<SectionChange> SectionMonitor::changes(ArrayView<Vec3> after, const Pieces& pieces)
{
  // Only sections near moved vertices can change: the arc-length range of moved vertices per branch.
  const auto& vertices = Binding.vertices();
  const size_t branches = Tree.branches().size();
  std::vector<double> movedFirst(branches, Infinity), movedLast(branches, -Infinity);
  std::mutex merging;
  parallelFor(vertices.size(), [&](size_t begin, size_t end) {
    std::vector<double> first(branches, Infinity), last(branches, -Infinity);
    for (size_t i = begin; i < end; ++i)
    {
      if (vertices[i].branch >= 0 && after[i] != Mesh.points[i])
      {
        first[vertices[i].branch] = std::min(first[vertices[i].branch], vertices[i].s);
        last[vertices[i].branch] = std::max(last[vertices[i].branch], vertices[i].s);
      }
    }
    const std::lock_guard<std::mutex> lock(merging);
    for (size_t b = 0; b < branches; ++b)
    {
      movedFirst[b] = std::min(movedFirst[b], first[b]);
      movedLast[b] = std::max(movedLast[b], last[b]);
    }
  });
  pieces.min(movedFirst);
  pieces.max(movedLast);
  // A piece's share of a section never closes up: split surfaces always take the wide span,
  // so that every piece cuts the triangles the whole surface would.
  const bool narrowFirst = !pieces.split();
  // Section areas add up over the triangles cut, so over the pieces; nearest walls are minima.
  std::vector<double> oldArea(Where.size(), 0.0), newArea(Where.size(), 0.0);
  std::vector<double> oldNearest(Where.size(), Infinity), newNearest(Where.size(), Infinity);
  const size_t budget = 4 * Mesh.triangles.size();
  parallelFor(Where.size(), [&](size_t first, size_t last) {
    std::vector<int> selected;
    for (size_t k = first; k < last; ++k)
    {
      const auto& loc = Where[k];
      if (loc.branch < 0)
      {
        continue;
      }
      const double r = Tree.radius(loc.branch, loc.s);
      if (loc.s + 2.0 * r < movedFirst[loc.branch] || loc.s - 2.0 * r > movedLast[loc.branch])
      {
        continue;
      }
      SectionPlace& place = Places[k];
      if (!Measured[k])
      {
        Rest[k] = sectionAt(Tree, Index, Mesh.points, Mesh.triangles, loc.branch, loc.s, narrowFirst, place);
        Measured[k] = 1;
        if (Kept += place.triangles.size(); Kept > budget)
        {
          Kept -= place.triangles.size();
          std::vector<int>().swap(place.triangles);
        }
        place.triangles.shrink_to_fit();
      }
      // The moved section is cut from the triangles that made the rest one.
      const std::vector<int>* cut = &place.triangles;
      if (place.triangles.empty())
      {
        Index.triangles(loc.branch, loc.s, place.margin, selected);
        cut = &selected;
      }
      const PlaneSection now = planeSection(after, Mesh.triangles, *cut, place.center, place.normal);
      oldArea[k] = Rest[k].area, newArea[k] = now.area;
      oldNearest[k] = Rest[k].nearest, newNearest[k] = now.nearest;
    }
  });
  pieces.sum(oldArea);
  pieces.sum(newArea);
  pieces.min(oldNearest);
  pieces.min(newNearest);
  std::vector<SectionChange> changes(Where.size());
  for (size_t k = 0; k < Where.size(); ++k)
  {
    if (oldArea[k] > 0.0 && newArea[k] > 0.0 && std::isfinite(oldNearest[k]) && oldNearest[k] > 0.0)
    {
      changes[k] = { newNearest[k] / oldNearest[k], newArea[k] / oldArea[k] };
    }
  }
  return changes;
}

std::vector<double> sectionAreas(const VesselTree& tree, const SectionIndex& index, const SurfaceMesh& mesh,
  const std::vector<TreePoint>& where)
{
  std::vector<double> areas(where.size(), std::numeric_limits<double>::quiet_NaN());
  parallelFor(where.size(), [&](size_t first, size_t last) {
    SectionPlace place;
    for (size_t k = first; k < last; ++k)
    {
      const PlaneSection section =
        sectionAt(tree, index, mesh.points, mesh.triangles, where[k].branch, where[k].s, true, place);
      if (section.closed() && section.area != 0.0)
      {
        areas[k] = std::abs(section.area); // negative on inward-facing surfaces
      }
    }
  });
  return areas;
}
}
