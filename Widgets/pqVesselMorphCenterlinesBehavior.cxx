#include "pqVesselMorphCenterlinesBehavior.h"

#include "pqApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqServerManagerModel.h"
#include "vtkPVXMLElement.h"
#include "vtkSMInputProperty.h"
#include "vtkSMOutputPort.h"
#include "vtkSMSourceProxy.h"

#include <cstring>

pqVesselMorphCenterlinesBehavior::pqVesselMorphCenterlinesBehavior(QObject* parentObject)
  : Superclass(parentObject)
{
}

pqVesselMorphCenterlinesBehavior::~pqVesselMorphCenterlinesBehavior() = default;

void pqVesselMorphCenterlinesBehavior::startup()
{
  this->connect(pqApplicationCore::instance()->getServerManagerModel(), SIGNAL(sourceAdded(pqPipelineSource*)),
    SLOT(connectCenterlines(pqPipelineSource*)));
}

void pqVesselMorphCenterlinesBehavior::shutdown() {}

void pqVesselMorphCenterlinesBehavior::connectCenterlines(pqPipelineSource* source)
{
  vtkSMProxy* tool = source->getProxy();
  auto* input = vtkSMInputProperty::SafeDownCast(tool->GetProperty("Input"));
  auto* producer = input && input->GetNumberOfProxies() == 1 ? vtkSMSourceProxy::SafeDownCast(input->GetProxy(0)) : nullptr;
  if (!producer)
  {
    return;
  }
  bool changed = false;
  for (const char* name : { "Input", "Centerlines" })
  {
    auto* property = vtkSMInputProperty::SafeDownCast(tool->GetProperty(name));
    vtkPVXMLElement* hints = property ? property->GetHints() : nullptr;
    vtkPVXMLElement* wanted = hints ? hints->FindNestedElementByName("VesselMorphPort") : nullptr;
    const char* portName = wanted ? wanted->GetAttribute("name") : nullptr;
    if (!portName)
    {
      continue;
    }
    for (unsigned int port = 0; port < producer->GetNumberOfOutputPorts(); ++port)
    {
      const char* candidate = producer->GetOutputPortName(port);
      const bool connected = property->GetNumberOfProxies() == 1 && property->GetProxy(0) == producer &&
        property->GetOutputPortForConnection(0) == port;
      if (candidate && std::strcmp(candidate, portName) == 0 && !connected)
      {
        property->RemoveAllProxies();
        property->AddInputConnection(producer, port);
        changed = true;
        break;
      }
    }
  }
  if (changed)
  {
    // Defaults that depend on the inputs (e.g. a handle in the middle of the centerlines).
    tool->ResetPropertiesToDomainDefaults();
    tool->UpdateVTKObjects();
  }
}
