#ifndef vesselmorph_MeshTopology_h
#define vesselmorph_MeshTopology_h

#include "SharedArray.h"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace vesselmorph
{
using Triangle = std::array<std::uint32_t, 3>;

/** @brief Edge counts of a triangle mesh: a closed 2-manifold has neither kind. */
struct EdgeReport
{
  std::int64_t boundaryEdges = 0;    // used by one triangle
  std::int64_t nonManifoldEdges = 0; // used by three or more
  std::int64_t inconsistentEdges = 0; // shared by two triangles that traverse it the same way
};

EdgeReport edgeReport(ArrayView<Triangle> triangles);

/**
 * For each triangle, the triangle across each of its edges (tri[k], tri[k + 1]); -1 at boundary
 * and non-manifold edges. Linear time (a counting sort of the edges by their smaller vertex);
 * for fewer than 2^32 vertices and 2^32 / 3 triangles.
 */
HugeVector<std::array<int, 3>> triangleNeighbours(ArrayView<Triangle> triangles, std::size_t vertices);

/** n / |n|, zero for zero (one division where Eigen's normalized() and n / n.norm() take three). */
inline Eigen::Vector3d unit(const Eigen::Vector3d& n)
{
  const double length2 = n.squaredNorm();
  return length2 > 0.0 ? Eigen::Vector3d(n * (1.0 / std::sqrt(length2))) : Eigen::Vector3d::Zero();
}

/** The unit normal of each triangle at `points` (zero for a degenerate one). */
HugeVector<Eigen::Vector3d> triangleNormals(ArrayView<Eigen::Vector3d> points, ArrayView<Triangle> triangles);

/** Signed volume enclosed by a closed triangle mesh (positive for outward orientation). */
double signedVolume(ArrayView<Eigen::Vector3d> points, ArrayView<Triangle> triangles);
}

#endif
