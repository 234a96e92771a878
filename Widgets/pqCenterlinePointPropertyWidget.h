/**
 * @class pqCenterlinePointPropertyWidget
 * @brief 3D handle for a VesselMorph tool's point on the centerline, with its control points.
 *
 * Used as `panel_widget="vesselmorph_centerline_point"` on a property group with the functions
 *  - `WorldPosition` (required): the point the handle edits (Stenosis Center, Tortuosity
 *    TargetPosition);
 *  - `ControlPoints` (required): the tool's information property ControlPointInformation;
 *  - `GrabPosition`, `DragPath`, `PinnedPointIds` (Tortuosity): the grabbed control point, the
 *    recorded drag and the extra pins. With them the widget drags live.
 *
 * While the panel is open, the tool's control points (output port 2) are shown as spheres
 * coloured by role: white free, red pinned, green the dragged one, orange inside the region of
 * influence (the stenosis band of +-2 sigma). Pressing P (or Ctrl+P, on mesh points) over the
 * view picks a point: for a drag, the nearest unpinned control point is grabbed; otherwise the
 * handle snaps onto the centerline, as it does when a handle drag ends.
 *
 * Tortuosity: dragging the handle runs one Oriented Particles step per mouse motion — each
 * motion appends the handle's position to DragPath and updates the pipeline at once — so
 * the surface and centerlines follow the mouse, and the drag replays exactly from the state
 * file, undo/redo (one step per drag) and the Python trace. The control-point table pins and
 * unpins points (junctions and ends are pinned by the tool's own switches).
 *
 * The handle and control points come back with the tool's panel as the user left them (ParaView
 * 5.11 alone would keep them hidden once another source's panel had been shown), so the tool
 * stays editable after e.g. a ZeroDSimulation on its output was applied.
 */
#ifndef pqCenterlinePointPropertyWidget_h
#define pqCenterlinePointPropertyWidget_h

#include "pqInteractivePropertyWidget.h"
#include "pqVesselMorphControlPoints.h"
#include "pqVesselMorphWidgetChoice.h"

#include <QPointer>
#include <QVector>

#include <array>

class QLabel;
class QTableWidget;
class pqPipelineSource;

class pqCenterlinePointPropertyWidget : public pqInteractivePropertyWidget
{
  Q_OBJECT
  typedef pqInteractivePropertyWidget Superclass;

public:
  pqCenterlinePointPropertyWidget(vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent = nullptr);
  ~pqCenterlinePointPropertyWidget() override;

  void select() override;
  void deselect() override;

protected Q_SLOTS:
  void placeWidget() override;

protected:
  void hideEvent(QHideEvent* event) override;
  void showEvent(QShowEvent* event) override;

private Q_SLOTS:
  void pick(double x, double y, double z);
  void beginDrag();
  void dragMotion();
  void endDrag();
  void refreshControlPoints();
  void pinToggled(int row, int column);
  void rowActivated(int row, int column);
  void keepOnCenterline();

private:
  Q_DISABLE_COPY(pqCenterlinePointPropertyWidget)

  bool dragsLive() const;
  bool isApplied() const;
  void grab(int controlPoint);
  void setHandle(const std::array<double, 3>& p);
  void pushAndUpdate();
  void showControlPoints(bool visible);
  /** Interactive rendering quality during a live drag (true), the view's own after it. */
  void setDragQuality(bool dragging);

  vtkSMProperty* GrabProperty = nullptr;
  vtkSMProperty* DragPathProperty = nullptr;
  vtkSMProperty* PinnedProperty = nullptr;
  vtkSMProperty* TargetProperty = nullptr;
  vtkSMProperty* ControlPointsProperty = nullptr;
  pqVesselMorphControlPoints ControlPoints;
  QVector<double> DragPath;
  bool Dragging = false;
  bool Selected = false;
  bool SeeThrough = false;      // the surface was made translucent to show the control points
  bool DepthPeelingOff = false; // and the view's depth peeling turned off for the while
  bool FXAAOff = false;         // the view's FXAA is off for the frames of a live drag
  pqVesselMorphWidgetChoice WidgetChoice;
  QPointer<pqPipelineSource> Source;
  QLabel* Status = nullptr;
  QTableWidget* Table = nullptr;
};

#endif
