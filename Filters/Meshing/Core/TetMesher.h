/**
 * @file TetMesher.h
 * @brief Tetrahedral meshing of a closed triangle surface with TetGen (no TetGen types in the interface).
 */
#ifndef vesselmorph_meshing_TetMesher_h
#define vesselmorph_meshing_TetMesher_h

#include "MeshingTypes.h"

namespace vesselmorph
{
namespace meshing
{
/** @brief What TetGen is asked for. */
struct TetMeshOptions
{
  /** Upper bound on tetrahedron volume (TetGen's `a`); 0 = none. */
  double maximumVolume = 0.0;
  /** Radius-edge ratio bound of quality refinement (TetGen's `q`); 0 = no refinement. */
  double radiusEdgeRatio = 2.0;
};

/** @brief A tetrahedral mesh and its boundary. */
struct TetMesh
{
  /** The input surface's points first, in their order and unchanged, then TetGen's interior points. */
  std::vector<Point> points;
  /** Positively oriented: ((p1 - p0) x (p2 - p0)) . (p3 - p0) > 0 (VTK's convention). */
  std::vector<Tetrahedron> tetrahedra;
  /** The boundary faces: the input triangles, in their order. */
  std::vector<Triangle> boundaryFaces;
  /** Face id of each boundary face (the input's faceIds, or 0). */
  std::vector<int> boundaryFaceIds;
  /** The tetrahedron each boundary face belongs to. */
  std::vector<std::int64_t> boundaryTetrahedron;
  /** The TetGen switches used. */
  std::string switches;
};

/** Volume of a regular tetrahedron of edge h: h^3 / (6 sqrt 2). */
double regularTetrahedronVolume(double edge);

/**
 * Meshes the inside of a closed, manifold, non-self-intersecting triangle surface with
 * TetGen: switches `pzQY` (PLC input, zero-based, quiet, boundary preserved: no Steiner
 * points on the surface, so the boundary faces are the input triangles), `q` and `a` from
 * the options. Throws MeshingError when TetGen fails. On POSIX systems TetGen runs in a forked
 * child process: TetGen 1.5.0 frees its mesh twice when it stops on an error, which would
 * otherwise kill the calling process (ParaView).
 *
 * No Steiner points on the surface also means that TetGen cannot split a tetrahedron whose
 * circumcentre encroaches on a boundary face: a coarse surface keeps large tetrahedra next to it
 * whatever the volume bound; refine the surface first.
 */
TetMesh tetrahedralize(const TriangleSoup& surface, const TetMeshOptions& options);
}
}

#endif
