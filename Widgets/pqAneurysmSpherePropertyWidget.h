/**
 * @class pqAneurysmSpherePropertyWidget
 * @brief ParaView's sphere widget for the Aneurysm's sphere of influence, kept on the centerline.
 *
 * Used as `panel_widget="vesselmorph_aneurysm_sphere"` on a group with the functions `Center`,
 * `Radius` (as ParaView's InteractiveSphere), `SnapToCenterline` and `ControlPoints` (the tool's
 * ControlPointInformation). While Snap To Centerline is on, the sphere's centre moves onto the
 * centerline when a drag of the sphere ends and after Apply, so the sphere shown is the one the
 * tool uses.
 */
#ifndef pqAneurysmSpherePropertyWidget_h
#define pqAneurysmSpherePropertyWidget_h

#include "pqSpherePropertyWidget.h"
#include "pqVesselMorphControlPoints.h"
#include "pqVesselMorphWidgetChoice.h"

#include <QPointer>

class pqPipelineSource;

class pqAneurysmSpherePropertyWidget : public pqSpherePropertyWidget
{
  Q_OBJECT
  typedef pqSpherePropertyWidget Superclass;

public:
  pqAneurysmSpherePropertyWidget(vtkSMProxy* proxy, vtkSMPropertyGroup* group, QWidget* parent = nullptr);
  ~pqAneurysmSpherePropertyWidget() override;

protected:
  void hideEvent(QHideEvent* event) override;
  void showEvent(QShowEvent* event) override;

private Q_SLOTS:
  void snapAfterDrag();
  void keepOnCenterline();

private:
  Q_DISABLE_COPY(pqAneurysmSpherePropertyWidget)

  bool snaps() const;

  vtkSMProperty* CenterProperty = nullptr;
  vtkSMProperty* SnapProperty = nullptr;
  vtkSMProperty* ControlPointsProperty = nullptr;
  pqVesselMorphControlPoints ControlPoints;
  QPointer<pqPipelineSource> Source;
  pqVesselMorphWidgetChoice WidgetChoice;
};

#endif
