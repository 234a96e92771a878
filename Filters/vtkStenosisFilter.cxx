#include "vtkStenosisFilter.h"

#include "LumenMorphs.h"
#include "vtkVesselMorphConversion.h"
#include "vtkVesselMorphModel.h"

#include "vtkObjectFactory.h"


vtkStandardNewMacro(vtkStenosisFilter);

void vtkStenosisFilter::MorphSurface(const vtkVesselMorphModel& model, vtkVesselMorphResult& result)
{
  const auto where = vesselmorph::locateNearVessel(model.Tree, Eigen::Vector3d(this->Center), "Center");
  vesselmorph::StenosisParameters p;
  p.center = { where.branch, where.s };
  p.areaReduction = this->AreaReduction;
  p.width = this->Width;
  p.profile = static_cast<vesselmorph::StenosisProfile>(this->Profile);
  result.Points = vesselmorph::applyStenosis(model.Tree, model.Binding, model.Mesh, p, std::move(result.Points));
  const vesselmorph::TreeDistance distance(model.Tree, p.center);
  for (const auto& control : model.Tree.controlPoints())
  {
    const bool inBand = distance({ control.branch, control.s }) <= 2.0 * p.width;
    result.ControlPointRoles.push_back(inBand ? vtkVesselMorphResult::IN_REGION : vtkVesselMorphResult::FREE);
  }
}

std::string vtkStenosisFilter::FoldingAdvice() const
{
  return "lower AreaReduction or increase Width (a sharper narrowing than the mesh resolves)";
}

void vtkStenosisFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Center: (" << this->Center[0] << ", " << this->Center[1] << ", " << this->Center[2] << ")\n";
  os << indent << "AreaReduction: " << this->AreaReduction << "\n";
  os << indent << "Width: " << this->Width << "\n";
  os << indent << "Profile: " << (this->Profile == GAUSSIAN ? "Gaussian" : "Cosine") << "\n";
}
