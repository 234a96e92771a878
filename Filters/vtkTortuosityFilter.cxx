#include "vtkTortuosityFilter.h"

#include "Tortuosity.h"
#include "vtkVesselMorphModel.h"

#include "vtkObjectFactory.h"

#include <sstream>

vtkStandardNewMacro(vtkTortuosityFilter);

/** Skinning weights of one model, kept while only the drag changes. */
struct vtkTortuosityWeights
{
  unsigned long Generation = 0;
  int BonesPerVertex = 0;
  double Exponent = 0.0;
  vesselmorph::VertexWeights Weights;
};

/** The drag simulated so far, continued while the drag path only grows (a GUI drag). */
struct vtkTortuosityDrag
{
  unsigned long Generation = 0;
  std::unique_ptr<vesselmorph::DragSimulation> Simulation;
};

vtkTortuosityFilter::vtkTortuosityFilter() = default;
vtkTortuosityFilter::~vtkTortuosityFilter() = default;

void vtkTortuosityFilter::AddDragPathPosition(double x, double y, double z)
{
  this->DragPath.insert(this->DragPath.end(), { x, y, z });
  this->Modified();
}

void vtkTortuosityFilter::RemoveAllDragPathPositions()
{
  if (!this->DragPath.empty())
  {
    this->DragPath.clear();
    this->Modified();
  }
}

int vtkTortuosityFilter::GetNumberOfDragPathPositions() const
{
  return static_cast<int>(this->DragPath.size() / 3);
}

void vtkTortuosityFilter::AddPinnedPointId(int id)
{
  this->PinnedPointIds.push_back(id);
  this->Modified();
}

void vtkTortuosityFilter::RemoveAllPinnedPointIds()
{
  if (!this->PinnedPointIds.empty())
  {
    this->PinnedPointIds.clear();
    this->Modified();
  }
}

void vtkTortuosityFilter::MorphSurface(const vtkVesselMorphModel& model, vtkVesselMorphResult& result)
{
  std::ostringstream msg;
  if (!(this->Stiffness > 0.0 && this->Stiffness <= 1.0))
  {
    msg << "Stiffness must be in (0, 1] (got " << this->Stiffness << ")";
  }
  else if (!(this->Damping >= 0.0 && this->Damping <= 1.0))
  {
    msg << "Damping must be in [0, 1] (got " << this->Damping << ")";
  }
  else if (this->DragPath.empty() && this->NumberOfSteps < 1)
  {
    msg << "NumberOfSteps must be at least 1 (got " << this->NumberOfSteps << ")";
  }
  if (!msg.str().empty())
  {
    throw vesselmorph::InputError(msg.str());
  }
  const auto& tree = model.Tree;
  vesselmorph::PinOptions pins;
  pins.junctions = this->PinJunctions;
  pins.endpoints = this->PinEndpoints;
  pins.extra = this->PinnedPointIds;
  const auto pinned = vesselmorph::pinnedControlPoints(tree, pins);

  vesselmorph::DragParameters drag;
  drag.handle = vesselmorph::handleControlPoint(tree, pinned, Eigen::Vector3d(this->HandlePosition));
  const Eigen::Vector3d target(this->TargetPosition);
  if (!this->DragPath.empty())
  {
    for (size_t k = 0; k + 2 < this->DragPath.size(); k += 3)
    {
      drag.path.emplace_back(this->DragPath[k], this->DragPath[k + 1], this->DragPath[k + 2]);
    }
  }
  else
  {
    drag.path = vesselmorph::straightPath(tree.controlPoints()[drag.handle].position, target, this->NumberOfSteps);
  }
  drag.relaxationSteps = this->RelaxationSteps;
  drag.particles.iterations = this->Iterations;
  drag.particles.stiffness = this->Stiffness;
  drag.particles.damping = this->Damping;
  if (!this->Drag || this->Drag->Generation != model.Generation ||
    !this->Drag->Simulation->isFor(pinned, drag.handle, drag.particles))
  {
    this->Drag = std::make_unique<vtkTortuosityDrag>();
    this->Drag->Generation = model.Generation;
    this->Drag->Simulation = std::make_unique<vesselmorph::DragSimulation>(tree, pinned, drag.handle, drag.particles);
  }
  const auto bones = this->Drag->Simulation->follow(drag.path, drag.relaxationSteps);
  for (size_t i = 0; i < bones.size(); ++i)
  {
    result.ControlPoints.push_back(bones[i].position);
    result.ControlPointRoles.push_back(static_cast<int>(i) == drag.handle ? vtkVesselMorphResult::HANDLE
        : pinned[i]                                                   ? vtkVesselMorphResult::PINNED
                                                                      : vtkVesselMorphResult::FREE);
  }

  if (!this->Weights || this->Weights->Generation != model.Generation ||
    this->Weights->BonesPerVertex != this->BonesPerVertex || this->Weights->Exponent != this->SkinningExponent)
  {
    auto weights = std::make_unique<vtkTortuosityWeights>();
    weights->Generation = model.Generation;
    weights->BonesPerVertex = this->BonesPerVertex;
    weights->Exponent = this->SkinningExponent;
    weights->Weights = vesselmorph::skinningWeights(
      tree, model.Binding, model.Mesh.points, this->BonesPerVertex, this->SkinningExponent);
    this->Weights = std::move(weights);
  }
  result.Points = vesselmorph::skin(model.Mesh.points, this->Weights->Weights, bones,
    static_cast<vesselmorph::SkinningMethod>(this->SkinningMethod), std::move(result.Points));

  std::vector<Eigen::Vector3d> centerline;
  for (const auto& loc : tree.inputLocations())
  {
    centerline.push_back(loc.point);
  }
  result.CenterlinePoints =
    vesselmorph::moveAlongTree(tree, bones, centerline, tree.inputLocations(), result.CenterlineRotations);
  // The input points may sit a little off the merged tree: keep their offsets.
  for (size_t i = 0; i < centerline.size(); ++i)
  {
    result.CenterlinePoints[i] += result.CenterlineRotations[i] * (model.CenterlinePoints[i] - centerline[i]);
  }
}

std::string vtkTortuosityFilter::FoldingAdvice() const
{
  return "drag in more steps or less far, increase BonesPerVertex, or use dual-quaternion skinning";
}

void vtkTortuosityFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "HandlePosition: (" << this->HandlePosition[0] << ", " << this->HandlePosition[1] << ", "
     << this->HandlePosition[2] << ")\n";
  os << indent << "TargetPosition: (" << this->TargetPosition[0] << ", " << this->TargetPosition[1] << ", "
     << this->TargetPosition[2] << ")\n";
  os << indent << "NumberOfSteps: " << this->NumberOfSteps << "\n";
  os << indent << "DragPath: " << this->GetNumberOfDragPathPositions() << " positions\n";
  os << indent << "Iterations: " << this->Iterations << "\n";
  os << indent << "Stiffness: " << this->Stiffness << "\n";
  os << indent << "Damping: " << this->Damping << "\n";
  os << indent << "RelaxationSteps: " << this->RelaxationSteps << "\n";
  os << indent << "PinJunctions: " << (this->PinJunctions ? "on" : "off") << "\n";
  os << indent << "PinEndpoints: " << (this->PinEndpoints ? "on" : "off") << "\n";
  os << indent << "PinnedPointIds:";
  for (int id : this->PinnedPointIds)
  {
    os << " " << id;
  }
  os << "\n";
  os << indent << "BonesPerVertex: " << this->BonesPerVertex << "\n";
  os << indent << "SkinningExponent: " << this->SkinningExponent << "\n";
  os << indent << "SkinningMethod: " << (this->SkinningMethod == LINEAR_BLEND ? "linear blend" : "dual quaternion")
     << "\n";
}
