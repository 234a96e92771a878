/**
 * @class vtkIdealizedVesselSource
 * @brief Idealized vessel: a closed, capped surface and its SimVascular-style centerlines.
 *
 * Output port 0 is a closed, triangulated, consistently outward-oriented surface with the
 * cell array ModelFaceID (wall 1, inlet cap 2, outlet caps 3, 4). Output port 1 holds the
 * centerlines as two-point lines with the point arrays BranchId, BifurcationId, Path,
 * CenterlineId, GlobalNodeId, MaximumInscribedSphereRadius and CenterlineSectionArea.
 *
 * Shapes: a straight tube along +z, a tube bent by BendAngle in the xz-plane, and a Y
 * bifurcation whose daughters (radius DaughterRadiusRatio times the trunk's, Murray's law by
 * default) leave the trunk's end symmetrically at BifurcationAngle between them.
 */
#ifndef vtkIdealizedVesselSource_h
#define vtkIdealizedVesselSource_h

#include "vtkPolyDataAlgorithm.h"

#include "VesselMorphFiltersModule.h" // for export macro

class VESSELMORPHFILTERS_EXPORT vtkIdealizedVesselSource : public vtkPolyDataAlgorithm
{
public:
  static vtkIdealizedVesselSource* New();
  vtkTypeMacro(vtkIdealizedVesselSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ShapeType
  {
    STRAIGHT = 0,
    CURVED = 1,
    BIFURCATION = 2
  };

  ///@{
  /** Shape of the vessel (default STRAIGHT). */
  vtkSetClampMacro(Shape, int, STRAIGHT, BIFURCATION);
  vtkGetMacro(Shape, int);
  ///@}

  ///@{
  /** Inlet (trunk) radius, default 1. */
  vtkSetClampMacro(Radius, double, 1e-6, VTK_DOUBLE_MAX);
  vtkGetMacro(Radius, double);
  ///@}

  ///@{
  /** Length along the centerline (for the bifurcation: of the trunk), default 10. */
  vtkSetClampMacro(Length, double, 1e-6, VTK_DOUBLE_MAX);
  vtkGetMacro(Length, double);
  ///@}

  ///@{
  /** Curved shape: angle turned over the length, in degrees (default 90). */
  vtkSetClampMacro(BendAngle, double, -180.0, 180.0);
  vtkGetMacro(BendAngle, double);
  ///@}

  ///@{
  /** Bifurcation: length of each daughter (default 8). */
  vtkSetClampMacro(DaughterLength, double, 1e-6, VTK_DOUBLE_MAX);
  vtkGetMacro(DaughterLength, double);
  ///@}

  ///@{
  /** Bifurcation: angle between the daughters in degrees (default 70). */
  vtkSetClampMacro(BifurcationAngle, double, 10.0, 150.0);
  vtkGetMacro(BifurcationAngle, double);
  ///@}

  ///@{
  /** Bifurcation: daughter radius over trunk radius (default 2^(-1/3), Murray's law). */
  vtkSetClampMacro(DaughterRadiusRatio, double, 0.2, 1.0);
  vtkGetMacro(DaughterRadiusRatio, double);
  ///@}

  ///@{
  /** Points around the circumference (default 32); sets the mesh size everywhere. */
  vtkSetClampMacro(Resolution, int, 8, 1024);
  vtkGetMacro(Resolution, int);
  ///@}

protected:
  vtkIdealizedVesselSource();
  ~vtkIdealizedVesselSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Shape = STRAIGHT;
  double Radius = 1.0;
  double Length = 10.0;
  double BendAngle = 90.0;
  double DaughterLength = 8.0;
  double BifurcationAngle = 70.0;
  double DaughterRadiusRatio = 0.7937005259840998;
  int Resolution = 32;

private:
  vtkIdealizedVesselSource(const vtkIdealizedVesselSource&) = delete;
  void operator=(const vtkIdealizedVesselSource&) = delete;
};

#endif
