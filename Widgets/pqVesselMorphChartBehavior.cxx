#include "pqVesselMorphChartBehavior.h"

#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <QPointer>
#include <QTimer>

#include <cstring>
#include <string>
#include <vector>

pqVesselMorphChartBehavior::pqVesselMorphChartBehavior(QObject* parentObject)
  : Superclass(parentObject)
{
}

pqVesselMorphChartBehavior::~pqVesselMorphChartBehavior() = default;

void pqVesselMorphChartBehavior::startup()
{
  this->connect(pqApplicationCore::instance()->getServerManagerModel(),
    SIGNAL(representationAdded(pqRepresentation*)), SLOT(representationAdded(pqRepresentation*)));
}

void pqVesselMorphChartBehavior::representationAdded(pqRepresentation* added)
{
  // The representation gets its input and series once Show() completes: look at it then.
  QPointer<pqRepresentation> representation(added);
  QTimer::singleShot(0, this, [this, representation]() {
    if (representation)
    {
      this->showPressures(representation);
    }
  });
}

void pqVesselMorphChartBehavior::shutdown() {}

void pqVesselMorphChartBehavior::showPressures(pqRepresentation* added)
{
  auto* representation = qobject_cast<pqDataRepresentation*>(added);
  pqPipelineSource* input = representation ? representation->getInput() : nullptr;
  vtkSMProxy* proxy = representation ? representation->getProxy() : nullptr;
  if (!input || std::strcmp(input->getProxy()->GetXMLName(), "ZeroDSimulation") != 0 ||
    !proxy->GetProperty("SeriesVisibility"))
  {
    return;
  }
  // SeriesVisibility holds (series name, visible) pairs, every series of the table listed.
  vtkSMPropertyHelper visibility(proxy, "SeriesVisibility");
  std::vector<std::string> pairs;
  for (unsigned int k = 0; k + 1 < visibility.GetNumberOfElements(); k += 2)
  {
    const std::string name = visibility.GetAsString(k);
    pairs.push_back(name);
    pairs.push_back(name.rfind("Pressure (mmHg) ", 0) == 0 ? "1" : "0");
  }
  if (pairs.empty())
  {
    return;
  }
  for (unsigned int k = 0; k < pairs.size(); ++k)
  {
    visibility.Set(k, pairs[k].c_str());
  }
  proxy->UpdateVTKObjects();
  representation->renderViewEventually();
}
