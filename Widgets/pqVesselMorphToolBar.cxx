#include "pqVesselMorphToolBar.h"

#include "pqActiveObjects.h"
#include "pqFiltersMenuReaction.h"
#include "pqSourcesMenuReaction.h"

#include <QAction>
#include <QIcon>

namespace
{
struct Tool
{
  const char* group;
  const char* name;
  const char* label;
};

const Tool Tools[] = { { "sources", "IdealizedVessel", "Idealized Vessel" },
  { "filters", "VesselModel", "Vessel Model" }, { "filters", "Stenosis", "Stenosis" },
  { "filters", "Aneurysm", "Aneurysm" }, { "filters", "Tortuosity", "Tortuosity" },
  { "filters", "ZeroDSimulation", "0D Simulation" }, { "filters", "VesselQuality", "Vessel Quality" },
  { "filters", "VolumeMesh", "Volume Mesh" } };
}

pqVesselMorphToolBar::pqVesselMorphToolBar(QWidget* parentObject)
  : Superclass(tr("VesselMorph"), parentObject)
{
  this->setObjectName("VesselMorphToolBar");
  for (const Tool& tool : Tools)
  {
    QAction* action = this->addAction(QIcon(QString(":/VesselMorph/Icons/%1.svg").arg(tool.name)), tr(tool.label));
    action->setObjectName(QString("action%1").arg(tool.name));
    const QString group = tool.group;
    const QString name = tool.name;
    if (group == "sources")
    {
      QObject::connect(action, &QAction::triggered, [group, name]() { pqSourcesMenuReaction::createSource(group, name); });
      continue;
    }
    QObject::connect(action, &QAction::triggered, [group, name]() { pqFiltersMenuReaction::createFilter(group, name); });
    auto enable = [action](pqPipelineSource* source) { action->setEnabled(source != nullptr); };
    QObject::connect(&pqActiveObjects::instance(), &pqActiveObjects::sourceChanged, action, enable);
    enable(pqActiveObjects::instance().activeSource());
  }
}

pqVesselMorphToolBar::~pqVesselMorphToolBar() = default;
