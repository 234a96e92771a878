#include "pqAneurysmSpherePropertyWidget.h"

#include "pqApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"
#include "vtkSMPropertyGroup.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <QCheckBox>
#include <QLayout>
#include <QTimer>

pqAneurysmSpherePropertyWidget::pqAneurysmSpherePropertyWidget(
  vtkSMProxy* smproxy, vtkSMPropertyGroup* smgroup, QWidget* parentObject)
  : Superclass(smproxy, smgroup, parentObject)
  , CenterProperty(smgroup->GetProperty("Center"))
  , SnapProperty(smgroup->GetProperty("SnapToCenterline"))
  , ControlPointsProperty(smgroup->GetProperty("ControlPoints"))
{
  if (this->SnapProperty && this->layout())
  {
    auto* snap = new QCheckBox(tr("Snap To Centerline"), this);
    snap->setObjectName("SnapToCenterline");
    snap->setToolTip(tr("Centre the bulge on the centerline (fusiform); off for a saccular bulge near the wall."));
    this->layout()->addWidget(snap);
    this->addPropertyLink(snap, "checked", SIGNAL(toggled(bool)), this->SnapProperty);
  }
  this->connect(this, SIGNAL(endInteraction()), SLOT(snapAfterDrag()));
  this->Source = pqApplicationCore::instance()->getServerManagerModel()->findItem<pqPipelineSource*>(smproxy);
  if (this->Source)
  {
    QObject::connect(this->Source.data(), QOverload<pqPipelineSource*>::of(&pqPipelineSource::dataUpdated), this, [this]() {
      this->ControlPoints.update(this->proxy(), this->ControlPointsProperty);
      // Not while the pipeline reports its update: keeping the centre updates it again.
      QTimer::singleShot(0, this, &pqAneurysmSpherePropertyWidget::keepOnCenterline);
    });
  }
  this->ControlPoints.update(smproxy, this->ControlPointsProperty);
}

pqAneurysmSpherePropertyWidget::~pqAneurysmSpherePropertyWidget() = default;

void pqAneurysmSpherePropertyWidget::hideEvent(QHideEvent* event)
{
  this->WidgetChoice.panelHidden(*this);
  this->Superclass::hideEvent(event);
}

void pqAneurysmSpherePropertyWidget::showEvent(QShowEvent* event)
{
  this->Superclass::showEvent(event);
  this->WidgetChoice.panelShown(*this);
}

bool pqAneurysmSpherePropertyWidget::snaps() const
{
  return this->SnapProperty && this->CenterProperty && !this->ControlPoints.empty() &&
    vtkSMPropertyHelper(this->SnapProperty).GetAsInt() != 0;
}

void pqAneurysmSpherePropertyWidget::snapAfterDrag()
{
  if (!this->snaps())
  {
    return;
  }
  vtkSMProxy* sphere = this->widgetProxy();
  std::array<double, 3> center;
  vtkSMPropertyHelper(sphere, "Center").Get(center.data(), 3);
  const std::array<double, 3> snapped = this->ControlPoints.onCenterline(center);
  vtkSMPropertyHelper(sphere, "Center").Set(snapped.data(), 3);
  sphere->UpdateVTKObjects();
  Q_EMIT this->changeAvailable();
  this->render();
}

void pqAneurysmSpherePropertyWidget::keepOnCenterline()
{
  if (this->snaps())
  {
    this->ControlPoints.keepOnCenterline(this->Source, this->CenterProperty);
  }
}
