#include "vtkStenosisFilter.h"

#include "LumenMorphs.h"
#include "vtkVesselMorphConversion.h"
#include "vtkVesselMorphModel.h"

#include "vtkObjectFactory.h"


vtkStandardNewMacro(vtkStenosisFilter);

/** The band of one model's wall the last centre, width and profile reach (kept while only AreaReduction changes). */
struct vtkStenosisReach
{
  unsigned long Generation = 0;
  vesselmorph::TreePoint Center;
  double Width = 0.0;
  vesselmorph::StenosisProfile Profile = vesselmorph::StenosisProfile::Gaussian;
  vesselmorph::StenosisBand Band;
};

vtkStenosisFilter::vtkStenosisFilter() = default;
vtkStenosisFilter::~vtkStenosisFilter() = default;

void vtkStenosisFilter::MorphSurface(const vtkVesselMorphModel& model, vtkVesselMorphResult& result)
{
  const auto where = vesselmorph::locateNearVessel(model.Tree, Eigen::Vector3d(this->Center), "Center");
  vesselmorph::StenosisParameters p;
  p.center = { where.branch, where.s };
  p.areaReduction = this->AreaReduction;
  p.width = this->Width;
  p.profile = static_cast<vesselmorph::StenosisProfile>(this->Profile);
  vesselmorph::validate(p);
  if (!this->Reach || this->Reach->Generation != model.Generation || this->Reach->Center.branch != p.center.branch ||
    this->Reach->Center.s != p.center.s || this->Reach->Width != p.width || this->Reach->Profile != p.profile)
  {
    this->Reach.reset(); // (its memory first)
    auto reach = std::make_unique<vtkStenosisReach>();
    reach->Band = vesselmorph::stenosisBand(model.Tree, model.Binding, model.Mesh, p);
    reach->Generation = model.Generation, reach->Center = p.center, reach->Width = p.width, reach->Profile = p.profile;
    this->Reach = std::move(reach);
  }
  result.Points = vesselmorph::applyStenosis(model.Mesh, this->Reach->Band, p, std::move(result.Points));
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
  os << indent << "Band kept: ";
  if (this->Reach)
  {
    os << this->Reach->Band.vertices.size() << " wall vertices\n";
  }
  else
  {
    os << "none yet\n";
  }
}
