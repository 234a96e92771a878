/**
 * @class vtkSimVascularCenterlinesFilter
 * @brief Centerlines in SimVascular's reduced-order convention from VMTK-, 3D Slicer- or
 * SimVascular-style ones.
 *
 * Input port 0 (Input): centerlines as VMTK's vmtkcenterlines gives them (one polyline per
 * outlet from the inlet, overlapping along shared trunks), VMTK's branch-split tracts
 * (CenterlineIds, TractIds, Blanking, GroupIds), 3D Slicer's (radius named Radius) or
 * SimVascular's own; vtkPolyData or vtkUnstructuredGrid of lines/polylines. Input array 0 selects
 * the radius (default MaximumInscribedSphereRadius, then Radius). Input port 1 (Surface,
 * optional): the vessel surface, to measure section areas, and the radius when the centerlines
 * carry none.
 *
 * Output: one tree of two-point lines, every place once (overlapping paths merged as the vessel
 * model merges them), with the point arrays BranchId (-1 inside junction regions), BifurcationId
 * (-1 inside branches), Path (arc length from the start of the point's branch or junction region),
 * CenterlineId (one 0/1 component per inlet-to-outlet path, in the input's order of outlets),
 * GlobalNodeId, MaximumInscribedSphereRadius, CenterlineSectionArea (the plane section of the
 * surface normal to the centerline when a surface is given and the section closes, else pi r^2)
 * and CenterlineSectionClosed (1 where the area was measured).
 * A junction region covers, on each branch meeting there, the stretch that still lies inside
 * the lumen of another branch meeting there. The input's other point arrays are carried over from
 * the nearest input point on the same branch; its cell arrays describe cells that no longer exist
 * and are dropped; field data pass through.
 */
#ifndef vtkSimVascularCenterlinesFilter_h
#define vtkSimVascularCenterlinesFilter_h

#include "vtkPolyDataAlgorithm.h"

#include "VesselMorphFiltersModule.h" // for export macro

class VESSELMORPHFILTERS_EXPORT vtkSimVascularCenterlinesFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkSimVascularCenterlinesFilter* New();
  vtkTypeMacro(vtkSimVascularCenterlinesFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Connects the optional surface (input port 1). */
  void SetSurfaceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /** Paths closer than this fraction of the radius are one vessel (default 0.25). */
  vtkSetClampMacro(OverlapTolerance, double, 0.01, 2.0);
  vtkGetMacro(OverlapTolerance, double);
  ///@}

protected:
  vtkSimVascularCenterlinesFilter();
  ~vtkSimVascularCenterlinesFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double OverlapTolerance = 0.25;

private:
  vtkSimVascularCenterlinesFilter(const vtkSimVascularCenterlinesFilter&) = delete;
  void operator=(const vtkSimVascularCenterlinesFilter&) = delete;
};

#endif
