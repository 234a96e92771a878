/**
 * @class vtkTortuosityFilter
 * @brief Bends a vessel by dragging one centerline control point (svMorph's tortuosity tool).
 *
 * The control point nearest to HandlePosition (among the unpinned ones) is dragged to
 * TargetPosition along NumberOfSteps equal increments, or along DragPath when one is given
 * (so that a GUI drag replays exactly). Every increment is one Oriented Particles time step
 * (Mueller & Chentanez 2011): predict from positions and velocities, then Iterations rounds of
 * shape matching over each control point and its neighbours, each moving points toward their
 * goals by Stiffness; velocities keep (1 - Damping) of the step. RelaxationSteps more steps
 * with the handle held at the target let the chain settle. Junctions (PinJunctions) and ends
 * (PinEndpoints) are pinned by default, and so are PinnedPointIds. Control points the drag has
 * not reached (a step would move them by less than 1e-8 of their spacing) are not simulated and
 * keep their places exactly, as do the wall vertices bound to them alone.
 *
 * The surface follows by linear blend skinning (or dual-quaternion skinning): each wall vertex
 * uses its BonesPerVertex nearest control points of its own branch with weights (1/d)^s
 * normalised (s = SkinningExponent); cap vertices use one bone, so caps stay planar. The
 * binding is computed once per input and reused while only the drag changes, and a drag path
 * that extends the previous one (a GUI drag, one position per mouse motion) only simulates its
 * new steps. The output
 * centerlines move with the same bones; their direction arrays are turned, radii kept.
 * Deterministic: the same properties give the same output.
 */
#ifndef vtkTortuosityFilter_h
#define vtkTortuosityFilter_h

#include "vtkVesselMorphFilter.h"

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

struct vtkTortuosityWeights;
struct vtkTortuosityDrag;

class VESSELMORPHFILTERS_EXPORT vtkTortuosityFilter : public vtkVesselMorphFilter
{
public:
  static vtkTortuosityFilter* New();
  vtkTypeMacro(vtkTortuosityFilter, vtkVesselMorphFilter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SkinningType
  {
    LINEAR_BLEND = 0,
    DUAL_QUATERNION = 1
  };

  ///@{
  /** Where the drag grabs: snapped to the nearest unpinned control point. */
  vtkSetVector3Macro(HandlePosition, double);
  vtkGetVector3Macro(HandlePosition, double);
  ///@}

  ///@{
  /** Where the handle ends. */
  vtkSetVector3Macro(TargetPosition, double);
  vtkGetVector3Macro(TargetPosition, double);
  ///@}

  ///@{
  /** Increments of the straight drag from the handle to the target (default 10, at least 1). */
  vtkSetMacro(NumberOfSteps, int);
  vtkGetMacro(NumberOfSteps, int);
  ///@}

  ///@{
  /** An explicit drag path (handle positions, one per time step) replacing the straight one. */
  void AddDragPathPosition(double x, double y, double z);
  void RemoveAllDragPathPositions();
  int GetNumberOfDragPathPositions() const;
  ///@}

  ///@{
  /** Shape-matching rounds per time step (default 4). */
  vtkSetClampMacro(Iterations, int, 1, 1000);
  vtkGetMacro(Iterations, int);
  ///@}

  ///@{
  /** Fraction of the way to the goal per round, in (0, 1] (default 0.8). */
  vtkSetMacro(Stiffness, double);
  vtkGetMacro(Stiffness, double);
  ///@}

  ///@{
  /** Fraction of the velocity removed per step, in [0, 1] (default 0.2). */
  vtkSetMacro(Damping, double);
  vtkGetMacro(Damping, double);
  ///@}

  ///@{
  /** Steps with the handle held at the target after the drag (default 20). */
  vtkSetClampMacro(RelaxationSteps, int, 0, 100000);
  vtkGetMacro(RelaxationSteps, int);
  ///@}

  ///@{
  /** Pin junction control points (default on). */
  vtkSetMacro(PinJunctions, vtkTypeBool);
  vtkGetMacro(PinJunctions, vtkTypeBool);
  vtkBooleanMacro(PinJunctions, vtkTypeBool);
  ///@}

  ///@{
  /** Pin the inlet and outlet control points (default on). */
  vtkSetMacro(PinEndpoints, vtkTypeBool);
  vtkGetMacro(PinEndpoints, vtkTypeBool);
  vtkBooleanMacro(PinEndpoints, vtkTypeBool);
  ///@}

  ///@{
  /** More control points to pin, by id (the ids of the VesselModel filter's control points). */
  void AddPinnedPointId(int id);
  void RemoveAllPinnedPointIds();
  ///@}

  ///@{
  /** Bones per wall vertex (default 4). */
  vtkSetClampMacro(BonesPerVertex, int, 1, 16);
  vtkGetMacro(BonesPerVertex, int);
  ///@}

  ///@{
  /** Exponent s of the inverse-distance weights (1/d)^s (default 2). */
  vtkSetClampMacro(SkinningExponent, double, 0.0, 16.0);
  vtkGetMacro(SkinningExponent, double);
  ///@}

  ///@{
  /** LINEAR_BLEND (default, as in svMorph) or DUAL_QUATERNION (no collapse at sharp bends). */
  vtkSetClampMacro(SkinningMethod, int, LINEAR_BLEND, DUAL_QUATERNION);
  vtkGetMacro(SkinningMethod, int);
  ///@}

protected:
  vtkTortuosityFilter();
  ~vtkTortuosityFilter() override;

  void MorphSurface(const vtkVesselMorphModel& model, vtkVesselMorphResult& result) override;
  std::string FoldingAdvice() const override;

  double HandlePosition[3] = { 0.0, 0.0, 0.0 };
  double TargetPosition[3] = { 0.0, 0.0, 0.0 };
  int NumberOfSteps = 10;
  std::vector<double> DragPath; // x, y, z per position
  int Iterations = 4;
  double Stiffness = 0.8;
  double Damping = 0.2;
  int RelaxationSteps = 20;
  vtkTypeBool PinJunctions = true;
  vtkTypeBool PinEndpoints = true;
  std::vector<int> PinnedPointIds;
  int BonesPerVertex = 4;
  double SkinningExponent = 2.0;
  int SkinningMethod = LINEAR_BLEND;

private:
  vtkTortuosityFilter(const vtkTortuosityFilter&) = delete;
  void operator=(const vtkTortuosityFilter&) = delete;

  std::unique_ptr<vtkTortuosityWeights> Weights;
  std::unique_ptr<vtkTortuosityDrag> Drag;
};

#endif
