#ifndef vesselmorph_SurfaceBinding_h
#define vesselmorph_SurfaceBinding_h

#include "MeshTopology.h"
#include "SharedArray.h"
#include "VesselTree.h"

#include <array>
#include <cstdint>
#include <vector>

namespace vesselmorph
{
/**
 * @brief A triangulated surface as plain arrays (owned, or borrowed from the VTK data it was
 * read from); face ids per triangle are optional.
 */
struct SurfaceMesh
{
  SharedArray<Vec3> points;
  SharedArray<Triangle> triangles;
  SharedArray<int> faceIds; // ModelFaceID / CellEntityIds per triangle, or empty
};

/** @brief A planar cap closing the vessel at one end of the tree. */
struct Cap
{
  int node = -1;   // tree end it closes
  int faceId = -1; // its face id, -1 when detected geometrically
  Vec3 center = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ(); // pointing out of the vessel
  std::vector<int> triangles;
};

/** @brief Where one surface vertex sits relative to the tree. */
struct VertexBinding
{
  int branch = -1;
  int cap = -1; // index into SurfaceBinding::caps(), -1 for wall vertices
  double s = 0.0; // arc length of the closest tree point (the projection) along the branch
  double distance = 0.0; // from the projection
};

/**
 * @class SurfaceBinding
 * @brief Binds every surface vertex to its place on the vessel tree and finds the caps.
 *
 * Wall vertices go to the branch location with the smallest distance relative to the
 * local radius, which keeps vertices of a thin daughter vessel off a thick parent near a
 * junction. Cap vertices (rim included) go to the end their cap closes.
 */
class SurfaceBinding
{
public:
  /** `keepTriangleNormals`: false for a binding no tool morphs with (no triangleNormals()). */
  static SurfaceBinding bind(const VesselTree& tree, const SurfaceMesh& mesh, bool keepTriangleNormals = true);

  const HugeVector<VertexBinding>& vertices() const { return Vertices; }
  const std::vector<Cap>& caps() const { return Caps; }
  /**
   * Each triangle's unit normal at rest (triangleNormals()'s), found with the caps: the tools'
   * turned-triangle check compares against them, and unmoved triangles keep them as cell normals.
   */
  const HugeVector<Vec3>& triangleNormals() const { return TriangleNormals; }

  /**
   * Lumen radius measured from the surface at every point of every branch: the median
   * distance of the wall vertices bound within half a point spacing (NaN where none).
   */
  std::vector<std::vector<double>> measureRadius(const VesselTree& tree) const;

  /**
   * Median over wall vertices of their distance to the tree over the local radius: about 1 when
   * the centerline lies inside the surface and both use the same units. Throws InputError, naming
   * the likely cause (a factor of 10 is mm versus cm), when it is below 1/4 or above 4.
   */
  double checkFit(const VesselTree& tree) const;

private:
  HugeVector<VertexBinding> Vertices;
  std::vector<Cap> Caps;
  HugeVector<Vec3> TriangleNormals;
};

/**
 * Finds the planar caps: faces with face ids, or planar regions facing along an end's tangent.
 * `triangleNormals`, when given, receives every triangle's unit normal (triangleNormals()'s).
 */
std::vector<Cap> detectCaps(
  const VesselTree& tree, const SurfaceMesh& mesh, HugeVector<Vec3>* triangleNormals = nullptr);
}

#endif
