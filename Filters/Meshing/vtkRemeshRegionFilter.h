/**
 * @class vtkRemeshRegionFilter
 * @brief Isotropic remeshing (CGAL) of the region a shape tool moved; the rest of the surface kept exactly.
 *
 * Input port 0 (Input): the morphed surface (output 0 of Stenosis, Aneurysm or Tortuosity).
 * Input port 1 (Reference): the surface before the morph, with the same points and cells. The
 * region is every triangle with a vertex that moved. Polygons are fan-triangulated.
 *
 * The region is remeshed with CGAL's isotropic remeshing toward edges of TargetEdgeLength (0: the
 * mean edge length of the region before the morph, the model's own resolution), face patch by face
 * patch (ModelFaceID, or CellEntityIds): edges on the region's border, between face ids and on the
 * surface's border are protected, so every point outside the region, and on its border, keeps its
 * position exactly and caps stay where they are. Output: the input's points that remain (those
 * inside the region relaxed by the remeshing), in input order, then the new ones; the triangles outside the region, in input order, then the region's new ones. The face
 * id array is exact; other point and cell arrays come from the input point or cell itself where it
 * remains, else from the nearest input point (for cells: a cell of the same face at that point);
 * "Normals" arrays are dropped (recompute them), and the cell array Remeshed is 1 on the new
 * triangles.
 */
#ifndef vtkRemeshRegionFilter_h
#define vtkRemeshRegionFilter_h

#include "VesselMorphMeshingModule.h"

#include "vtkPolyDataAlgorithm.h"

class VESSELMORPHMESHING_EXPORT vtkRemeshRegionFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkRemeshRegionFilter* New();
  vtkTypeMacro(vtkRemeshRegionFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Connects the surface before the morph (input port 1). */
  void SetReferenceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /** Target edge length; 0 (default) is the region's mean edge length before the morph. */
  vtkSetClampMacro(TargetEdgeLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(TargetEdgeLength, double);
  ///@}

  ///@{
  /** Rounds of split, collapse, flip and relaxation (default 3). */
  vtkSetClampMacro(Iterations, int, 1, 100);
  vtkGetMacro(Iterations, int);
  ///@}

protected:
  vtkRemeshRegionFilter();
  ~vtkRemeshRegionFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TargetEdgeLength = 0.0;
  int Iterations = 3;

private:
  vtkRemeshRegionFilter(const vtkRemeshRegionFilter&) = delete;
  void operator=(const vtkRemeshRegionFilter&) = delete;
};

#endif
