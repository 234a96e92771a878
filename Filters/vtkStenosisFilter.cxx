#include "vtkStenosisFilter.h"

#include "LumenMorphs.h"
#include "vtkVesselMorphModel.h"

#include "vtkObjectFactory.h"

#include <sstream>

vtkStandardNewMacro(vtkStenosisFilter);

void vtkStenosisFilter::MorphSurface(const vtkVesselMorphModel& model, vtkVesselMorphResult& result)
{
  const Eigen::Vector3d center(this->Center[0], this->Center[1], this->Center[2]);
  if (!center.allFinite())
  {
    throw vesselmorph::InputError("Center is not finite");
  }
  const auto where = model.Tree.closestPoint(center);
  const double radius = model.Tree.radius(where.branch, where.s);
  if (where.distance > 3.0 * radius)
  {
    std::ostringstream msg;
    msg << "Center is " << where.distance << " from the nearest centerline point, more than three lumen radii ("
        << radius << "): place it on or inside the vessel";
    throw vesselmorph::InputError(msg.str());
  }
  vesselmorph::StenosisParameters p;
  p.center = { where.branch, where.s };
  p.areaReduction = this->AreaReduction;
  p.width = this->Width;
  p.profile = static_cast<vesselmorph::StenosisProfile>(this->Profile);
  result.Points = vesselmorph::applyStenosis(model.Tree, model.Binding, model.Mesh, p);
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
