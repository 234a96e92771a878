#include "vtkAneurysmFilter.h"

#include "LumenMorphs.h"
#include "vtkVesselMorphConversion.h"
#include "vtkVesselMorphModel.h"

#include "vtkObjectFactory.h"

#include <limits>

vtkStandardNewMacro(vtkAneurysmFilter);

/**
 * The outward wall normals of one model, kept while only the parameters change; the wall's
 * distance from the last centre (kept while Height, Radius or Exponent change); the band of
 * vertices the last centre, radius and exponent reach (kept while only Height changes).
 */
struct vtkAneurysmWall
{
  unsigned long Generation = 0;
  vesselmorph::HugeVector<vesselmorph::Vec3> OutwardNormals;
  vesselmorph::Vec3 NearestFrom = vesselmorph::Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  double Nearest = 0.0;
  vesselmorph::Vec3 BandCenter = vesselmorph::Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  double BandRadius = 0.0, BandExponent = 0.0;
  vesselmorph::AneurysmBand Band;
};

vtkAneurysmFilter::vtkAneurysmFilter() = default;
vtkAneurysmFilter::~vtkAneurysmFilter() = default;

void vtkAneurysmFilter::MorphSurface(const vtkVesselMorphModel& model, vtkVesselMorphResult& result)
{
  vesselmorph::AneurysmParameters p;
  p.center = Eigen::Vector3d(this->Center[0], this->Center[1], this->Center[2]);
  p.radius = this->Radius;
  p.exponent = this->Exponent;
  p.height = this->Height;
  vesselmorph::validate(p);
  const auto where = vesselmorph::locateNearVessel(model.Tree, p.center, "Center");
  if (this->SnapToCenterline)
  {
    p.center = where.point;
  }
  if (!this->Wall || this->Wall->Generation != model.Generation)
  {
    this->Wall = std::make_unique<vtkAneurysmWall>();
    this->Wall->Generation = model.Generation;
    this->Wall->OutwardNormals = vesselmorph::outwardWallNormals(model.Tree, model.Binding, model.Mesh, *model.Pieces);
  }
  if (p.center != this->Wall->NearestFrom)
  {
    this->Wall->Nearest = vesselmorph::nearestWallDistance(model.Binding, model.Mesh, p.center, *model.Pieces);
    this->Wall->NearestFrom = p.center;
  }
  vtkAneurysmWall& wall = *this->Wall;
  if (p.center != wall.BandCenter || p.radius != wall.BandRadius || p.exponent != wall.BandExponent)
  {
    wall.Band = {}; // (its memory first; and no band is kept when the next refuses the parameters)
    wall.BandCenter = vesselmorph::Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    wall.Band = vesselmorph::aneurysmBand(model.Binding, model.Mesh, p, wall.Nearest);
    wall.BandCenter = p.center, wall.BandRadius = p.radius, wall.BandExponent = p.exponent;
  }
  result.Points = vesselmorph::applyAneurysm(model.Mesh, wall.OutwardNormals, wall.Band, p, std::move(result.Points));
  for (const auto& control : model.Tree.controlPoints())
  {
    // The control point's cross-section reaches into the sphere of influence.
    const bool reached = (control.position - p.center).norm() <= p.radius + control.radius;
    result.ControlPointRoles.push_back(reached ? vtkVesselMorphResult::IN_REGION : vtkVesselMorphResult::FREE);
  }
}

std::string vtkAneurysmFilter::FoldingAdvice() const
{
  return "lower Height or increase Radius (the bulge is steeper than the mesh resolves)";
}

void vtkAneurysmFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Center: (" << this->Center[0] << ", " << this->Center[1] << ", " << this->Center[2] << ")\n";
  os << indent << "SnapToCenterline: " << (this->SnapToCenterline ? "on" : "off") << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "Exponent: " << this->Exponent << "\n";
  os << indent << "Height: " << this->Height << "\n";
  os << indent << "Wall normals: " << (this->Wall ? "computed" : "not yet") << "\n";
  os << indent << "Band kept: " << (this->Wall ? this->Wall->Band.vertices.size() : 0) << " wall vertices\n";
}
