/**
 * @file vtkVesselMorphModel.h
 * @brief The vessel model a morph filter works on (module-internal, not wrapped).
 */
#ifndef vtkVesselMorphModel_h
#define vtkVesselMorphModel_h

#include "LumenMorphs.h"
#include "SurfaceBinding.h"
#include "SurfaceQuality.h"
#include "VesselTree.h"

#include "vtkType.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

/** @brief Tree, binding and plain surface of one pair of inputs, kept while the inputs stay. */
struct vtkVesselMorphModel
{
  vesselmorph::VesselTree Tree;
  vesselmorph::SurfaceMesh Mesh;
  vesselmorph::SurfaceBinding Binding;
  std::vector<vesselmorph::Vec3> CenterlinePoints; // the input centerline's points
  std::unique_ptr<vesselmorph::SectionMonitor> Sections; // built when first needed (not by Tortuosity)
  /** How values combine over the pieces of a surface split across processes (one piece: not at all). */
  std::unique_ptr<vesselmorph::Pieces> Pieces;
  /** The input surface's quality, measured when a tool first checks its output. */
  std::optional<vesselmorph::meshing::SurfaceQuality> InputQuality;
  // What the model was built from.
  vtkMTimeType SurfaceTime = 0;
  vtkMTimeType CenterlinesTime = 0;
  std::string RadiusArray;
  double ControlPointSpacing = 0.0;
  /** For a surface of triangles with cell normals: the last update's, of its moved triangles (memory reused). */
  vesselmorph::HugeVector<vesselmorph::Vec3> TriangleNormals;
  /** For a whole surface with point normals: the rest shape's vertex normals. */
  vesselmorph::HugeVector<vesselmorph::Vec3> RestVertexNormals;
  /**
   * The last update's moved vertices (from movedVertices), the triangles they are corners of and,
   * for the point normals, those triangles' corners.
   */
  vesselmorph::HugeVector<char> MovedVertices, MovedTriangles, MovedCorners;
  /** The last update's morphed points, whose memory (already resident) the next one reuses. */
  vesselmorph::HugeVector<vesselmorph::Vec3> PointStorage;
  /** Distinguishes successive models, so that tools can cache what they derive from one. */
  unsigned long Generation = 0;
};

/**
 * @brief What a morph produced: the new surface points and, for tools that move the skeleton,
 * the new centerline points with the rotation of each (applied to its direction arrays).
 */
struct vtkVesselMorphResult
{
  /** What a control point is to the tool, shown by the GUI widget in its own colour. */
  enum ControlPointRole : unsigned char
  {
    FREE = 0,
    PINNED = 1,
    HANDLE = 2,
    IN_REGION = 3 // inside the tool's region of influence
  };

  vesselmorph::HugeVector<vesselmorph::Vec3> Points;
  std::vector<vesselmorph::Vec3> CenterlinePoints;
  std::vector<Eigen::Matrix3d> CenterlineRotations;
  /** Where the control points end (empty: where they were). */
  std::vector<vesselmorph::Vec3> ControlPoints;
  /** One role per control point (empty: all FREE). */
  std::vector<unsigned char> ControlPointRoles;
};

#endif
