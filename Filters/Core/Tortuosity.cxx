#include "Tortuosity.h"

#include <algorithm>
#include <limits>
#include <sstream>
#include <utility>

namespace vesselmorph
{
std::vector<bool> pinnedControlPoints(const VesselTree& tree, const PinOptions& options)
{
  const auto& controls = tree.controlPoints();
  std::vector<bool> pinned(controls.size(), false);
  for (size_t i = 0; i < controls.size(); ++i)
  {
    pinned[i] = (options.junctions && controls[i].junction) || (options.endpoints && controls[i].endpoint);
  }
  for (int id : options.extra)
  {
    if (id < 0 || id >= static_cast<int>(controls.size()))
    {
      throw InputError("PinnedPointIds: control point " + std::to_string(id) + " does not exist (there are " +
        std::to_string(controls.size()) + ")");
    }
    pinned[id] = true;
  }
  return pinned;
}

int handleControlPoint(const VesselTree& tree, const std::vector<bool>& pinned, const Eigen::Vector3d& grab)
{
  if (!grab.allFinite())
  {
    throw InputError("HandlePosition is not finite");
  }
  const auto& controls = tree.controlPoints();
  int nearestFree = -1, nearest = -1;
  double freeDistance = std::numeric_limits<double>::infinity(), distance = freeDistance;
  for (size_t i = 0; i < controls.size(); ++i)
  {
    const double d = (controls[i].position - grab).norm();
    if (d < distance)
    {
      distance = d;
      nearest = static_cast<int>(i);
    }
    if (!pinned[i] && d < freeDistance)
    {
      freeDistance = d;
      nearestFree = static_cast<int>(i);
    }
  }
  if (nearestFree < 0)
  {
    throw InputError("every control point is pinned: nothing can move (unpin some, e.g. PinEndpoints off)");
  }
  if (distance > 3.0 * controls[nearest].radius)
  {
    std::ostringstream msg;
    msg << "HandlePosition is " << distance << " from the nearest control point, more than three lumen radii ("
        << controls[nearest].radius << "): grab the vessel on or near its centerline";
    throw InputError(msg.str());
  }
  if (nearest != nearestFree && distance < 0.5 * controls[nearest].radius && freeDistance > 2.0 * distance)
  {
    std::ostringstream msg;
    msg << "HandlePosition is on pinned control point " << nearest
        << (controls[nearest].junction ? " (a junction)" : controls[nearest].endpoint ? " (an end point)" : "")
        << ": unpin it (PinJunctions / PinEndpoints / PinnedPointIds) or grab another point";
    throw InputError(msg.str());
  }
  return nearestFree;
}

std::vector<Eigen::Vector3d> straightPath(const Eigen::Vector3d& from, const Eigen::Vector3d& to, int steps)
{
  std::vector<Eigen::Vector3d> path;
  for (int k = 1; k <= steps; ++k)
  {
    path.push_back(from + (to - from) * (static_cast<double>(k) / steps));
  }
  return path;
}

namespace
{
OrientedParticles restParticles(const VesselTree& tree, const std::vector<bool>& pinned, const ParticleParameters& p)
{
  const auto& controls = tree.controlPoints();
  std::vector<Eigen::Vector3d> rest(controls.size());
  std::vector<std::vector<int>> neighbours(controls.size());
  for (size_t i = 0; i < controls.size(); ++i)
  {
    rest[i] = controls[i].position;
    neighbours[i] = controls[i].neighbours;
  }
  return OrientedParticles(rest, neighbours, pinned, p);
}
}

DragSimulation::DragSimulation(
  const VesselTree& tree, std::vector<bool> pinned, int handle, const ParticleParameters& particles)
  : Tree(tree)
  , Pinned(std::move(pinned))
  , Handle(handle)
  , Parameters(particles)
  , AtRest(restParticles(tree, Pinned, particles))
  , Particles(AtRest)
{
}

bool DragSimulation::isFor(const std::vector<bool>& pinned, int handle, const ParticleParameters& p) const
{
  const ParticleParameters& q = this->Parameters;
  return pinned == this->Pinned && handle == this->Handle && p.iterations == q.iterations &&
    p.stiffness == q.stiffness && p.damping == q.damping && p.particleSize == q.particleSize &&
    p.sleepTolerance == q.sleepTolerance;
}

std::vector<BoneTransform> DragSimulation::follow(const std::vector<Eigen::Vector3d>& path, int relaxationSteps)
{
  if (path.empty())
  {
    throw InputError("the drag has no step: NumberOfSteps must be at least 1 (or give a DragPath)");
  }
  for (const auto& p : path)
  {
    if (!p.allFinite())
    {
      throw InputError("the drag path has a non-finite position (TargetPosition or DragPath is NaN or Inf)");
    }
  }
  const bool continues =
    path.size() >= this->Followed.size() && std::equal(this->Followed.begin(), this->Followed.end(), path.begin());
  if (!continues)
  {
    this->Particles = this->AtRest;
    this->Followed.clear();
  }
  for (size_t k = this->Followed.size(); k < path.size(); ++k)
  {
    this->Particles.step(this->Handle, path[k]);
  }
  this->Followed = path;
  OrientedParticles relaxed = this->Particles;
  for (int k = 0; k < relaxationSteps; ++k)
  {
    relaxed.step(this->Handle, path.back());
  }
  const auto& controls = this->Tree.controlPoints();
  std::vector<BoneTransform> bones(controls.size());
  for (size_t i = 0; i < controls.size(); ++i)
  {
    bones[i].rest = controls[i].position;
    bones[i].position = relaxed.positions()[i];
    // A pinned junction holds the other branches still: its bone must not turn them.
    bones[i].rotation =
      this->Pinned[i] && controls[i].junction ? Eigen::Matrix3d::Identity() : relaxed.rotations()[i];
  }
  return bones;
}

std::vector<BoneTransform> simulateDrag(const VesselTree& tree, const std::vector<bool>& pinned,
  const DragParameters& drag)
{
  return DragSimulation(tree, pinned, drag.handle, drag.particles).follow(drag.path, drag.relaxationSteps);
}

std::vector<Eigen::Vector3d> moveAlongTree(const VesselTree& tree, const std::vector<BoneTransform>& bones,
  const std::vector<Eigen::Vector3d>& points, const std::vector<TreeLocation>& where,
  std::vector<Eigen::Matrix3d>& rotations)
{
  const auto& controls = tree.controlPoints();
  std::vector<Eigen::Vector3d> moved(points.size());
  rotations.assign(points.size(), Eigen::Matrix3d::Identity());
  for (size_t i = 0; i < points.size(); ++i)
  {
    const auto& ids = tree.branchControlPoints(where[i].branch);
    const double L = tree.branches()[where[i].branch].length();
    auto arc = [&](size_t k) { return k == 0 ? 0.0 : k + 1 == ids.size() ? L : controls[ids[k]].s; };
    size_t k = 0;
    while (k + 2 < ids.size() && arc(k + 1) < where[i].s)
    {
      ++k;
    }
    const double span = arc(k + 1) - arc(k);
    const double w = span > 0.0 ? std::clamp((where[i].s - arc(k)) / span, 0.0, 1.0) : 0.0;
    const auto& a = bones[ids[k]];
    const auto& b = bones[ids[k + 1]];
    moved[i] = (1.0 - w) * a.apply(points[i]) + w * b.apply(points[i]);
    rotations[i] = w < 0.5 ? a.rotation : b.rotation;
  }
  return moved;
}
}
