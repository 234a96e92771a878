#include "IdealizedVessel.h"

#include "Frames.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vesselmorph
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

double capsuleDistance(const Vec3& p, const Vec3& a, const Vec3& b, double r)
{
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm() - r;
}

/** Polynomial smooth minimum (blend width k): a smooth, realistic junction. */
double smoothMin(double a, double b, double k)
{
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}

struct BifurcationGeometry
{
  Vec3 junction;
  Vec3 left, right; // unit daughter directions
  double daughterRadius;
};

BifurcationGeometry geometry(const VesselParameters& p)
{
  const double half = 0.5 * p.bifurcationAngle * Pi / 180.0;
  return { Vec3(0, 0, p.length), Vec3(std::sin(half), 0, std::cos(half)),
    Vec3(-std::sin(half), 0, std::cos(half)), p.radius * p.daughterRadiusRatio };
}

void addPoint(IdealizedCenterline& c, const Vec3& x, double r, int branch, std::array<int, 2> paths)
{
  c.points.push_back(x);
  c.radius.push_back(r);
  c.branchId.push_back(branch);
  c.bifurcationId.push_back(-1);
  c.path.push_back(0.0);
  c.centerlineId.push_back(paths);
}
}

void validate(const VesselParameters& p)
{
  std::ostringstream msg;
  if (!(p.radius > 0.0))
  {
    msg << "Radius must be positive (got " << p.radius << ")";
  }
  else if (!(p.length > 2.0 * p.radius))
  {
    msg << "Length must exceed twice the radius (got " << p.length << " for radius " << p.radius << ")";
  }
  else if (p.resolution < 8 || p.resolution > 1024)
  {
    msg << "Resolution must be between 8 and 1024 points around (got " << p.resolution << ")";
  }
  else if (p.shape == VesselShape::Curved && !(std::abs(p.bendAngle) <= 180.0))
  {
    msg << "BendAngle must be within [-180, 180] degrees (got " << p.bendAngle << ")";
  }
  else if (p.shape == VesselShape::Curved && std::abs(p.bendAngle) > 0 &&
    p.length / (std::abs(p.bendAngle) * Pi / 180.0) < 1.5 * p.radius)
  {
    msg << "BendAngle " << p.bendAngle << " bends tighter than 1.5 radii: increase Length or reduce BendAngle";
  }
  else if (p.shape == VesselShape::Bifurcation &&
    !(p.bifurcationAngle >= 10.0 && p.bifurcationAngle <= 150.0))
  {
    msg << "BifurcationAngle must be between 10 and 150 degrees (got " << p.bifurcationAngle << ")";
  }
  else if (p.shape == VesselShape::Bifurcation &&
    !(p.daughterRadiusRatio > 0.2 && p.daughterRadiusRatio <= 1.0))
  {
    msg << "DaughterRadiusRatio must be in (0.2, 1] (got " << p.daughterRadiusRatio << ")";
  }
  else if (p.shape == VesselShape::Bifurcation && !(p.daughterLength > 3.0 * p.radius))
  {
    msg << "DaughterLength must exceed three trunk radii (got " << p.daughterLength << ")";
  }
  if (!msg.str().empty())
  {
    throw InputError(msg.str());
  }
}

double bifurcationDistance(const VesselParameters& p, const Vec3& x)
{
  const auto g = geometry(p);
  const double extra = p.radius; // tubes run past the end planes, which cut them flat
  const double trunk = capsuleDistance(x, Vec3(0, 0, -extra), g.junction, p.radius);
  const double left =
    capsuleDistance(x, g.junction, g.junction + (p.daughterLength + extra) * g.left, g.daughterRadius);
  const double right =
    capsuleDistance(x, g.junction, g.junction + (p.daughterLength + extra) * g.right, g.daughterRadius);
  const double k = 0.4 * g.daughterRadius;
  return smoothMin(smoothMin(trunk, left, k), right, k);
}

std::vector<EndPlane> bifurcationEnds(const VesselParameters& p)
{
  const auto g = geometry(p);
  return { { Vec3::Zero(), -Vec3::UnitZ() }, { g.junction + p.daughterLength * g.left, g.left },
    { g.junction + p.daughterLength * g.right, g.right } };
}

IdealizedCenterline idealizedCenterline(const VesselParameters& p)
{
  validate(p);
  IdealizedCenterline c;
  const double ringSpacing = 2.0 * Pi * p.radius / p.resolution;
  if (p.shape != VesselShape::Bifurcation)
  {
    const int n = std::max(2, static_cast<int>(std::ceil(p.length / ringSpacing))) + 1;
    const double theta = p.shape == VesselShape::Curved ? p.bendAngle * Pi / 180.0 : 0.0;
    for (int i = 0; i < n; ++i)
    {
      const double s = p.length * i / (n - 1);
      Vec3 x(0, 0, s);
      if (std::abs(theta) > 1e-12)
      {
        const double bend = p.length / theta; // signed radius of curvature, bending toward +x
        x = Vec3(bend * (1.0 - std::cos(s / bend)), 0, bend * std::sin(s / bend));
      }
      addPoint(c, x, p.radius, 0, { 1, 0 });
      c.path.back() = s;
      if (i > 0)
      {
        c.lines.push_back({ i - 1, i });
      }
    }
    return c;
  }

  const auto g = geometry(p);
  const double spacing = 0.25 * g.daughterRadius;
  auto lumenRadius = [&](const Vec3& x) { return -bifurcationDistance(p, x); };
  const int trunkPoints = std::max(2, static_cast<int>(std::ceil(p.length / spacing)));
  for (int i = 0; i <= trunkPoints; ++i)
  {
    const Vec3 x = g.junction * (static_cast<double>(i) / trunkPoints);
    addPoint(c, x, lumenRadius(x), 0, { 1, 1 });
    if (i > 0)
    {
      c.lines.push_back({ i - 1, i });
    }
  }
  const std::int64_t junction = trunkPoints;
  const int daughterPoints = std::max(2, static_cast<int>(std::ceil(p.daughterLength / spacing)));
  const Vec3 directions[2] = { g.left, g.right };
  for (int d = 0; d < 2; ++d)
  {
    std::int64_t previous = junction;
    for (int i = 1; i <= daughterPoints; ++i)
    {
      const Vec3 x = g.junction + directions[d] * (p.daughterLength * i / daughterPoints);
      addPoint(c, x, lumenRadius(x), 1 + d, { d == 0 ? 1 : 0, d == 1 ? 1 : 0 });
      const auto id = static_cast<std::int64_t>(c.points.size()) - 1;
      c.lines.push_back({ previous, id });
      previous = id;
    }
  }
  // The junction region: points within one trunk radius of the bifurcation point.
  for (size_t i = 0; i < c.points.size(); ++i)
  {
    if ((c.points[i] - g.junction).norm() < p.radius)
    {
      c.branchId[i] = -1;
      c.bifurcationId[i] = 0;
    }
  }
  // Path: arc length restarting at the first point of every region, along each line.
  for (const auto& line : c.lines)
  {
    const double step = (c.points[line[1]] - c.points[line[0]]).norm();
    const bool sameRegion = c.branchId[line[0]] == c.branchId[line[1]];
    c.path[line[1]] = sameRegion ? c.path[line[0]] + step : 0.0;
  }
  return c;
}

SurfaceMesh sweptTube(const IdealizedCenterline& c, int resolution)
{
  const size_t n = c.points.size();
  std::vector<Vec3> tangents(n);
  for (size_t i = 0; i < n; ++i)
  {
    const Vec3 a = c.points[i == 0 ? 0 : i - 1], b = c.points[i + 1 == n ? n - 1 : i + 1];
    tangents[i] = (b - a).normalized();
  }
  SurfaceMesh mesh;
  const int m = resolution;
  Vec3 normal = perpendicular(tangents[0]);
  for (size_t i = 0; i < n; ++i)
  {
    if (i > 0)
    {
      normal = transportNormal(c.points[i - 1], tangents[i - 1], normal, c.points[i], tangents[i]);
    }
    const Vec3 binormal = tangents[i].cross(normal);
    for (int j = 0; j < m; ++j)
    {
      const double a = 2.0 * Pi * j / m;
      mesh.points.push_back(c.points[i] + c.radius[i] * (std::cos(a) * normal + std::sin(a) * binormal));
    }
  }
  auto ring = [m](size_t i, int j) { return static_cast<std::uint32_t>(i * m + (j % m)); };
  for (size_t i = 0; i + 1 < n; ++i)
  {
    for (int j = 0; j < m; ++j)
    {
      mesh.triangles.push_back({ ring(i, j), ring(i, j + 1), ring(i + 1, j) });
      mesh.triangles.push_back({ ring(i, j + 1), ring(i + 1, j + 1), ring(i + 1, j) });
      mesh.faceIds.append(2, 1);
    }
  }
  // Caps: concentric rings down to a centre point, so cap triangles stay well shaped.
  const int rings = std::max(1, m / 8);
  for (int end = 0; end < 2; ++end)
  {
    const size_t i = end == 0 ? 0 : n - 1;
    const int faceId = 2 + end;
    std::vector<std::uint32_t> outer(m);
    for (int j = 0; j < m; ++j)
    {
      outer[j] = ring(i, j);
    }
    auto addTriangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t d) {
      // Outlet caps face +t with (centre side first) counter-clockwise order; the inlet is mirrored.
      if (end == 0)
      {
        mesh.triangles.push_back({ a, d, b });
      }
      else
      {
        mesh.triangles.push_back({ a, b, d });
      }
      mesh.faceIds.push_back(faceId);
    };
    for (int k = rings - 1; k >= 1; --k)
    {
      std::vector<std::uint32_t> inner(m);
      for (int j = 0; j < m; ++j)
      {
        inner[j] = static_cast<std::uint32_t>(mesh.points.size());
        mesh.points.push_back(c.points[i] + (static_cast<double>(k) / rings) * (mesh.points[outer[j]] - c.points[i]));
      }
      for (int j = 0; j < m; ++j)
      {
        addTriangle(inner[j], outer[j], outer[(j + 1) % m]);
        addTriangle(inner[j], outer[(j + 1) % m], inner[(j + 1) % m]);
      }
      outer = inner;
    }
    const auto centre = static_cast<std::uint32_t>(mesh.points.size());
    mesh.points.push_back(c.points[i]);
    for (int j = 0; j < m; ++j)
    {
      addTriangle(centre, outer[j], outer[(j + 1) % m]);
    }
  }
  return mesh;
}
}
