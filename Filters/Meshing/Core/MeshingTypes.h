/**
 * @file MeshingTypes.h
 * @brief Plain containers shared by the meshing core (no VTK, no CGAL, no TetGen types).
 */
#ifndef vesselmorph_meshing_MeshingTypes_h
#define vesselmorph_meshing_MeshingTypes_h

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace vesselmorph
{
namespace meshing
{
using Point = std::array<double, 3>;
using Triangle = std::array<std::int64_t, 3>;
using Tetrahedron = std::array<std::int64_t, 4>;

/** @brief A triangulated surface: points, triangles (indices into points), one face id per triangle. */
struct TriangleSoup
{
  std::vector<Point> points;
  std::vector<Triangle> triangles;
  std::vector<int> faceIds; // empty, or one per triangle
};

/** @brief Thrown for input the meshing core cannot work with; the message says why. */
class MeshingError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};
}
}

#endif
