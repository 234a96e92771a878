/**
 * @class vtkVesselModelFilter
 * @brief Shows the vessel model that every VesselMorph tool edits.
 *
 * Input port 0: the vessel surface. Input port 1: its centerlines (SimVascular or VMTK
 * convention, vtkPolyData or vtkUnstructuredGrid of lines/polylines; overlapping paths are
 * merged into one tree). Input array 0 selects the centerline radius (default
 * MaximumInscribedSphereRadius, then Radius; without one, the radius is measured from the
 * surface).
 *
 * Output port 0: the surface with the point arrays of its binding to the tree: BranchId,
 * Abscissa (arc length along the branch), CenterlineDistance, CapId (-1 on the wall).
 * Output port 1: the merged tree as one polyline per branch with BranchId, Abscissa and
 * Radius. Output port 2: the control points (lines join neighbours) with BranchId, Abscissa,
 * Radius, Junction, Endpoint, Tangent and Normal (rotation-minimizing frame), and field data
 * NumberOfBranches, NumberOfJunctions, NumberOfEnds.
 */
#ifndef vtkVesselModelFilter_h
#define vtkVesselModelFilter_h

#include "vtkPolyDataAlgorithm.h"

#include "VesselMorphFiltersModule.h" // for export macro

class VESSELMORPHFILTERS_EXPORT vtkVesselModelFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkVesselModelFilter* New();
  vtkTypeMacro(vtkVesselModelFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Connects the centerlines (input port 1). */
  void SetCenterlinesConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /** Control-point spacing in multiples of the branch's mean radius (default 1). */
  vtkSetClampMacro(ControlPointSpacing, double, 0.05, 100.0);
  vtkGetMacro(ControlPointSpacing, double);
  ///@}

  ///@{
  /** Control-point spacing in world units; 0 (default) uses ControlPointSpacing. */
  vtkSetClampMacro(AbsoluteSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(AbsoluteSpacing, double);
  ///@}

  ///@{
  /** Paths closer than this fraction of the radius are one vessel (default 0.25). */
  vtkSetClampMacro(OverlapTolerance, double, 0.01, 2.0);
  vtkGetMacro(OverlapTolerance, double);
  ///@}

protected:
  vtkVesselModelFilter();
  ~vtkVesselModelFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double ControlPointSpacing = 1.0;
  double AbsoluteSpacing = 0.0;
  double OverlapTolerance = 0.25;

private:
  vtkVesselModelFilter(const vtkVesselModelFilter&) = delete;
  void operator=(const vtkVesselModelFilter&) = delete;
};

#endif
