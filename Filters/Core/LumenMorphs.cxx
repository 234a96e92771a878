#include "LumenMorphs.h"

#include "HugePages.h"
#include "Parallel.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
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

namespace
{
/** The stenosis profile at u: 1 at the centre, 0 from 4 sigma (Gaussian) or 2 sigma (cosine) on. */
double stenosisProfile(double u, const StenosisParameters& p)
{
  const double x = std::abs(u) / p.width;
  if (p.profile == StenosisProfile::Gaussian)
  {
    // Shifted so that it reaches zero at 4 sigma: nothing beyond moves at all.
    const double floor = std::exp(-8.0);
    return x < 4.0 ? (std::exp(-0.5 * x * x) - floor) / (1.0 - floor) : 0.0;
  }
  return x < 2.0 ? 0.5 * (1.0 + std::cos(Pi * x / 2.0)) : 0.0;
}

/**
 * The rest points but band vertex k (`band` ascending) at moved(k), in `storage`'s memory (an
 * earlier result's, already resident): one pass, each point written once.
 */
template <class Moved>
HugeVector<Vec3> restPointsMoving(
  const SurfaceMesh& mesh, const HugeVector<std::uint32_t>& band, Moved&& moved, HugeVector<Vec3> storage)
{
  HugeVector<Vec3> points = std::move(storage);
  points.resize(mesh.points.size());
  parallelFor(points.size(), [&](size_t begin, size_t end) {
    size_t k = std::lower_bound(band.begin(), band.end(), begin) - band.begin();
    for (size_t i = begin; i < end; ++i)
    {
      if (k < band.size() && band[k] == i)
      {
        points[i] = moved(k++);
      }
      else
      {
        points[i] = mesh.points[i];
      }
    }
  });
  return points;
}

/** The scale factor where the profile is g. */
double stenosisScaleFor(double g, const StenosisParameters& p)
{
  const double centre = std::sqrt(1.0 - p.areaReduction / 100.0);
  return 1.0 - (1.0 - centre) * g;
}
}

double stenosisScale(double u, const StenosisParameters& p) { return stenosisScaleFor(stenosisProfile(u, p), p); }

HugeVector<Vec3> applyStenosis(const VesselTree& tree, const SurfaceBinding& binding,
  const SurfaceMesh& mesh, const StenosisParameters& p, HugeVector<Vec3> storage)
{
  return applyStenosis(mesh, stenosisBand(tree, binding, mesh, p), p, std::move(storage));
}

StenosisBand stenosisBand(
  const VesselTree& tree, const SurfaceBinding& binding, const SurfaceMesh& mesh, const StenosisParameters& p)
{
  validate(p);
  const TreeDistance along(tree, p.center);
  const auto& vertices = binding.vertices();
  HugeVector<double> profile(mesh.points.size());
  parallelFor(profile.size(), [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i)
    {
      const auto& v = vertices[i];
      profile[i] = v.cap >= 0 || v.branch < 0 ? 0.0 : stenosisProfile(along({ v.branch, v.s }), p);
    }
  });
  StenosisBand band;
  band.vertices.reserve(profile.size() - static_cast<size_t>(std::count(profile.begin(), profile.end(), 0.0)));
  for (size_t i = 0; i < profile.size(); ++i)
  {
    if (profile[i] != 0.0)
    {
      band.vertices.push_back(static_cast<std::uint32_t>(i));
    }
  }
  band.projections.resize(band.vertices.size());
  band.profile.resize(band.vertices.size());
  parallelFor(band.vertices.size(), [&](size_t begin, size_t end) {
    for (size_t k = begin; k < end; ++k)
    {
      const auto& v = vertices[band.vertices[k]];
      band.projections[k] = tree.position(v.branch, v.s);
      band.profile[k] = profile[band.vertices[k]];
    }
  });
  return band;
}

HugeVector<Vec3> applyStenosis(
  const SurfaceMesh& mesh, const StenosisBand& band, const StenosisParameters& p, HugeVector<Vec3> storage)
{
  validate(p);
  // (A copy the writes to the points cannot alias: the centre's square root is taken once.)
  const StenosisParameters at = p;
  return restPointsMoving(
    mesh, band.vertices,
    [&](size_t k) {
      const double f = stenosisScaleFor(band.profile[k], at);
      const Vec3& rest = mesh.points[band.vertices[k]];
      const Vec3& projection = band.projections[k];
      return f != 1.0 ? Vec3(projection + f * (rest - projection)) : rest;
    },
    std::move(storage));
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

HugeVector<Vec3> vertexNormals(
  ArrayView<Vec3> points, ArrayView<Triangle> triangles, int smoothing, const Pieces& pieces)
{
  HugeVector<Vec3> normals(points.size(), Vec3::Zero());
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
    HugeVector<Vec3> ring(normals.size(), Vec3::Zero());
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
    n = unit(n);
  }
  return normals;
}

HugeVector<Vec3> outwardWallNormals(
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

double nearestWallDistance(
  const SurfaceBinding& binding, const SurfaceMesh& mesh, const Vec3& center, const Pieces& pieces)
{
  const auto& vertices = binding.vertices();
  std::vector<double> nearestOfAll{ Infinity };
  std::mutex merging;
  parallelFor(mesh.points.size(), [&](size_t begin, size_t end) {
    double nearest2 = Infinity;
    for (size_t i = begin; i < end; ++i)
    {
      if (vertices[i].cap < 0)
      {
        nearest2 = std::min(nearest2, (mesh.points[i] - center).squaredNorm());
      }
    }
    const std::lock_guard<std::mutex> lock(merging);
    nearestOfAll[0] = std::min(nearestOfAll[0], nearest2);
  });
  pieces.min(nearestOfAll);
  return std::sqrt(nearestOfAll[0]);
}

HugeVector<Vec3> applyAneurysm(const SurfaceBinding& binding, const SurfaceMesh& mesh,
  ArrayView<Vec3> outwardNormals, const AneurysmParameters& p, double nearestWall, HugeVector<Vec3> storage)
{
  return applyAneurysm(mesh, outwardNormals, aneurysmBand(binding, mesh, p, nearestWall), p, std::move(storage));
}

AneurysmBand aneurysmBand(
  const SurfaceBinding& binding, const SurfaceMesh& mesh, const AneurysmParameters& p, double nearestWall)
{
  validate(p);
  if (!(nearestWall < p.radius))
  {
    std::ostringstream msg;
    msg << "no wall vertex lies within Radius " << p.radius << " of Center (nearest at " << nearestWall
        << "): increase Radius or move Center onto the vessel";
    throw InputError(msg.str());
  }
  const auto& vertices = binding.vertices();
  constexpr double Outside = -1.0;
  HugeVector<double> weight(mesh.points.size());
  const double radius2 = p.radius * p.radius;
  parallelFor(weight.size(), [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i)
    {
      const double d2 = (mesh.points[i] - p.center).squaredNorm();
      weight[i] = vertices[i].cap >= 0 || d2 >= radius2 ? Outside : std::pow(1.0 - std::sqrt(d2) / p.radius, p.exponent);
    }
  });
  AneurysmBand band;
  band.peak = std::pow(1.0 - nearestWall / p.radius, p.exponent);
  for (size_t i = 0; i < weight.size(); ++i)
  {
    if (weight[i] != Outside)
    {
      band.vertices.push_back(static_cast<std::uint32_t>(i));
      band.weights.push_back(weight[i]);
    }
  }
  return band;
}

HugeVector<Vec3> applyAneurysm(const SurfaceMesh& mesh, ArrayView<Vec3> outwardNormals, const AneurysmBand& band,
  const AneurysmParameters& p, HugeVector<Vec3> storage)
{
  validate(p);
  return restPointsMoving(
    mesh, band.vertices,
    [&](size_t k) {
      const std::uint32_t i = band.vertices[k];
      return Vec3(mesh.points[i] + (p.height * band.weights[k] / band.peak) * outwardNormals[i]);
    },
    std::move(storage));
}

MovedVertexNormals::MovedVertexNormals(ArrayView<Vec3> after, ArrayView<Triangle> triangles, ArrayView<char> moved,
  ArrayView<char> corners, ArrayView<Vec3> restNormals, ArrayView<Vec3> restTriangleNormals,
  HugeVector<Vec3>* triangleNormals)
  : Rest(restNormals)
  , Again(corners)
  , Sums(after.size())
{
  // The vertices of moved triangles sum their triangles' normals again, in the same order; the
  // others keep their rest normals, and are not touched here (two passes over all the points
  // fewer: the caller reads each normal once, into its output). Their sums start from zero in
  // one pass along the points (set at each triangle's vertices, they would be as many misses).
  for (size_t i = 0; i < Sums.size(); ++i)
  {
    if (Again[i])
    {
      Sums[i] = Vec3::Zero();
    }
  }
  if (triangleNormals)
  {
    triangleNormals->resize(triangles.size()); // (the moved ones are written below)
  }
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    const auto& tri = triangles[t];
    if (Again[tri[0]] | Again[tri[1]] | Again[tri[2]])
    {
      const Vec3 n = (after[tri[1]] - after[tri[0]]).cross(after[tri[2]] - after[tri[0]]);
      for (auto id : tri)
      {
        if (Again[id])
        {
          Sums[id] += n;
        }
      }
      if (moved[t])
      {
        Turned += !(n.dot(restTriangleNormals[t]) > 0.0);
        if (triangleNormals)
        {
          (*triangleNormals)[t] = unit(n);
        }
      }
    }
  }
}

HugeVector<char> movedVertices(const SurfaceMesh& mesh, ArrayView<Vec3> after)
{
  HugeVector<char> vertices(mesh.points.size());
  parallelFor(vertices.size(), [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i)
    {
      vertices[i] = after[i] != mesh.points[i];
    }
  });
  return vertices;
}

HugeVector<char> movedTriangles(ArrayView<Triangle> triangles, ArrayView<char> movedVertices)
{
  HugeVector<char> moved(triangles.size());
  parallelFor(triangles.size(), [&](size_t begin, size_t end) {
    for (size_t t = begin; t < end; ++t)
    {
      const auto& tri = triangles[t];
      moved[t] = movedVertices[tri[0]] | movedVertices[tri[1]] | movedVertices[tri[2]];
    }
  });
  return moved;
}

HugeVector<char> movedCorners(ArrayView<Triangle> triangles, ArrayView<char> moved, size_t vertices)
{
  HugeVector<char> corners(vertices, 0);
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    if (moved[t])
    {
      for (auto id : triangles[t])
      {
        corners[id] = 1;
      }
    }
  }
  return corners;
}

int turnedTriangles(ArrayView<Triangle> triangles, ArrayView<Vec3> after, ArrayView<char> moved,
  ArrayView<Vec3> restNormals, HugeVector<Vec3>* normals)
{
  if (normals)
  {
    normals->resize(triangles.size()); // (the moved ones are written below)
  }
  std::atomic<int> turned{ 0 };
  parallelFor(triangles.size(), [&](size_t begin, size_t end) {
    int count = 0;
    for (size_t t = begin; t < end; ++t)
    {
      // Subdivided and remeshed surfaces number a triangle's vertices far apart, each point a
      // miss: start loading those of a moved triangle ahead (the SimVascular demo's Tortuosity
      // at 149k, every triangle moved: 10 % quicker).
      constexpr size_t Ahead = 16;
      if (t + Ahead < end && moved[t + Ahead])
      {
        for (auto id : triangles[t + Ahead])
        {
          __builtin_prefetch(&after[id]);
        }
      }
      if (!moved[t])
      {
        continue;
      }
      const auto& tri = triangles[t];
      const Vec3 now = (after[tri[1]] - after[tri[0]]).cross(after[tri[2]] - after[tri[0]]);
      count += !(now.dot(restNormals[t]) > 0.0);
      if (normals)
      {
        (*normals)[t] = unit(now);
      }
    }
    turned += count;
  });
  return turned;
}

namespace
{
/**
 * The triangles a section plane can cut span its place along the branch, give or take a
 * fraction of the radius: the plane's normal is the smoothed tangent, while vertices project
 * onto the polyline's segments (and real meshes have triangles much longer than the point
 * spacing; on curved real centerlines the cut reaches 0.1-0.35 radii off the place). A section
 * is the loop walked from a cut triangle beginning nearest the place (the seed margins, tried in
 * turn) over the triangles spanning the place within the wide margin. Where that loop does not
 * close around the place (at junctions, say), it is cut from every triangle spanning it instead:
 * those of a narrow margin when they close up, else of the wide one.
 */
constexpr double SeedMargins[] = { 0.05, 0.2, 0.5 };
constexpr double NarrowSectionMargins[] = { 0.05, 0.2 };
constexpr double WideSectionMargin = 0.5;

/** @brief A section plane, and a direction in it for the ray that tells whether a loop surrounds its centre. */
struct Plane
{
  Plane(const Vec3& c, const Vec3& n)
    : center(c)
    , normal(n)
    , ray(n.unitOrthogonal())
    , side(n.cross(ray))
  {
  }
  double distance(const Vec3& x) const { return (x - center).dot(normal); }
  /**
   * The signed distances of a triangle's vertices, and which are above the plane (bit k for
   * vertex k; a point exactly on the plane counts as above it): 0 or 7 when it misses it.
   */
  template <class Vertices>
  unsigned sides(ArrayView<Vec3> points, const Vertices& tri, double d[3]) const
  {
    unsigned above = 0;
    for (int k = 0; k < 3; ++k)
    {
      d[k] = distance(points[tri[k]]);
      above |= (d[k] >= 0.0 ? 1u : 0u) << k;
    }
    return above;
  }
  bool cuts(ArrayView<Vec3> points, const Triangle& tri) const
  {
    double d[3];
    const unsigned above = sides(points, tri, d);
    return above != 0 && above != 7;
  }
  Vec3 center, normal, ray, side;
};

/**
 * What a section adds up: its area and nearest wall distance, or also what tells whether it
 * closes round the centre (gap, perimeter and ray crossings), which only finding a loop asks.
 */
enum class Measure
{
  AreaAndNearest,
  WithClosure
};

/** Where the plane crosses the edge from a to b, their signed distances da and db from it. */
inline Vec3 edgeCrossing(const Vec3& a, const Vec3& b, double da, double db)
{
  const double w = da / (da - db);
  return a + w * (b - a);
}

/**
 * Adds a triangle's segment of the section, from the crossing of its edge that goes down
 * through the plane to that of the edge that comes up: the way the section loop of an
 * outward-facing surface runs (for a triangle wound about its normal n, (plane normal) x n).
 */
template <Measure What>
__attribute__((always_inline)) inline void addSegment(
  PlaneSection& section, const Vec3& down, const Vec3& up, const Plane& plane)
{
  const Vec3& c = plane.center;
  const Vec3 c0 = down - c, c1 = up - c;
  // c0 x c1 . n in scalars (Eigen's version stored the cross product and read it back in a way
  // the processor could not forward: a sixth of this function's time).
  const Vec3& n = plane.normal;
  const double cx = c0.y() * c1.z() - c0.z() * c1.y(), cy = c0.z() * c1.x() - c0.x() * c1.z(),
               cz = c0.x() * c1.y() - c0.y() * c1.x();
  section.area += 0.5 * ((cx * n.x() + cy * n.y()) + cz * n.z());
  const Vec3 ab = up - down;
  const double length2 = ab.squaredNorm();
  if constexpr (What == Measure::WithClosure)
  {
    section.gap += ab;
    section.perimeter += std::sqrt(length2);
  }
  // The segment's nearest point to the centre, only where it can beat the nearest so far: along
  // the segment the squared distance falls at most length^2 / 4 below its smaller end's.
  const double end2 = std::min(c0.squaredNorm(), c1.squaredNorm());
  if (end2 - 0.25 * length2 < section.nearest * section.nearest)
  {
    const double u = length2 > 0.0 ? std::clamp(-c0.dot(ab) / length2, 0.0, 1.0) : 0.0;
    section.nearest = std::min(section.nearest, (c0 + u * ab).norm());
  }
  if constexpr (What == Measure::WithClosure)
  {
    const double y0 = c0.dot(plane.side), y1 = c1.dot(plane.side);
    if ((y0 >= 0.0) != (y1 >= 0.0))
    {
      const double x0 = c0.dot(plane.ray), x1 = c1.dot(plane.ray);
      section.rayCrossings += x0 + (x1 - x0) * y0 / (y0 - y1) > 0.0;
    }
  }
}

/**
 * addCut() (area and nearest) of a triangle the plane cuts with the vertices `above` it (bit k
 * for vertex k, as Plane::sides) known: its edges that go down and come up looked up, not found
 * by branches, which mispredict. point(k) and distance(k): vertex k and its signed distance.
 */
template <class Point, class Distance>
void addKnownCut(PlaneSection& section, unsigned above, Point&& point, Distance&& distance, const Plane& plane)
{
  constexpr int Down[8] = { 0, 0, 1, 1, 2, 0, 2, 0 }, Up[8] = { 0, 2, 0, 2, 1, 1, 0, 0 };
  auto crossing = [&](int k) {
    const int next = (k + 1) % 3;
    return edgeCrossing(point(k), point(next), distance(k), distance(next));
  };
  addSegment<Measure::AreaAndNearest>(section, crossing(Down[above]), crossing(Up[above]), plane);
}

/**
 * The two edges of a triangle (its vertices at signed distances d from a plane) the plane
 * crosses, into `crossed` (k: from vertex k to vertex k + 1). False when it misses the triangle.
 */
inline bool crossedEdges(const double d[3], int crossed[2])
{
  int found = 0;
  for (int k = 0; k < 3 && found < 2; ++k)
  {
    if ((d[k] >= 0.0) != (d[(k + 1) % 3] >= 0.0))
    {
      crossed[found++] = k;
    }
  }
  return found == 2;
}

/**
 * Adds the cut of triangle `tri` (its vertices at signed distances d from the plane) to a
 * section; `crossed` receives the two edges the plane crosses, as crossedEdges(). False when the
 * plane misses the triangle.
 */
template <Measure What, class Vertices>
bool addCut(PlaneSection& section, ArrayView<Vec3> points, const Vertices& tri, const double d[3], const Plane& plane,
  int crossed[2])
{
  if (!crossedEdges(d, crossed))
  {
    return false;
  }
  Vec3 crossing[2]; // down, up
  for (int e = 0; e < 2; ++e)
  {
    const int k = crossed[e], next = (k + 1) % 3;
    crossing[d[k] >= 0.0 ? 0 : 1] = edgeCrossing(points[tri[k]], points[tri[next]], d[k], d[next]);
  }
  addSegment<What>(section, crossing[0], crossing[1], plane);
  return true;
}

CutTriangle cutTriangle(int t, const Triangle& tri, unsigned above)
{
  return { t, tri, static_cast<unsigned char>(above) };
}

/** The plane section of some triangles; `cut`, when given, receives those the plane cuts. */
template <Measure What>
PlaneSection planeSection(ArrayView<Vec3> points, ArrayView<Triangle> triangles, const std::vector<int>& selected,
  const Plane& plane, std::vector<CutTriangle>* cut = nullptr)
{
  PlaneSection section;
  int crossed[2];
  double d[3];
  for (int t : selected)
  {
    // (most of them miss the plane: told here, without a call)
    const unsigned above = plane.sides(points, triangles[t], d);
    if (above != 0 && above != 7 && addCut<What>(section, points, triangles[t], d, plane, crossed) && cut)
    {
      cut->push_back(cutTriangle(t, triangles[t], above));
    }
  }
  return section;
}

/**
 * `count` triangles (`cornersOf(j)`: the vertex ids of the j-th) by their vertices, the vertex
 * list in the order first met; `table` is scratch, an open-addressing table from vertex id to
 * position in the list, kept under half full.
 */
template <class CornersOf>
void shareCorners(size_t count, CornersOf&& cornersOf, SharedCorners& out,
  std::vector<std::pair<std::uint32_t, std::uint32_t>>& table)
{
  constexpr std::uint32_t Empty = std::numeric_limits<std::uint32_t>::max();
  size_t mask = 0;
  auto slotOf = [&](std::uint32_t id) {
    size_t slot = (id * 2654435761u >> 7) & mask;
    while (table[slot].first != Empty && table[slot].first != id)
    {
      slot = (slot + 1) & mask;
    }
    return slot;
  };
  auto resize = [&](size_t capacity) {
    mask = capacity - 1;
    table.assign(capacity, { Empty, 0 });
    for (size_t i = 0; i < out.vertices.size(); ++i)
    {
      table[slotOf(out.vertices[i])] = { out.vertices[i], static_cast<std::uint32_t>(i) };
    }
  };
  out.vertices.clear();
  out.corners.resize(count);
  size_t capacity = 16;
  while (capacity < count) // (a strip of triangles has about half as many vertices)
  {
    capacity *= 2;
  }
  resize(capacity);
  for (size_t j = 0; j < count; ++j)
  {
    const auto tri = cornersOf(j);
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t id = tri[k];
      size_t slot = slotOf(id);
      if (table[slot].first == Empty)
      {
        out.vertices.push_back(id);
        if (2 * out.vertices.size() > table.size())
        {
          resize(2 * table.size());
          slot = slotOf(id);
        }
        table[slot] = { id, static_cast<std::uint32_t>(out.vertices.size() - 1) };
      }
      out.corners[j][k] = table[slot].second;
    }
  }
}

/** The distances from the plane of the vertices of `shared`, into `distances`. */
void vertexDistances(ArrayView<Vec3> points, const SharedCorners& shared, const Plane& plane, std::vector<double>& distances)
{
  distances.resize(shared.vertices.size());
  for (size_t i = 0; i < shared.vertices.size(); ++i)
  {
    distances[i] = plane.distance(points[shared.vertices[i]]);
  }
}

/** Adds the cut of triangle j of `shared` (its vertices' `distances`) to a section; false when the plane misses it. */
bool addSharedCut(PlaneSection& section, ArrayView<Vec3> points, const SharedCorners& shared, size_t j,
  const std::vector<double>& distances, const Plane& plane)
{
  const auto& corners = shared.corners[j];
  const double d[3] = { distances[corners[0]], distances[corners[1]], distances[corners[2]] };
  if ((d[0] >= 0.0) == (d[1] >= 0.0) && (d[1] >= 0.0) == (d[2] >= 0.0))
  {
    return false;
  }
  const std::array<std::uint32_t, 3> tri{ shared.vertices[corners[0]], shared.vertices[corners[1]],
    shared.vertices[corners[2]] };
  int crossed[2];
  return addCut<Measure::AreaAndNearest>(section, points, tri, d, plane, crossed);
}

/**
 * The section (area and nearest wall) of the triangles `shared`, what planeSection() gives them to
 * the bit: each vertex's distance from the plane found once (into `distances`, scratch), then the
 * triangles the plane cuts added in order.
 */
PlaneSection sharedCornersSection(
  ArrayView<Vec3> points, const SharedCorners& shared, const Plane& plane, std::vector<double>& distances)
{
  vertexDistances(points, shared, plane, distances);
  PlaneSection section;
  for (size_t j = 0; j < shared.corners.size(); ++j)
  {
    addSharedCut(section, points, shared, j, distances, plane);
  }
  return section;
}

/**
 * The section of a place's last follow or walk taken again, when every vertex of its triangles
 * (summed and others) kept its side of the plane: what sameCut() over `lastSummed` gives after
 * the others' check, to the bit, each vertex's distance found once. False, with `section`
 * undefined, when one has not. The shared form is built by rememberRepeat().
 */
bool repeatedSection(ArrayView<Vec3> points, const SectionPlace& place, const Plane& plane, PlaneSection& section,
  std::vector<double>& distances)
{
  vertexDistances(points, place.lastShared, plane, distances);
  for (size_t i = 0; i < distances.size(); ++i)
  {
    if ((distances[i] >= 0.0 ? 1 : 0) != place.lastSides[i])
    {
      return false;
    }
  }
  const auto& shared = place.lastShared;
  PlaneSection summed; // (a local: its sums stay in registers)
  for (size_t j = 0; j < place.lastSummed.size(); ++j)
  {
    const auto& corners = shared.corners[j];
    const auto& sides = place.lastSides;
    const unsigned above = sides[corners[0]] | sides[corners[1]] << 1 | sides[corners[2]] << 2;
    addKnownCut(
      summed, above, [&](int k) -> const Vec3& { return points[shared.vertices[corners[k]]]; },
      [&](int k) { return distances[corners[k]]; }, plane);
  }
  section = summed;
  return true;
}

/** Keeps a place's `lastSummed` and `lastOthers` by their vertices with their sides, for repeatedSection(). */
void rememberRepeat(SectionPlace& place, std::vector<std::pair<std::uint32_t, std::uint32_t>>& table)
{
  const auto& summed = place.lastSummed;
  const auto& others = place.lastOthers;
  auto cutOf = [&](size_t j) -> const CutTriangle& { return j < summed.size() ? summed[j] : others[j - summed.size()]; };
  shareCorners(summed.size() + others.size(), [&](size_t j) { return cutOf(j).vertices; }, place.lastShared, table);
  place.lastSides.assign(place.lastShared.vertices.size(), 0);
  for (size_t j = 0; j < summed.size() + others.size(); ++j)
  {
    for (int k = 0; k < 3; ++k)
    {
      place.lastSides[place.lastShared.corners[j][k]] = (cutOf(j).sides >> k) & 1u;
    }
  }
}

/**
 * The section (area and nearest wall) cut from the triangles of an earlier cut, when each still
 * has its vertices on the same sides of the plane (so that the plane crosses the same edges: the
 * same chain of triangles). False, with `section` undefined, when one has not.
 */
bool sameCut(ArrayView<Vec3> points, const std::vector<CutTriangle>& earlier,
  const Plane& plane, PlaneSection& section)
{
  section = PlaneSection();
  double d[3];
  for (const auto& cut : earlier)
  {
    if (plane.sides(points, cut.vertices, d) != cut.sides)
    {
      return false;
    }
    addKnownCut(
      section, cut.sides, [&](int k) -> const Vec3& { return points[cut.vertices[k]]; },
      [&](int k) { return d[k]; }, plane);
  }
  return !earlier.empty();
}

/**
 * Walks the plane's cut across the edges it crosses from `seed` (a triangle it cuts) both ways,
 * each until an edge without exactly one triangle across or a triangle `accept` refuses, or
 * until back at the seed; adds the triangles to `section` and to `cut`. True when it came back:
 * the piece of the cut is a loop.
 */
template <Measure What, class Accept>
bool walkCut(const SectionIndex& index, ArrayView<Vec3> points, ArrayView<Triangle> triangles, int seed,
  const Plane& plane, Accept&& accept, PlaneSection& section, std::vector<CutTriangle>& cut)
{
  int crossed[2];
  double d[3];
  unsigned above = plane.sides(points, triangles[seed], d);
  if (!accept(seed) || !addCut<What>(section, points, triangles[seed], d, plane, crossed))
  {
    return false;
  }
  cut.push_back(cutTriangle(seed, triangles[seed], above));
  // The triangle after t is across one of its edges: start loading their vertex ids and
  // neighbours while t is measured (t's own neighbours were asked for a step ago).
  auto prefetchAround = [&](int t) {
    for (int k = 0; k < 3; ++k)
    {
      if (const int n = index.across(t, k); n >= 0)
      {
        __builtin_prefetch(&triangles[n]);
        index.prefetchAcross(n);
      }
    }
  };
  prefetchAround(seed);
  const int seedExits[2] = { crossed[0], crossed[1] };
  for (const int firstExit : seedExits)
  {
    int t = seed, exit = firstExit;
    for (size_t steps = 0; steps < triangles.size(); ++steps)
    {
      const std::int64_t a = triangles[t][exit], b = triangles[t][(exit + 1) % 3];
      const int next = index.across(t, exit);
      if (next == seed)
      {
        return true;
      }
      if (next < 0)
      {
        break;
      }
      prefetchAround(next);
      if (!accept(next))
      {
        break;
      }
      const auto& tri = triangles[next];
      above = plane.sides(points, tri, d);
      addCut<What>(section, points, tri, d, plane, crossed); // (entered across a crossed edge: it is cut)
      cut.push_back(cutTriangle(next, tri, above));
      // Leave by the other crossed edge than the one entered by, (a, b).
      const std::int64_t c = tri[crossed[0]], e = tri[(crossed[0] + 1) % 3];
      exit = (c == a && e == b) || (c == b && e == a) ? crossed[1] : crossed[0];
      t = next;
    }
  }
  return false;
}

/**
 * @brief Where each triangle of a cut (a loop, or pieces) is in it: an open-addressing table (a
 * cut holds a triangle at most once), filled when a walk first needs to know whether it is back
 * on the cut.
 */
class LoopPositions
{
public:
  void fill(const std::vector<CutTriangle>& loop)
  {
    size_t capacity = 16;
    while (capacity < 2 * loop.size())
    {
      capacity *= 2;
    }
    Mask = capacity - 1;
    Slots.assign(capacity, { -1, 0 });
    for (size_t j = 0; j < loop.size(); ++j)
    {
      size_t slot = hash(loop[j].triangle);
      while (Slots[slot].first >= 0)
      {
        slot = (slot + 1) & Mask;
      }
      Slots[slot] = { loop[j].triangle, j };
    }
  }
  /** The position of triangle t in the loop, or -1. */
  std::int64_t find(int t) const
  {
    for (size_t slot = hash(t);; slot = (slot + 1) & Mask)
    {
      if (Slots[slot].first == t)
      {
        return static_cast<std::int64_t>(Slots[slot].second);
      }
      if (Slots[slot].first < 0)
      {
        return -1;
      }
    }
  }

private:
  size_t hash(int t) const { return (static_cast<std::uint32_t>(t) * 2654435761u >> 7) & Mask; }
  std::vector<std::pair<int, size_t>> Slots;
  size_t Mask = 0;
};

/**
 * The loop a loop cut earlier (`loop`, in its order round) has moved to: the triangles whose
 * vertices all kept their side of the plane are cut as before, in the same order; where some
 * crossed, the moved cut is walked across the triangles' edges, each `accept`ed, until it is
 * back on the loop, going on round from there (`detours` counts these walks). False when the walk
 * does not come back within `Detour` triangles, or comes back against the loop's direction.
 * `summed` receives the triangles cut, in order (loopSection() sums them), and `others` the
 * loop's triangles that were not.
 */
template <class Accept>
bool followLoop(const SectionIndex& index, ArrayView<Vec3> points, ArrayView<Triangle> triangles,
  const std::vector<CutTriangle>& loop, const Plane& plane, Accept&& accept, size_t& detours,
  LoopPositions& positions, std::vector<CutTriangle>& summed, std::vector<CutTriangle>& others)
{
  constexpr size_t Detour = 64;
  const size_t n = loop.size();
  std::vector<char> kept(n);
  summed.clear();
  others.clear();
  double d[3];
  for (size_t i = 0; i < n; ++i)
  {
    const unsigned sides = plane.sides(points, loop[i].vertices, d);
    kept[i] = sides == loop[i].sides;
    if (!kept[i])
    {
      others.push_back(loop[i]);
      others.back().sides = static_cast<unsigned char>(sides);
    }
  }
  const size_t start = std::find(kept.begin(), kept.end(), 1) - kept.begin();
  if (start == n)
  {
    return false;
  }
  int crossed[2];
  bool positionsFilled = false;
  // Edge k of triangle t crossed (its ends on either side), by the sides recorded for it.
  auto crosses = [](unsigned sides, int k) { return ((sides >> k) & 1u) != ((sides >> ((k + 1) % 3)) & 1u); };
  for (size_t done = 0, i = start; done < n; i = start + done < n ? start + done : start + done - n)
  {
    if (kept[i])
    {
      summed.push_back(loop[i]);
      ++done;
      continue;
    }
    // Position i moved off: leave the last kept triangle by its edge toward it, then walk.
    if (!positionsFilled)
    {
      positions.fill(loop);
      positionsFilled = true;
    }
    const size_t previous = i == 0 ? n - 1 : i - 1;
    int t = loop[previous].triangle, exit = -1;
    for (int k = 0; k < 3 && exit < 0; ++k)
    {
      exit = crosses(loop[previous].sides, k) && index.across(t, k) == loop[i].triangle ? k : -1;
    }
    if (exit < 0)
    {
      return false;
    }
    size_t back = n; // the loop position the walk comes back to
    for (size_t steps = 0; steps < Detour && back == n; ++steps)
    {
      const std::int64_t a = triangles[t][exit], b = triangles[t][(exit + 1) % 3];
      const int next = index.across(t, exit);
      if (next < 0)
      {
        return false;
      }
      // Back on the loop ahead (up to the start, which closes it), at a triangle kept?
      const std::int64_t j = positions.find(next);
      if (j >= 0 && kept[j])
      {
        const size_t ahead = static_cast<size_t>(j) > i ? j - i : j + n - i;
        back = ahead < Detour && ahead <= n - done ? static_cast<size_t>(j) : n;
      }
      if (back != n)
      {
        // It must come in by the edge from its predecessor, not the one it leaves by at rest.
        const auto& tri = triangles[next];
        for (int k = 0; k < 3; ++k)
        {
          const bool entry = (tri[k] == a && tri[(k + 1) % 3] == b) || (tri[k] == b && tri[(k + 1) % 3] == a);
          if (entry && n > 2 && index.across(next, k) == loop[(back + 1) % n].triangle)
          {
            return false;
          }
        }
        break;
      }
      if (j < 0 && !accept(next)) // (the loop's own triangles were accepted when it was walked)
      {
        return false;
      }
      const unsigned sides = plane.sides(points, triangles[next], d);
      crossedEdges(d, crossed); // (entered across a crossed edge: it is cut)
      const auto& tri = triangles[next];
      summed.push_back(cutTriangle(next, tri, sides));
      const std::int64_t c = tri[crossed[0]], e = tri[(crossed[0] + 1) % 3];
      exit = (c == a && e == b) || (c == b && e == a) ? crossed[1] : crossed[0];
      t = next;
    }
    if (back == n)
    {
      return false;
    }
    done += back > i ? back - i : back + n - i; // the loop positions passed by
    ++detours;
  }
  return true;
}

/**
 * The section walked from the triangles of an earlier cut that the plane still cuts: each piece
 * of the cut through them (in the earlier cut's order), both ways until it closes or `accept`
 * refuses; a piece that closes from the first of them is the section (as a loop at rest was:
 * `closed` tells, and `walked` is that loop). False when the plane cuts none. `walked` receives
 * the triangles cut, in order, and `others` the earlier ones that were not; `positions` is scratch.
 */
template <class Accept>
bool walkFromEarlier(const SectionIndex& index, ArrayView<Vec3> points, ArrayView<Triangle> triangles,
  const std::vector<CutTriangle>& earlier, const Plane& plane, Accept&& accept, PlaneSection& section,
  std::vector<CutTriangle>& walked, std::vector<CutTriangle>& others, LoopPositions& positions, bool& closed)
{
  section = PlaneSection();
  walked.clear();
  others.clear();
  positions.fill(earlier);
  std::vector<char> done(earlier.size(), 0); // on a piece walked already
  closed = false;
  double d[3];
  for (size_t i = 0; i < earlier.size(); ++i)
  {
    if (done[i])
    {
      continue;
    }
    const CutTriangle& seed = earlier[i];
    const unsigned sides = plane.sides(points, seed.vertices, d);
    if (closed || sides == 0 || sides == 7)
    {
      others.push_back(seed);
      others.back().sides = static_cast<unsigned char>(sides);
      continue;
    }
    const size_t from = walked.size();
    closed = walkCut<Measure::AreaAndNearest>(index, points, triangles, seed.triangle, plane, accept, section, walked) &&
      from == 0;
    for (size_t j = from; j < walked.size(); ++j)
    {
      if (const std::int64_t k = positions.find(walked[j].triangle); k >= 0)
      {
        done[k] = 1;
      }
    }
  }
  return !walked.empty();
}

/**
 * The section of a closed loop of cut triangles summed in one order whatever way it was found
 * (followed from any earlier loop, walked from any seed, either way round), so the same bits: the
 * loop is turned to start at its lowest triangle id and go on toward the lower of that one's
 * neighbours.
 */
PlaneSection loopSection(ArrayView<Vec3> points, std::vector<CutTriangle>& loop, const Plane& plane)
{
  const auto byTriangle = [](const CutTriangle& a, const CutTriangle& b) { return a.triangle < b.triangle; };
  std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end(), byTriangle), loop.end());
  if (loop.size() > 2 && loop.back().triangle < loop[1].triangle)
  {
    std::reverse(loop.begin() + 1, loop.end());
  }
  PlaneSection section;
  sameCut(points, loop, plane, section);
  return section;
}

/**
 * The section loop around a tree place, walked from the first cut triangle of the branch whose
 * span begins nearest the place (within the seed margins in turn) over the triangles spanning
 * the place within the wide margin; `loop` receives its triangles. False when there is none, or
 * its cut does not close around the place (`seeded`, when given, tells which).
 */
bool walkedSection(const VesselTree& tree, const SectionIndex& index, ArrayView<Vec3> points,
  ArrayView<Triangle> triangles, int branch, double s, const Plane& plane, PlaneSection& section,
  std::vector<CutTriangle>& loop, bool* seeded = nullptr)
{
  const double r = tree.radius(branch, s);
  auto inSpan = [&](int t) { return index.spans(t, branch, s, WideSectionMargin * r); };
  auto accept = [&](int t) { return plane.cuts(points, triangles[t]) && inSpan(t); };
  double searched = -1.0;
  for (const double margin : SeedMargins)
  {
    const int seed = index.findTriangle(branch, s, margin * r, accept, searched);
    searched = margin * r;
    if (seed >= 0)
    {
      if (seeded)
      {
        *seeded = true;
      }
      section = PlaneSection();
      loop.clear();
      return walkCut<Measure::WithClosure>(index, points, triangles, seed, plane, inSpan, section, loop) && section.closed() &&
        section.surroundsCenter();
    }
  }
  return false;
}

/**
 * The section at a tree place: its walked loop when `whole` (the surface is not split into
 * pieces, whose loops would end at the piece's border) and it closes around the place, else from
 * every triangle spanning it. `place` receives the plane, the margin of those triangles and the
 * triangles cut (in the loop's order).
 */
PlaneSection sectionAt(const VesselTree& tree, const SectionIndex& index, ArrayView<Vec3> points,
  ArrayView<Triangle> triangles, int branch, double s, bool whole, SectionPlace& place)
{
  const double r = tree.radius(branch, s);
  place.center = tree.position(branch, s);
  place.normal = tree.tangent(branch, s);
  const Plane plane(place.center, place.normal);
  PlaneSection section;
  place.margin = WideSectionMargin * r;
  bool seeded = false;
  place.loop = whole && walkedSection(tree, index, points, triangles, branch, s, plane, section, place.cut, &seeded);
  if (!place.loop)
  {
    std::vector<int> spanning;
    // (no seed found: the plane cuts none of the triangles the seed search went through)
    const double searched = whole && !seeded ? std::end(SeedMargins)[-1] * r : -1.0;
    auto cutSpanning = [&](double margin) {
      place.margin = margin * r;
      index.triangles(branch, s, place.margin, spanning, searched);
      place.cut.clear();
      section = planeSection<Measure::WithClosure>(points, triangles, spanning, plane, &place.cut);
      return section.closed();
    };
    // (a loop walked that left the branch or the span would leave a narrower span too)
    const bool narrowCloses = whole && !seeded &&
      std::any_of(std::begin(NarrowSectionMargins), std::end(NarrowSectionMargins), cutSpanning);
    if (!narrowCloses)
    {
      cutSpanning(WideSectionMargin);
    }
  }
  return section;
}
}

namespace
{
const SurfaceMesh& checkSectionLimits(const SurfaceMesh& mesh)
{
  if (mesh.points.size() >= (size_t(1) << 32) || mesh.triangles.size() >= (size_t(1) << 32) / 3)
  {
    std::ostringstream msg;
    msg << "the surface has too many points or triangles to measure its sections (" << mesh.points.size()
        << " points, " << mesh.triangles.size() << " triangles; fewer than 2^32 and 2^32 / 3)";
    throw InputError(msg.str());
  }
  return mesh;
}
}

SectionIndex::SectionIndex(const VesselTree& tree, const SurfaceBinding& binding, const SurfaceMesh& mesh)
  : Binding(binding)
  , Mesh(checkSectionLimits(mesh))
  , Walls(tree.branches().size())
  , Branches(tree.branches().size())
  , Sorted(new std::once_flag[tree.branches().size()])
  , Neighbours(triangleNeighbours(mesh.triangles, mesh.points.size()))
{
  // Each branch's wall triangles with their spans on it (caps are not sections), in one pass.
  const auto& vertices = binding.vertices();
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    const auto& tri = mesh.triangles[t];
    const VertexBinding* v[3] = { &vertices[tri[0]], &vertices[tri[1]], &vertices[tri[2]] };
    if (v[0]->branch == v[1]->branch && v[1]->branch == v[2]->branch)
    {
      if (v[0]->branch >= 0 && (v[0]->cap < 0 || v[1]->cap < 0 || v[2]->cap < 0))
      {
        // The usual case: all three on one branch.
        Walls[v[0]->branch].push_back({ static_cast<int>(t), std::min({ v[0]->s, v[1]->s, v[2]->s }),
          std::max({ v[0]->s, v[1]->s, v[2]->s }) });
      }
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      if (v[k]->cap < 0 && v[k]->branch >= 0 && !(k > 0 && v[0]->branch == v[k]->branch) &&
        !(k > 1 && v[1]->branch == v[k]->branch))
      {
        Wall wall{ static_cast<int>(t), 0.0, 0.0 };
        span(wall.triangle, v[k]->branch, wall.begin, wall.end);
        Walls[v[k]->branch].push_back(wall);
      }
    }
  }
  // Buckets of about four triangles each, sized by the branches' share of the tree's length.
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
    branch.count = std::max<size_t>(1, static_cast<size_t>(share * static_cast<double>(mesh.triangles.size()) / 4.0));
    branch.inverseBucketWidth = length > 0.0 ? static_cast<double>(branch.count) / length : 1.0;
  }
}

const SectionIndex::BranchBuckets& SectionIndex::buckets(int b) const
{
  std::call_once(Sorted[b], [&] {
    // A counting sort of the branch's wall triangles by the bucket of their span's begin (in
    // index order within a bucket); the unsorted list is then let go.
    auto& branch = Branches[b];
    auto& walls = Walls[b];
    branch.bucketStart.assign(branch.count + 1, 0);
    for (const auto& wall : walls)
    {
      branch.widest = std::max(branch.widest, wall.end - wall.begin);
      ++branch.bucketStart[bucket(branch, wall.begin) + 1];
    }
    std::partial_sum(branch.bucketStart.begin(), branch.bucketStart.end(), branch.bucketStart.begin());
    std::vector<size_t> next(branch.bucketStart.begin(), branch.bucketStart.end() - 1);
    branch.triangles.resize(walls.size());
    branch.begins.resize(walls.size());
    branch.ends.resize(walls.size());
    for (const auto& wall : walls)
    {
      const size_t k = next[bucket(branch, wall.begin)]++;
      branch.triangles[k] = wall.triangle;
      branch.begins[k] = wall.begin;
      branch.ends[k] = wall.end;
    }
    std::vector<Wall>().swap(walls);
  });
  return Branches[b];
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

void SectionIndex::triangles(int b, double s, double margin, std::vector<int>& out, double searched) const
{
  out.clear();
  const auto& branch = buckets(b);
  const double lo = s - branch.widest - margin, hi = s + margin;
  const size_t first = branch.bucketStart[bucket(branch, lo)], last = branch.bucketStart[bucket(branch, hi) + 1];
  const size_t skipFrom = searched >= 0.0 ? branch.bucketStart[bucket(branch, s - searched)] : last;
  const size_t skipTo = searched >= 0.0 ? branch.bucketStart[bucket(branch, s + searched) + 1] : last;
  auto add = [&](size_t from, size_t to) {
    for (size_t k = from; k < to; ++k)
    {
      if (branch.begins[k] >= lo && branch.begins[k] <= hi && branch.ends[k] >= s - margin)
      {
        out.push_back(branch.triangles[k]);
      }
    }
  };
  add(first, std::max(first, std::min(skipFrom, last)));
  add(std::max(first, std::min(skipTo, last)), last);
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
  , First(Where.size())
{
  // Paths that share their first points (VMTK's, from one inlet) put places at the same spot.
  std::map<std::pair<int, double>, size_t> seen;
  for (size_t k = 0; k < Where.size(); ++k)
  {
    First[k] = seen.try_emplace({ Where[k].branch, Where[k].s }, k).first->second;
  }
}

namespace
{
/**
 * Whether a rest section of this (signed: negative where the surface faces inward) area and
 * nearest wall distance is one a change can be measured against.
 */
bool restMeasured(double area, double nearest)
{
  return area != 0.0 && std::isfinite(area) && std::isfinite(nearest) && nearest > 0.0;
}
}

std::vector<SectionChange> SectionMonitor::changes(ArrayView<Vec3> after, ArrayView<char> moved, const Pieces& pieces)
{
  // Only sections near moved vertices can change: the arc-length range of moved vertices per branch.
  const auto& vertices = Binding.vertices();
  const size_t branches = Tree.branches().size();
  if (MovedFirst.size() != branches || !std::equal(moved.begin(), moved.end(), LastMoved.begin(), LastMoved.end()))
  {
    MovedFirst.assign(branches, Infinity), MovedLast.assign(branches, -Infinity);
    std::mutex merging;
    parallelFor(vertices.size(), [&](size_t begin, size_t end) {
      std::vector<double> first(branches, Infinity), last(branches, -Infinity);
      for (size_t i = begin; i < end; ++i)
      {
        if (vertices[i].branch >= 0 && moved[i])
        {
          first[vertices[i].branch] = std::min(first[vertices[i].branch], vertices[i].s);
          last[vertices[i].branch] = std::max(last[vertices[i].branch], vertices[i].s);
        }
      }
      const std::lock_guard<std::mutex> lock(merging);
      for (size_t b = 0; b < branches; ++b)
      {
        MovedFirst[b] = std::min(MovedFirst[b], first[b]);
        MovedLast[b] = std::max(MovedLast[b], last[b]);
      }
    });
    LastMoved.assign(moved.begin(), moved.end());
  }
  std::vector<double> movedFirst = MovedFirst, movedLast = MovedLast;
  pieces.min(movedFirst);
  pieces.max(movedLast);
  // A piece's share of a section never closes up: split surfaces always take the wide span,
  // so that every piece cuts the triangles the whole surface would.
  const bool whole = !pieces.split();
  // Section areas add up over the triangles cut, so over the pieces; nearest walls are minima.
  std::vector<double> oldArea(Where.size(), 0.0), newArea(Where.size(), 0.0);
  std::vector<double> oldNearest(Where.size(), Infinity), newNearest(Where.size(), Infinity);
  const size_t budget = 4 * Mesh.triangles.size();
  Unmoved = 0, Followed = 0, FollowedLast = 0, Detours = 0, Walked = 0, Spanning = 0, Repeated = 0;
  // The places near moved wall, listed first so that the threads share them (they lie together).
  std::vector<size_t> near;
  for (size_t k = 0; k < Where.size(); ++k)
  {
    const auto& loc = Where[k];
    const double r = loc.branch < 0 ? 0.0 : Tree.radius(loc.branch, loc.s);
    if (First[k] == k && loc.branch >= 0 && loc.s + 2.0 * r >= movedFirst[loc.branch] &&
      loc.s - 2.0 * r <= movedLast[loc.branch])
    {
      near.push_back(k);
    }
  }
  parallelFor(near.size(), [&](size_t first, size_t last) {
    std::vector<CutTriangle> walked, previous;
    std::vector<int> spanning;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> vertexTable;
    std::vector<double> distances;
    LoopPositions positions;
    for (size_t n = first; n < last; ++n)
    {
      const size_t k = near[n];
      const auto& loc = Where[k];
      const double r = Tree.radius(loc.branch, loc.s);
      SectionPlace& place = Places[k];
      if (!Measured[k])
      {
        Rest[k] = sectionAt(Tree, Index, Mesh.points, Mesh.triangles, loc.branch, loc.s, whole, place);
        Measured[k] = 1;
        if (Kept += place.cut.size(); Kept > budget)
        {
          Kept -= place.cut.size();
          std::vector<CutTriangle>().swap(place.cut);
        }
        place.cut.shrink_to_fit();
      }
      if (whole && !restMeasured(Rest[k].area, Rest[k].nearest))
      {
        continue; // no section here at rest (say, a centerline point beyond the surface): nothing to compare
      }
      oldArea[k] = Rest[k].area, oldNearest[k] = Rest[k].nearest;
      if (!place.cut.empty() && std::none_of(place.cut.begin(), place.cut.end(), [&](const CutTriangle& c) {
            return moved[c.vertices[0]] || moved[c.vertices[1]] || moved[c.vertices[2]];
          }))
      {
        // The same triangles at the same places: the rest section, to the bit.
        ++Unmoved;
        newArea[k] = Rest[k].area, newNearest[k] = Rest[k].nearest;
        continue;
      }
      const Plane plane(place.center, place.normal);
      // Usually no vertex of the rest cut crosses the plane: the same triangles are cut. Else, on a
      // whole surface, the cut moved along the wall: walk it from the rest cut's triangles still
      // cut, or (moved off them all) walk a loop as at rest. Else (split surfaces, or no loop
      // around the place at rest either): every triangle spanning the place.
      PlaneSection now;
      auto inSpan = [&](int t) { return Index.spans(t, loc.branch, loc.s, WideSectionMargin * r); };
      size_t detours = 0;
      auto& summed = place.lastSummed;
      auto& others = place.lastOthers;
      // (The first repeat of a follow or walk checks its triangles' sides, stopping at the first
      // that crossed; those repeated once are kept by their vertices and checked one by one.)
      const bool shared = !place.lastShared.vertices.empty();
      // (The summed triangles first: where the cut moved, one of them has crossed.)
      const bool repeated = shared ? repeatedSection(after, place, plane, now, distances)
                                   : sameCut(after, summed, plane, now) &&
          std::all_of(others.begin(), others.end(), [&](const CutTriangle& c) {
            double d[3];
            return plane.sides(after, c.vertices, d) == c.sides;
          });
      // A loop round the place, once found, is followed from the last one (a small change of a
      // morph moves it little) and summed in its own order (the same bits however it was found).
      bool loop = false, closed = false;
      auto followLast = [&] {
        previous.swap(summed);
        return followLoop(Index, after, Mesh.triangles, previous, plane, inSpan, detours, positions, summed, others);
      };
      if (repeated)
      {
        ++Repeated;
        loop = place.lastLoop;
        if (!shared)
        {
          rememberRepeat(place, vertexTable);
        }
      }
      else if (!place.loop && sameCut(after, place.cut, plane, now))
      {
        ++Followed;
        summed.clear(); // (the rest cut again: as quick to check)
      }
      else if (place.lastLoop && followLast())
      {
        ++FollowedLast;
        Detours += detours;
        loop = true;
      }
      else if (place.loop &&
        followLoop(Index, after, Mesh.triangles, place.cut, plane, inSpan, detours, positions, summed, others))
      {
        ++Followed;
        Detours += detours;
        loop = true;
      }
      else if (whole && walkFromEarlier(Index, after, Mesh.triangles, place.cut, plane, inSpan, now, walked, others, positions, closed))
      {
        ++Walked;
        loop = closed && place.loop;
        if (place.loop && !closed)
        {
          // The failed follow's triangles decided too that the section is walked.
          others.insert(others.end(), summed.begin(), summed.end());
        }
        summed.swap(walked);
      }
      else if (whole && place.loop && walkedSection(Tree, Index, after, Mesh.triangles, loc.branch, loc.s, plane, now, walked))
      {
        ++Walked;
        loop = true;
        summed.swap(walked);
      }
      else
      {
        ++Spanning;
        summed.clear();
        if (!place.spanning.corners.empty())
        {
          now = sharedCornersSection(after, place.spanning, plane, distances);
        }
        else
        {
          // Kept by their shared vertices within the budget (sharing them is worth it from the
          // next update on), else cut as listed.
          Index.triangles(loc.branch, loc.s, place.margin, spanning);
          if (Kept += spanning.size(); Kept > budget)
          {
            Kept -= spanning.size();
            now = planeSection<Measure::AreaAndNearest>(after, Mesh.triangles, spanning, plane);
          }
          else
          {
            shareCorners(spanning.size(), [&](size_t j) { return Mesh.triangles[spanning[j]]; }, place.spanning, vertexTable);
            place.spanning.vertices.shrink_to_fit();
            now = sharedCornersSection(after, place.spanning, plane, distances);
          }
        }
      }
      if (loop && !repeated)
      {
        others.clear(); // (the next follow starts from this loop: nothing else decides it)
        now = loopSection(after, summed, plane);
      }
      place.lastLoop = loop;
      if (!repeated && shared)
      {
        // The last follow or walk is another now (or none): kept by its vertices again once repeated.
        place.lastShared = SharedCorners();
        place.lastSides.clear();
      }
      newArea[k] = now.area, newNearest[k] = now.nearest;
    }
  });
  pieces.sum(oldArea);
  pieces.sum(newArea);
  pieces.min(oldNearest);
  pieces.min(newNearest);
  std::vector<SectionChange> changes(Where.size());
  for (size_t k = 0; k < Where.size(); ++k)
  {
    if (First[k] != k)
    {
      changes[k] = changes[First[k]]; // (measured at the first place there, earlier in the list)
    }
    else if (restMeasured(oldArea[k], oldNearest[k]) && newArea[k] / oldArea[k] > 0.0)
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
