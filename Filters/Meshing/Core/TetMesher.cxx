#include "TetMesher.h"

// Debian's libtet is built as a library: TETLIBRARY makes TetGen throw its error code
// instead of calling exit().
#define TETLIBRARY
#include <tetgen.h>

#if defined(__unix__) || defined(__APPLE__)
#define VESSELMORPH_TETGEN_IN_CHILD 1
#include <cerrno>
#include <sys/wait.h>
#include <unistd.h>
#else
#define VESSELMORPH_TETGEN_IN_CHILD 0
#endif

#include <algorithm>
#include <cmath>
#include <cstring>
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

/** TetGen's output that the mesh is built from. */
struct RawTetGenOutput
{
  std::vector<double> points;  // 3 per point
  std::vector<int> tetrahedra; // 4 per tetrahedron
};

RawTetGenOutput runInProcess(char* switches, tetgenio& in)
{
  tetgenio out;
  try
  {
    ::tetrahedralize(switches, &in, &out);
  }
  catch (int code)
  {
    throw MeshingError("TetGen failed: " + tetgenErrorText(code));
  }
  if (out.numberofcorners != 4)
  {
    throw MeshingError("TetGen returned non-linear tetrahedra");
  }
  RawTetGenOutput raw;
  raw.points.assign(out.pointlist, out.pointlist + 3 * out.numberofpoints);
  raw.tetrahedra.assign(out.tetrahedronlist, out.tetrahedronlist + 4 * out.numberoftetrahedra);
  return raw;
}

#if VESSELMORPH_TETGEN_IN_CHILD
bool writeAll(int fd, const void* data, std::size_t size)
{
  const char* p = static_cast<const char*>(data);
  while (size > 0)
  {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    if (n <= 0)
    {
      return false;
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

/**
 * TetGen 1.5.0 frees its mesh twice when it stops on an error (terminatetetgen() frees it, then
 * the tetgenmesh destructor runs again while the exception unwinds), which kills the process.
 * Run it in a child process so that a failure is an error message, not a crashed ParaView.
 */
RawTetGenOutput runInChild(char* switches, tetgenio& in)
{
  int fds[2];
  if (::pipe(fds) != 0)
  {
    return runInProcess(switches, in);
  }
  const pid_t pid = ::fork();
  if (pid < 0)
  {
    ::close(fds[0]);
    ::close(fds[1]);
    return runInProcess(switches, in);
  }
  if (pid == 0)
  {
    ::close(fds[0]);
    std::int64_t header[3] = { 0, 0, 0 }; // error code, doubles, ints
    RawTetGenOutput raw;
    try
    {
      raw = runInProcess(switches, in);
    }
    catch (const MeshingError&)
    {
      header[0] = 1;
    }
    catch (...)
    {
      header[0] = 2;
    }
    header[1] = static_cast<std::int64_t>(raw.points.size());
    header[2] = static_cast<std::int64_t>(raw.tetrahedra.size());
    const bool ok = writeAll(fds[1], header, sizeof header) &&
      writeAll(fds[1], raw.points.data(), raw.points.size() * sizeof(double)) &&
      writeAll(fds[1], raw.tetrahedra.data(), raw.tetrahedra.size() * sizeof(int));
    ::_exit(ok ? 0 : 3); // no destructors or atexit handlers of the parent's libraries
  }
  ::close(fds[1]);
  std::vector<char> bytes;
  char buffer[1 << 16];
  for (;;)
  {
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    if (n <= 0)
    {
      break;
    }
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
  {
  }
  std::int64_t header[3];
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || bytes.size() < sizeof header)
  {
    throw MeshingError("TetGen failed on this surface (intersecting or nearly touching facets, or points closer than "
                       "its tolerance): check it with VesselQuality, or smooth/remesh it");
  }
  std::memcpy(header, bytes.data(), sizeof header);
  if (header[0] != 0)
  {
    throw MeshingError("TetGen failed on this surface (it reported an error)");
  }
  const std::size_t expected = sizeof header + header[1] * sizeof(double) + header[2] * sizeof(int);
  if (header[1] < 0 || header[2] < 0 || bytes.size() != expected)
  {
    throw MeshingError("TetGen's output was truncated");
  }
  RawTetGenOutput raw;
  raw.points.resize(static_cast<std::size_t>(header[1]));
  raw.tetrahedra.resize(static_cast<std::size_t>(header[2]));
  std::memcpy(raw.points.data(), bytes.data() + sizeof header, raw.points.size() * sizeof(double));
  std::memcpy(raw.tetrahedra.data(), bytes.data() + sizeof header + raw.points.size() * sizeof(double),
    raw.tetrahedra.size() * sizeof(int));
  return raw;
}
#endif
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

  tetgenio in;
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
#if VESSELMORPH_TETGEN_IN_CHILD
  const RawTetGenOutput out = runInChild(switches.data(), in);
#else
  const RawTetGenOutput out = runInProcess(switches.data(), in);
#endif
  const auto outPoints = static_cast<std::int64_t>(out.points.size() / 3);
  const auto outTets = static_cast<std::int64_t>(out.tetrahedra.size() / 4);
  if (outPoints < npts || outTets <= 0)
  {
    throw MeshingError("TetGen returned no tetrahedra");
  }
  mesh.points.resize(outPoints);
  for (std::int64_t i = 0; i < outPoints; ++i)
  {
    mesh.points[i] = { out.points[3 * i], out.points[3 * i + 1], out.points[3 * i + 2] };
  }
  for (std::int64_t i = 0; i < npts; ++i)
  {
    if (mesh.points[i] != surface.points[i])
    {
      throw MeshingError("TetGen merged surface points closer than its tolerance (1e-8 of the model size): the surface nearly touches itself");
    }
  }
  std::map<std::array<std::int64_t, 3>, std::int64_t> faceTet; // boundary face -> its tetrahedron
  for (std::size_t t = 0; t < ntri; ++t)
  {
    const auto& tri = surface.triangles[t];
    faceTet[sortedFace(tri[0], tri[1], tri[2])] = -1;
  }
  mesh.tetrahedra.resize(outTets);
  for (std::int64_t e = 0; e < outTets; ++e)
  {
    Tetrahedron tet;
    for (int k = 0; k < 4; ++k)
    {
      tet[k] = out.tetrahedra[4 * e + k];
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
