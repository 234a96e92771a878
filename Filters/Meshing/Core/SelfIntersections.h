/**
 * @file SelfIntersections.h
 * @brief Self-intersection test of a triangle surface with CGAL's Polygon Mesh Processing.
 *
 * The only translation unit that includes CGAL, so its heavy compile stays in one place.
 */
#ifndef vesselmorph_meshing_SelfIntersections_h
#define vesselmorph_meshing_SelfIntersections_h

#include "MeshingTypes.h"

namespace vesselmorph
{
namespace meshing
{
/** @brief The triangles of a surface that intersect another triangle of it. */
struct SelfIntersectionReport
{
  /** Pairs of triangles that intersect (other than along the edge or vertex they share). */
  std::int64_t intersectingPairs = 0;
  /** 1 for each triangle in at least one intersecting pair, else 0; one per input triangle. */
  std::vector<std::uint8_t> intersecting;
};

/**
 * Uses CGAL::Polygon_mesh_processing::self_intersections (exact predicates, AABB-tree
 * filtered) on a CGAL::Surface_mesh built from the triangles. Triangles with a repeated vertex
 * are left out (they bound no area; the caller counts them). Non-manifold or inconsistently
 * oriented input is reoriented and split at non-manifold vertices first
 * (CGAL::Polygon_mesh_processing::orient_polygon_soup); pairs that share a vertex or an edge of
 * the input there are then tested again as neighbours (CGAL's own test), so touching along what
 * they share is not an intersection.
 */
SelfIntersectionReport findSelfIntersections(const std::vector<Point>& points, const std::vector<Triangle>& triangles);
}
}

#endif
