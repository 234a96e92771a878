#include "pqCenterlinePointPropertyWidget.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqDoubleLineEdit.h"
#include "pqOutputPort.h"
#include "pqPipelineSource.h"
#include "pqPointPickingHelper.h"
#include "pqProxy.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"
#include "pqVesselMorphControlPoints.h"
#include "pqView.h"
#include "vtkDataObject.h"
#include "vtkSMPVRepresentationProxy.h"
#include "vtkSMParaViewPipelineControllerWithRendering.h"
#include "vtkSMPropertyGroup.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMTrace.h"
#include "vtkSMViewProxy.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>

namespace
{
constexpr int ControlPointsPort = 2;
constexpr int PinnedRole = pqVesselMorphControlPoints::PINNED;
constexpr int HandleRole = pqVesselMorphControlPoints::HANDLE;

/**
 * Turns a view's on/off setting off while `off` holds and back on after, when it was on:
 * `turnedOff` remembers whether this widget turned it off.
 */
void suspendViewSetting(vtkSMProxy* view, const char* name, bool off, bool& turnedOff)
{
  if (!view->GetProperty(name) || off == turnedOff || (off && vtkSMPropertyHelper(view, name).GetAsInt() == 0))
  {
    return;
  }
  turnedOff = off;
  vtkSMPropertyHelper(view, name).Set(off ? 0 : 1);
  view->UpdateVTKObjects();
}
}

pqCenterlinePointPropertyWidget::pqCenterlinePointPropertyWidget(
  vtkSMProxy* smproxy, vtkSMPropertyGroup* smgroup, QWidget* parentObject)
  : Superclass("representations", "HandleWidgetRepresentation", smproxy, smgroup, parentObject)
  , GrabProperty(smgroup->GetProperty("GrabPosition"))
  , DragPathProperty(smgroup->GetProperty("DragPath"))
  , PinnedProperty(smgroup->GetProperty("PinnedPointIds"))
  , TargetProperty(smgroup->GetProperty("WorldPosition"))
  , ControlPointsProperty(smgroup->GetProperty("ControlPoints"))
{
  if (!this->TargetProperty || !this->ControlPointsProperty)
  {
    qCritical("vesselmorph_centerline_point needs properties for 'WorldPosition' and 'ControlPoints'");
  }
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);

  auto* position = new QGridLayout();
  const char* axes[3] = { "X", "Y", "Z" };
  for (int i = 0; i < 3; ++i)
  {
    auto* edit = new pqDoubleLineEdit(this);
    edit->setObjectName(QString("Position%1").arg(axes[i]));
    position->addWidget(edit, 0, i);
    if (this->TargetProperty)
    {
      this->addPropertyLink(edit, "text2", SIGNAL(textChangedAndEditingFinished()), this->TargetProperty, i);
    }
  }
  layout->addLayout(position);

  auto* show = new QCheckBox(tr("Show Handle and Control Points"), this);
  show->setObjectName("ShowWidget");
  show->setChecked(true);
  layout->addWidget(show);
  this->connect(show, SIGNAL(toggled(bool)), SLOT(setWidgetVisible(bool)));
  show->connect(this, SIGNAL(widgetVisibilityToggled(bool)), SLOT(setChecked(bool)));
  this->setWidgetVisible(show->isChecked());

  this->Status = new QLabel(this);
  this->Status->setObjectName("Status");
  this->Status->setWordWrap(true);
  layout->addWidget(this->Status);

  if (this->PinnedProperty)
  {
    this->Table = new QTableWidget(0, 3, this);
    this->Table->setObjectName("ControlPointTable");
    this->Table->setHorizontalHeaderLabels({ tr("Id"), tr("Kind"), tr("Pinned") });
    this->Table->verticalHeader()->hide();
    this->Table->horizontalHeader()->setStretchLastSection(true);
    this->Table->setSelectionBehavior(QAbstractItemView::SelectRows);
    this->Table->setSelectionMode(QAbstractItemView::SingleSelection);
    this->Table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    this->Table->setMinimumHeight(160);
    this->Table->setToolTip(tr("Check Pinned to hold a control point still; double-click a row to grab that point."));
    layout->addWidget(this->Table);
    this->connect(this->Table, SIGNAL(cellChanged(int, int)), SLOT(pinToggled(int, int)));
    this->connect(this->Table, SIGNAL(cellDoubleClicked(int, int)), SLOT(rowActivated(int, int)));
  }

  for (const bool onMesh : { false, true })
  {
    auto* picker = new pqPointPickingHelper(QKeySequence(onMesh ? tr("Ctrl+P") : tr("P")), onMesh, this);
    picker->connect(this, SIGNAL(viewChanged(pqView*)), SLOT(setView(pqView*)));
    this->connect(picker, SIGNAL(pick(double, double, double)), SLOT(pick(double, double, double)));
  }

  this->connect(this, SIGNAL(startInteraction()), SLOT(beginDrag()));
  this->connect(this, SIGNAL(interaction()), SLOT(dragMotion()));
  this->connect(this, SIGNAL(endInteraction()), SLOT(endDrag()));

  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  this->Source = model->findItem<pqPipelineSource*>(smproxy);
  if (this->Source)
  {
    this->connect(this->Source, SIGNAL(dataUpdated(pqPipelineSource*)), SLOT(refreshControlPoints()));
  }
  // The first Apply shows the surface after the data update: make it see-through then.
  QObject::connect(model, &pqServerManagerModel::representationAdded, this, [this](pqRepresentation* added) {
    auto* shown = qobject_cast<pqDataRepresentation*>(added);
    if (this->Selected && shown && shown->getInput() == this->Source && shown->getOutputPortFromInput() &&
      shown->getOutputPortFromInput()->getPortNumber() == 0)
    {
      QTimer::singleShot(0, this, [this]() { this->showControlPoints(this->Selected && this->isWidgetVisible()); });
    }
  });
  this->refreshControlPoints();
}

pqCenterlinePointPropertyWidget::~pqCenterlinePointPropertyWidget() = default;

void pqCenterlinePointPropertyWidget::placeWidget()
{
  // The handle sits where the property puts it.
}

bool pqCenterlinePointPropertyWidget::dragsLive() const
{
  return this->GrabProperty && this->DragPathProperty && this->isApplied();
}

bool pqCenterlinePointPropertyWidget::isApplied() const
{
  return this->Source && this->Source->modifiedState() != pqProxy::UNINITIALIZED;
}

void pqCenterlinePointPropertyWidget::select()
{
  this->Superclass::select();
  this->Selected = true;
  this->showControlPoints(this->isWidgetVisible());
}

void pqCenterlinePointPropertyWidget::deselect()
{
  this->Selected = false;
  this->showControlPoints(false);
  this->Superclass::deselect();
}

void pqCenterlinePointPropertyWidget::hideEvent(QHideEvent* event)
{
  this->WidgetChoice.panelHidden(*this);
  this->Superclass::hideEvent(event);
}

void pqCenterlinePointPropertyWidget::showEvent(QShowEvent* event)
{
  this->Superclass::showEvent(event);
  if (this->WidgetChoice.panelShown(*this) && this->Selected)
  {
    this->showControlPoints(this->isWidgetVisible());
  }
}

void pqCenterlinePointPropertyWidget::showControlPoints(bool visible)
{
  auto* source = vtkSMSourceProxy::SafeDownCast(this->proxy());
  pqView* view = this->view();
  if (!source || !view || !this->isApplied())
  {
    return;
  }
  // Display settings, not edits: keep them out of undo/redo.
  SCOPED_UNDO_EXCLUDE();
  vtkNew<vtkSMParaViewPipelineControllerWithRendering> controller;
  vtkSMViewProxy* viewProxy = view->getViewProxy();
  // The control points lie inside the vessel: see through the wall while they are shown.
  if (vtkSMProxy* surface = viewProxy->FindRepresentation(source, 0))
  {
    if (visible && vtkSMPropertyHelper(surface, "Opacity").GetAsDouble() == 1.0)
    {
      this->SeeThrough = true;
      vtkSMPropertyHelper(surface, "Opacity").Set(0.35);
    }
    else if (!visible && this->SeeThrough)
    {
      this->SeeThrough = false;
      vtkSMPropertyHelper(surface, "Opacity").Set(1.0);
    }
    surface->UpdateVTKObjects();
  }
  // Depth peeling would triple the cost of every frame of a live drag (software rendering:
  // 150 ms instead of 70 on the SimVascular demo); one see-through surface blends well without.
  suspendViewSetting(viewProxy, "DepthPeeling", visible, this->DepthPeelingOff);
  if (!visible)
  {
    controller->Hide(source, ControlPointsPort, viewProxy);
    view->render();
    return;
  }
  vtkSMProxy* representation = controller->Show(source, ControlPointsPort, viewProxy);
  if (!representation)
  {
    return;
  }
  vtkSMPVRepresentationProxy::SetScalarColoring(representation, "RoleColor", vtkDataObject::POINT);
  vtkSMPVRepresentationProxy::SetScalarBarVisibility(representation, viewProxy, false);
  vtkSMPropertyHelper(representation, "MapScalars").Set(0); // RoleColor holds the colours themselves
  vtkSMPropertyHelper(representation, "Representation").Set("Surface");
  vtkSMPropertyHelper(representation, "PointSize").Set(14.0);
  vtkSMPropertyHelper(representation, "LineWidth").Set(2.0);
  vtkSMPropertyHelper(representation, "RenderPointsAsSpheres").Set(1);
  representation->UpdateVTKObjects();
  view->render();
}

void pqCenterlinePointPropertyWidget::refreshControlPoints()
{
  if (this->Dragging)
  {
    // Every motion of a live drag updates the pipeline: the panel catches up when the drag ends,
    // and the view renders once per motion (the handle's own render).
    return;
  }
  this->ControlPoints.update(this->proxy(), this->ControlPointsProperty);
  if (this->DragPathProperty && !this->Dragging)
  {
    const std::vector<double> path = vtkSMPropertyHelper(this->DragPathProperty).GetDoubleArray();
    this->DragPath = QVector<double>(path.begin(), path.end());
  }

  if (this->Selected)
  {
    // Not while the pipeline reports its update: showing a port updates it again.
    QTimer::singleShot(0, this, [this]() { this->showControlPoints(this->Selected && this->isWidgetVisible()); });
  }
  if (!this->GrabProperty && !this->ControlPoints.empty())
  {
    QTimer::singleShot(0, this, &pqCenterlinePointPropertyWidget::keepOnCenterline);
  }
  if (this->ControlPoints.empty())
  {
    this->Status->setText(tr("Apply to see the control points. Press P over the view to pick a point."));
  }
  else if (this->GrabProperty)
  {
    this->Status->setText(tr("%1 control points. Drag the handle to bend the vessel live; press P (Ctrl+P: on a "
                             "mesh point) over a control point to grab it. Drag steps: %2.")
                            .arg(this->ControlPoints.points().size())
                            .arg(this->DragPath.size() / 3));
  }
  else
  {
    this->Status->setText(tr("%1 control points; orange ones are inside the region of influence. The handle "
                             "snaps onto the centerline; press P over the view to pick a point.")
                            .arg(this->ControlPoints.points().size()));
  }

  if (this->Table)
  {
    const QSignalBlocker blocker(this->Table);
    std::vector<int> extra;
    if (this->PinnedProperty)
    {
      vtkSMPropertyHelper pins(this->PinnedProperty);
      for (unsigned int k = 0; k < pins.GetNumberOfElements(); ++k)
      {
        extra.push_back(pins.GetAsInt(k));
      }
    }
    this->Table->setRowCount(this->ControlPoints.points().size());
    for (int i = 0; i < this->ControlPoints.points().size(); ++i)
    {
      const pqVesselMorphControlPoints::Point& point = this->ControlPoints.points()[i];
      const bool extraPin = std::find(extra.begin(), extra.end(), i) != extra.end();
      const bool toolPin = point.role == PinnedRole && !extraPin;
      auto* id = new QTableWidgetItem(QString::number(i));
      auto* kind = new QTableWidgetItem(point.role == HandleRole ? tr("dragged") : toolPin ? tr("junction or end") : QString());
      auto* pinned = new QTableWidgetItem();
      Qt::ItemFlags flags = Qt::ItemIsSelectable | Qt::ItemIsEnabled;
      pinned->setFlags(toolPin ? flags : flags | Qt::ItemIsUserCheckable);
      pinned->setCheckState(point.role == PinnedRole ? Qt::Checked : Qt::Unchecked);
      if (toolPin)
      {
        pinned->setToolTip(tr("Pinned by Pin Junctions or Pin Endpoints."));
      }
      this->Table->setItem(i, 0, id);
      this->Table->setItem(i, 1, kind);
      this->Table->setItem(i, 2, pinned);
    }
  }
}

void pqCenterlinePointPropertyWidget::keepOnCenterline()
{
  if (!this->Dragging)
  {
    this->ControlPoints.keepOnCenterline(this->Source, this->TargetProperty);
  }
}

void pqCenterlinePointPropertyWidget::setHandle(const std::array<double, 3>& p)
{
  vtkSMProxy* handle = this->widgetProxy();
  vtkSMPropertyHelper(handle, "WorldPosition").Set(p.data(), 3);
  handle->UpdateVTKObjects();
  Q_EMIT this->changeAvailable();
  this->render();
}

void pqCenterlinePointPropertyWidget::pick(double x, double y, double z)
{
  const std::array<double, 3> picked = { x, y, z };
  if (!this->GrabProperty)
  {
    this->setHandle(this->ControlPoints.empty() ? picked : this->ControlPoints.onCenterline(picked));
    return;
  }
  const int nearest = this->ControlPoints.nearestUnpinned(picked);
  if (nearest >= 0)
  {
    this->grab(nearest);
  }
}

void pqCenterlinePointPropertyWidget::rowActivated(int row, int)
{
  if (row >= 0 && row < this->ControlPoints.points().size() && this->ControlPoints.points()[row].role != PinnedRole)
  {
    this->grab(row);
  }
}

void pqCenterlinePointPropertyWidget::grab(int controlPoint)
{
  if (this->ControlPoints.points()[controlPoint].role == HandleRole)
  {
    return; // already the dragged one: keep its drag
  }
  // A new grab starts a new drag from the rest shape; chain another Tortuosity to keep this one.
  const std::array<double, 3>& rest = this->ControlPoints.points()[controlPoint].rest;
  SCOPED_UNDO_SET(tr("Grab Control Point"));
  SM_SCOPED_TRACE(PropertiesModified).arg("proxy", this->proxy());
  vtkSMPropertyHelper(this->GrabProperty).Set(rest.data(), 3);
  this->DragPath.clear();
  this->pushAndUpdate();
  vtkSMPropertyHelper(this->widgetProxy(), "WorldPosition").Set(rest.data(), 3);
  this->widgetProxy()->UpdateVTKObjects();
  pqApplicationCore::instance()->render();
}

void pqCenterlinePointPropertyWidget::pushAndUpdate()
{
  vtkSMProxy* smproxy = this->proxy();
  vtkSMPropertyHelper path(this->DragPathProperty);
  path.SetNumberOfElements(static_cast<unsigned int>(this->DragPath.size()));
  if (!this->DragPath.empty())
  {
    path.Set(this->DragPath.data(), static_cast<unsigned int>(this->DragPath.size()));
  }
  std::array<double, 3> target;
  if (this->DragPath.size() >= 3)
  {
    std::copy(this->DragPath.end() - 3, this->DragPath.end(), target.begin());
  }
  else
  {
    vtkSMPropertyHelper(this->GrabProperty).Get(target.data(), 3);
  }
  vtkSMPropertyHelper(this->TargetProperty).Set(target.data(), 3);
  smproxy->UpdateVTKObjects();
  if (this->Source)
  {
    this->Source->updatePipeline();
    // Keep the panel's Apply button quiet: these values are applied already.
    this->Source->setModifiedState(pqProxy::UNMODIFIED);
  }
}

void pqCenterlinePointPropertyWidget::beginDrag()
{
  this->Dragging = this->dragsLive();
  if (this->Dragging)
  {
    BEGIN_UNDO_SET(tr("Drag Control Point"));
    this->setDragQuality(true);
  }
}

void pqCenterlinePointPropertyWidget::setDragQuality(bool dragging)
{
  // FXAA costs a third of every frame with software OpenGL: the frames of a live drag go
  // without it, and the frame that ends the drag has it again.
  if (pqView* view = this->view())
  {
    SCOPED_UNDO_EXCLUDE();
    suspendViewSetting(view->getViewProxy(), "UseFXAA", dragging, this->FXAAOff);
  }
}

void pqCenterlinePointPropertyWidget::dragMotion()
{
  if (!this->Dragging)
  {
    return;
  }
  // Where the handle is now (its WorldPosition property follows only after this motion).
  vtkSMProxy* handle = this->widgetProxy();
  handle->UpdatePropertyInformation();
  double position[3];
  vtkSMPropertyHelper(handle, "WorldPositionInfo").Get(position, 3);
  this->DragPath.append(position[0]);
  this->DragPath.append(position[1]);
  this->DragPath.append(position[2]);
  this->pushAndUpdate();
  // The handle widget renders right after this motion: let it show the new shape.
  if (pqView* view = this->view())
  {
    view->getViewProxy()->Update();
  }
}

void pqCenterlinePointPropertyWidget::endDrag()
{
  if (!this->Dragging)
  {
    if (!this->GrabProperty && !this->ControlPoints.empty())
    {
      std::array<double, 3> position;
      vtkSMPropertyHelper(this->widgetProxy(), "WorldPosition").Get(position.data(), 3);
      this->setHandle(this->ControlPoints.onCenterline(position));
    }
    return;
  }
  this->Dragging = false;
  this->setDragQuality(false);
  {
    // One trace entry per drag, with the whole recorded path.
    SM_SCOPED_TRACE(PropertiesModified).arg("proxy", this->proxy());
    for (vtkSMProperty* property : { this->GrabProperty, this->DragPathProperty, this->TargetProperty })
    {
      property->Modified();
    }
  }
  END_UNDO_SET();
  if (this->Source)
  {
    this->Source->setModifiedState(pqProxy::UNMODIFIED); // the handle's own link marked it
  }
  this->refreshControlPoints();
  pqApplicationCore::instance()->render(); // every view, the 0D chart included
}

void pqCenterlinePointPropertyWidget::pinToggled(int row, int column)
{
  if (column != 2 || !this->PinnedProperty || row < 0 || row >= this->ControlPoints.points().size())
  {
    return;
  }
  const bool pin = this->Table->item(row, column)->checkState() == Qt::Checked;
  vtkSMPropertyHelper pins(this->PinnedProperty);
  std::vector<int> ids;
  for (unsigned int k = 0; k < pins.GetNumberOfElements(); ++k)
  {
    if (pins.GetAsInt(k) != row)
    {
      ids.push_back(pins.GetAsInt(k));
    }
  }
  if (pin)
  {
    ids.push_back(row);
  }
  std::sort(ids.begin(), ids.end());
  {
    SCOPED_UNDO_SET(pin ? tr("Pin Control Point") : tr("Unpin Control Point"));
    SM_SCOPED_TRACE(PropertiesModified).arg("proxy", this->proxy());
    pins.SetNumberOfElements(static_cast<unsigned int>(ids.size()));
    if (!ids.empty())
    {
      pins.Set(ids.data(), static_cast<unsigned int>(ids.size()));
    }
    if (this->isApplied())
    {
      this->pushAndUpdate();
    }
    else
    {
      Q_EMIT this->changeAvailable();
    }
  }
  pqApplicationCore::instance()->render();
}
