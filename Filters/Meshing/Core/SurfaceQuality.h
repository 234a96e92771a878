/**
 * @file SurfaceQuality.h
 * @brief Is a triangle surface ready for volume meshing? Topology, self-intersection, shape figures.
 */
#ifndef vesselmorph_meshing_SurfaceQuality_h
#define vesselmorph_meshing_SurfaceQuality_h

#include "MeshingTypes.h"

namespace vesselmorph
{
namespace meshing
{
/** @brief Figures of a triangle surface; a simulation-ready one is closed, manifold, oriented, unfolded. */
struct SurfaceQuality
{
  std::int64_t boundaryEdges = 0;     // edges used by one triangle
  std::int64_t nonManifoldEdges = 0;  // edges used by three or more
  std::int64_t inconsistentEdges = 0; // shared by two triangles that traverse it the same way
  std::int64_t degenerateTriangles = 0; // a repeated vertex or zero area
  std::int64_t selfIntersections = 0; // intersecting triangle pairs (CGAL)
  std::int64_t selfIntersectingTriangles = 0;
  std::vector<std::uint8_t> selfIntersecting; // per triangle, 0/1
  double minimumAngle = 0.0;      // degrees, over non-degenerate triangles
  double maximumAspectRatio = 0.0; // Verdict's triangle aspect ratio, 1 for equilateral
  double volume = 0.0;            // signed (divergence theorem), positive for outward normals
  bool consistentlyOriented = false; // manifold, and every edge of two triangles traversed both ways

  /**
   * Closed, manifold, no degenerate or self-intersecting triangles: a valid boundary for a
   * tetrahedral mesh (orientation does not matter to TetGen).
   */
  bool readyForVolumeMeshing() const;
};

/**
 * Measures a triangle surface. The aspect ratio of a triangle with edges a, b, c, longest
 * l and area A is l (a + b + c) / (4 sqrt(3) A) (Verdict / vtkMeshQuality's definition);
 * degenerate triangles are left out of the angle and aspect-ratio figures.
 * Throws MeshingError for indices out of range.
 */
SurfaceQuality measureSurface(const std::vector<Point>& points, const std::vector<Triangle>& triangles);

/** One line saying why a surface is not ready for volume meshing (empty when readyForVolumeMeshing()). */
std::string describeProblems(const SurfaceQuality& quality);

/** The smallest angle of a triangle, in degrees (NaN for a triangle with a zero-length edge). */
double smallestAngle(const Point& a, const Point& b, const Point& c);

/**
 * What a change of shape did to a surface, in one line (empty when nothing got worse): more
 * intersecting triangle pairs or degenerate triangles than before, or a smallest angle of the
 * triangles it moved (angleBefore, angleAfter) below half of what it was.
 */
std::string describeDegradation(
  const SurfaceQuality& before, const SurfaceQuality& after, double angleBefore, double angleAfter);
}
}

#endif
