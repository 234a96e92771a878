#include "TetMesher.h"

// Debian's libtet is built as a library: TETLIBRARY makes TetGen throw its error code
// instead of calling exit().
#define TETLIBRARY
#include <tetgen.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

namespace vesselmorph
{
namespace meshing
{
namespace
{
std::string tetgenErrorText(int code)
{
  switch (code)
  {
    case 1:
      return "out of memory";
    case 2:
      return "internal error";
    case 3:
      return "the surface intersects itself";
    case 4:
      return "a very small input feature size (closer than TetGen's tolerance)";
    case 5:
      return "two very close input facets";
    case 10:
      return "invalid input";
    default:
      return "error code " + std::to_string(code);
  }
}

double orientation(const Point& a, const Point& b, const Point& c, const Point& d)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { d[0] - a[0], d[1] - a[1], d[2] - a[2] };
  return (u[1] * v[2] - u[2] * v[1]) * w[0] + (u[2] * v[0] - u[0] * v[2]) * w[1] +
    (u[0] * v[1] - u[1] * v[0]) * w[2];
}

std::array<std::int64_t, 3> sortedFace(std::int64_t a, std::int64_t b, std::int64_t c)
{
  std::array<std::int64_t, 3> f = { a, b, c };
  std::sort(f.begin(), f.end());
  return f;
}
}

double regularTetrahedronVolume(double edge)
{
  return edge * edge * edge / (6.0 * std::sqrt(2.0));
}

TetMesh tetrahedralize(const TriangleSoup& surface, const TetMeshOptions& options)
{
  if (surface.points.empty() || surface.triangles.empty())
  {
    throw MeshingError("the surface is empty");
  }
  if (!surface.faceIds.empty() && surface.faceIds.size() != surface.triangles.size())
  {
    throw MeshingError("faceIds must have one entry per triangle");
  }
  if (!(options.maximumVolume >= 0.0) || !std::isfinite(options.maximumVolume))
  {
    throw MeshingError("the maximum tetrahedron volume must be finite and >= 0");
  }
  if (!(options.radiusEdgeRatio == 0.0 || options.radiusEdgeRatio >= 1.0) || !std::isfinite(options.radiusEdgeRatio))
  {
    throw MeshingError("the radius-edge ratio must be 0 (no refinement) or >= 1 (TetGen does not terminate below)");
  }
  const auto npts = static_cast<std::int64_t>(surface.points.size());
  if (npts > std::numeric_limits<int>::max() / 2)
  {
    throw MeshingError("too many points for TetGen");
  }

  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(npts);
  in.pointlist = new REAL[3 * npts];
  for (std::int64_t i = 0; i < npts; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      in.pointlist[3 * i + k] = surface.points[i][k];
    }
  }
  const auto ntri = surface.triangles.size();
  in.numberoffacets = static_cast<int>(ntri);
  in.facetlist = new tetgenio::facet[ntri];
  for (std::size_t t = 0; t < ntri; ++t)
  {
    tetgenio::facet& f = in.facetlist[t];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k)
    {
      const auto id = surface.triangles[t][k];
      if (id < 0 || id >= npts)
      {
        throw MeshingError("triangle " + std::to_string(t) + " refers to a point that does not exist");
      }
      f.polygonlist[0].vertexlist[k] = static_cast<int>(id);
    }
  }

  std::ostringstream sw;
  sw.precision(17);
  sw << "pzQY";
  if (options.radiusEdgeRatio > 0.0)
  {
    sw << "q" << options.radiusEdgeRatio;
  }
  if (options.maximumVolume > 0.0)
  {
    sw << "a" << options.maximumVolume;
  }
  TetMesh mesh;
  mesh.switches = sw.str();
  std::vector<char> switches(mesh.switches.begin(), mesh.switches.end());
  switches.push_back('\0');
  try
  {
    ::tetrahedralize(switches.data(), &in, &out);
  }
  catch (int code)
  {
    throw MeshingError("TetGen failed: " + tetgenErrorText(code));
  }

  if (out.numberofpoints < npts || out.numberoftetrahedra <= 0 || out.numberofcorners != 4)
  {
    throw MeshingError("TetGen returned no tetrahedra");
  }
  mesh.points.resize(out.numberofpoints);
  for (int i = 0; i < out.numberofpoints; ++i)
  {
    mesh.points[i] = { out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2] };
  }
  for (std::int64_t i = 0; i < npts; ++i)
  {
    if (mesh.points[i] != surface.points[i])
    {
      throw MeshingError("TetGen moved or reordered the surface points (merged duplicate points?)");
    }
  }
  std::map<std::array<std::int64_t, 3>, std::int64_t> faceTet; // boundary face -> its tetrahedron
  for (std::size_t t = 0; t < ntri; ++t)
  {
    const auto& tri = surface.triangles[t];
    faceTet[sortedFace(tri[0], tri[1], tri[2])] = -1;
  }
  mesh.tetrahedra.resize(out.numberoftetrahedra);
  for (int e = 0; e < out.numberoftetrahedra; ++e)
  {
    Tetrahedron tet;
    for (int k = 0; k < 4; ++k)
    {
      tet[k] = out.tetrahedronlist[4 * e + k];
    }
    if (orientation(mesh.points[tet[0]], mesh.points[tet[1]], mesh.points[tet[2]], mesh.points[tet[3]]) < 0.0)
    {
      std::swap(tet[2], tet[3]);
    }
    mesh.tetrahedra[e] = tet;
    static const int faces[4][3] = { { 0, 1, 2 }, { 0, 1, 3 }, { 0, 2, 3 }, { 1, 2, 3 } };
    for (const auto& f : faces)
    {
      auto it = faceTet.find(sortedFace(tet[f[0]], tet[f[1]], tet[f[2]]));
      if (it != faceTet.end())
      {
        it->second = e;
      }
    }
  }
  // With Y the boundary is the input triangulation: every input triangle bounds one tetrahedron.
  mesh.boundaryFaces = surface.triangles;
  mesh.boundaryFaceIds.resize(ntri);
  mesh.boundaryTetrahedron.resize(ntri);
  for (std::size_t t = 0; t < ntri; ++t)
  {
    const auto& tri = surface.triangles[t];
    const auto tet = faceTet[sortedFace(tri[0], tri[1], tri[2])];
    if (tet < 0)
    {
      throw MeshingError("input triangle " + std::to_string(t) + " is not a face of the tetrahedral mesh");
    }
    mesh.boundaryTetrahedron[t] = tet;
    mesh.boundaryFaceIds[t] = surface.faceIds.empty() ? 0 : surface.faceIds[t];
  }
  return mesh;
}
}
}
