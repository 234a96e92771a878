/**
 * @file RegionRemesher.h
 * @brief Isotropic remeshing of part of a triangle surface with CGAL, the rest kept exactly.
 */
#ifndef vesselmorph_meshing_RegionRemesher_h
#define vesselmorph_meshing_RegionRemesher_h

#include "MeshingTypes.h"

namespace vesselmorph
{
namespace meshing
{
/** @brief A surface remeshed in a region: which output points and triangles are the input's. */
struct RemeshedSurface
{
  TriangleSoup surface;
  std::vector<std::int64_t> sourcePoint;    // per output point: the input point it was (moved if inside the region), or -1
  std::vector<std::int64_t> sourceTriangle; // per output triangle: its input triangle, or -1 for a new one
};

/**
 * Remeshes the triangles flagged in `region` (one flag per triangle) with
 * CGAL::Polygon_mesh_processing::isotropic_remeshing toward edges of `targetEdgeLength`, in
 * `iterations` rounds, face patch by face patch (faceIds, when given): the edges between the
 * region and the rest, between different face ids and on the surface's border are constrained and
 * protected (neither split, collapsed nor moved), so every point outside the region, and on its
 * border, keeps its position exactly and caps stay caps. Output points: the input's that remain
 * (those inside the region may have moved), in input order, then the new ones; output triangles: the unflagged input triangles, in input
 * order, then the region's new ones. Throws MeshingError for a surface CGAL cannot hold as a
 * halfedge mesh (non-manifold or inconsistently oriented) or bad arguments.
 */
RemeshedSurface remeshRegion(
  const TriangleSoup& input, const std::vector<std::uint8_t>& region, double targetEdgeLength, int iterations);
}
}

#endif
