/**
 * @class vtkVesselQualityFilter
 * @brief Reports whether a vessel surface is ready for simulation: closed, manifold, oriented, unfolded.
 *
 * The output is the input surface, unchanged, with the report attached:
 *
 * - field data (one tuple each): `BoundaryEdges` (edges of one polygon: an open surface),
 *   `NonManifoldEdges` (edges of three or more), `InconsistentEdges`, `DegenerateTriangles`,
 *   `SelfIntersections` (the number of *pairs* of intersecting triangles, found with CGAL's
 *   Polygon Mesh Processing, exact predicates), `SelfIntersectingTriangles` (triangles in at
 *   least one such pair), `MinimumAngle` (degrees), `MaximumAspectRatio` (Verdict's triangle
 *   aspect ratio, 1 for an equilateral triangle), `Volume` (signed, by the divergence theorem:
 *   positive for outward normals; meaningful for a closed surface), `ConsistentlyOriented` (0/1)
 *   and `ReadyForVolumeMeshing` (0/1: closed, manifold, no degenerate or intersecting triangles);
 * - cell data: `SelfIntersecting` (0/1), 1 on each polygon that intersects another.
 *
 * Polygons are fan-triangulated for the measures; a polygon is marked when one of its
 * triangles is.
 */
#ifndef vtkVesselQualityFilter_h
#define vtkVesselQualityFilter_h

#include "VesselMorphMeshingModule.h"

#include "vtkPolyDataAlgorithm.h"

class VESSELMORPHMESHING_EXPORT vtkVesselQualityFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkVesselQualityFilter* New();
  vtkTypeMacro(vtkVesselQualityFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkVesselQualityFilter() = default;
  ~vtkVesselQualityFilter() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkVesselQualityFilter(const vtkVesselQualityFilter&) = delete;
  void operator=(const vtkVesselQualityFilter&) = delete;
};

#endif
