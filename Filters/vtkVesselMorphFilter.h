/**
 * @class vtkVesselMorphFilter
 * @brief Base of the VesselMorph shape tools: surface and centerlines in, both morphed out.
 *
 * Input port 0 (Input): the vessel surface (vtkPolyData of polygons, closed or open).
 * Input port 1 (Centerlines): its centerlines, in SimVascular's or VMTK's convention
 * (vtkPolyData or vtkUnstructuredGrid of lines/polylines). Input array 0 selects the centerline
 * radius (default MaximumInscribedSphereRadius, then Radius; without one the radius is
 * measured from the surface).
 *
 * Output port 0: the input surface with moved points only — same points, cells,
 * connectivity and arrays; point and cell "Normals" are recomputed. Output port 1: the input
 * centerlines with every array, the radius array and CenterlineSectionArea (added when
 * missing) updated to the new lumen. Outputs of one tool connect to the inputs of the next.
 * Output port 2: the tool's control points where it leaves them (vertices, and lines along
 * the tree), with ControlPointId, RestPosition, Role (free, pinned, handle, in the region of
 * influence; the active scalars) and RoleColor, for the GUI to show and pick.
 *
 * The vessel tree and surface binding are built once per input and reused while only the
 * tool's parameters change. Subclasses compute the new surface points.
 *
 * Under MPI (pvbatch, pvserver) with one piece of the surface per process, every process
 * gathers the whole centerlines, morphs its own piece, and combines what depends on other
 * pieces (the aneurysm's nearest wall vertex and orientation, normals at vertices shared by
 * pieces, section areas) over the processes: each piece is what the whole surface gives it.
 * The morphed centerlines are output once, by piece 0.
 */
#ifndef vtkVesselMorphFilter_h
#define vtkVesselMorphFilter_h

#include "vtkDoubleArray.h" // for vtkNew<vtkDoubleArray>
#include "vtkNew.h"         // for vtkNew
#include "vtkPolyDataAlgorithm.h"

#include "VesselMorphFiltersModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <string> // for std::string

struct vtkVesselMorphModel;
struct vtkVesselMorphResult;

class vtkDataSet;
class vtkPolyData;
class vtkMultiProcessController;

class VESSELMORPHFILTERS_EXPORT vtkVesselMorphFilter : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkVesselMorphFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Connects the centerlines (input port 1). */
  void SetCenterlinesConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  /** The morphed centerlines (output port 1): vtkPolyData or vtkUnstructuredGrid like the input. */
  vtkDataSet* GetCenterlinesOutput();

  /** The control points (output port 2). */
  vtkPolyData* GetControlPointsOutput();

  /**
   * The control points of the last update for the GUI, one tuple each: rest position (3),
   * current position (3), role, and the id of the neighbour towards the inlet (-1 at the root).
   * Empty before the first update and after a failed one.
   */
  vtkDoubleArray* GetControlPointInformation() { return this->ControlPointInformation; }

  ///@{
  /** Control-point spacing in multiples of the branch's mean radius (default 1). */
  vtkSetClampMacro(ControlPointSpacing, double, 0.05, 100.0);
  vtkGetMacro(ControlPointSpacing, double);
  ///@}

  ///@{
  /**
   * Check the morphed surface as VesselQuality does (self-intersections with CGAL, degenerate
   * triangles) and the smallest angle of the moved triangles, and warn, naming the parameter to
   * change, when the surface now intersects itself more, has more degenerate triangles, or that
   * angle fell below half of what it was. Off by default: the check costs about as much as building the vessel model
   * (0.3 s for 15k triangles), many times a morph update. (Triangles that turn inside out are
   * always reported.)
   */
  vtkSetMacro(CheckQuality, bool);
  vtkGetMacro(CheckQuality, bool);
  vtkBooleanMacro(CheckQuality, bool);
  ///@}

protected:
  vtkVesselMorphFilter();
  ~vtkVesselMorphFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  vtkTypeBool ProcessRequest(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*);
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /** Fills the new position of every surface point; throws vesselmorph::InputError on bad parameters. */
  virtual void MorphSurface(const vtkVesselMorphModel& model, vtkVesselMorphResult& result) = 0;
  /** What to change when the morph would fold the surface (part of the warning). */
  virtual std::string FoldingAdvice() const = 0;

  double ControlPointSpacing = 1.0;
  bool CheckQuality = false;

private:
  /** The controller whose processes hold one piece of the surface each, or null (one piece). */
  static vtkMultiProcessController* PiecesController(vtkInformationVector* outputVector);

  vtkVesselMorphFilter(const vtkVesselMorphFilter&) = delete;
  void operator=(const vtkVesselMorphFilter&) = delete;

  void FillControlPoints(const vtkVesselMorphModel& model, const vtkVesselMorphResult& result, vtkPolyData* output);

  std::unique_ptr<vtkVesselMorphModel> Model;
  vtkNew<vtkDoubleArray> ControlPointInformation;
};

#endif
