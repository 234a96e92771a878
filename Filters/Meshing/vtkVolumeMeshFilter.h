/**
 * @class vtkVolumeMeshFilter
 * @brief Fills a closed triangulated vessel surface with tetrahedra (TetGen), boundary preserved.
 *
 * Input: a closed, manifold, non-self-intersecting surface (polygons are fan-triangulated);
 * anything else fails the request with an error that says what is wrong (see
 * vtkVesselQualityFilter for the full report). TetGen runs with `pzQY`: the surface
 * triangulation is kept exactly (no points are added on it), so the boundary faces of the
 * mesh are the input triangles and the first points of the mesh are the input points, in
 * order. MaximumEdgeSize h bounds the tetrahedron volume by that of a regular tetrahedron of
 * edge h (`a` = h^3 / (6 sqrt 2)); RadiusEdgeRatio bounds the circumradius-to-shortest-edge
 * ratio (`q`) by adding interior points.
 *
 * Output 0 (vtkUnstructuredGrid): the tetrahedra, positively oriented, with point array
 * `GlobalNodeID` and cell arrays `GlobalElementID` (both 1-based, SimVascular's numbering),
 * `ModelRegionID` (1) and `BoundaryFaceID` (4 components: the ModelFaceID of the face opposite
 * vertex k, -1 for interior faces). Output 1 (vtkPolyData): the boundary, i.e. the input points and their
 * point arrays with the input triangles, `GlobalNodeID` of the same points in output 0, cell
 * arrays `ModelFaceID` (from the input's ModelFaceID or CellEntityIds, else 1) and
 * `GlobalElementID` (the tetrahedron each face bounds).
 */
#ifndef vtkVolumeMeshFilter_h
#define vtkVolumeMeshFilter_h

#include "VesselMorphMeshingModule.h"

#include "vtkUnstructuredGridAlgorithm.h"

class VESSELMORPHMESHING_EXPORT vtkVolumeMeshFilter : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkVolumeMeshFilter* New();
  vtkTypeMacro(vtkVolumeMeshFilter, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Target largest edge length inside the volume, in model units; 0 (default) puts no size
   * bound (the surface resolution alone sets the mesh). Negative values fail the request.
   */
  vtkSetMacro(MaximumEdgeSize, double);
  vtkGetMacro(MaximumEdgeSize, double);
  ///@}

  ///@{
  /**
   * Radius-edge ratio bound of TetGen's quality refinement (default 1.5); 0 turns refinement
   * off. Values between 0 and 1 fail the request (TetGen would not terminate).
   */
  vtkSetMacro(RadiusEdgeRatio, double);
  vtkGetMacro(RadiusEdgeRatio, double);
  ///@}

protected:
  vtkVolumeMeshFilter();
  ~vtkVolumeMeshFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MaximumEdgeSize = 0.0;
  double RadiusEdgeRatio = 1.5;

private:
  vtkVolumeMeshFilter(const vtkVolumeMeshFilter&) = delete;
  void operator=(const vtkVolumeMeshFilter&) = delete;
};

#endif
