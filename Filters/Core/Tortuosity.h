#ifndef vesselmorph_Tortuosity_h
#define vesselmorph_Tortuosity_h

#include "OrientedParticles.h"
#include "Skinning.h"

#include <vector>

namespace vesselmorph
{
/** @brief Which control points never move. */
struct PinOptions
{
  bool junctions = true;
  bool endpoints = true;
  std::vector<int> extra; // control-point ids
};

std::vector<bool> pinnedControlPoints(const VesselTree& tree, const PinOptions& options);

/**
 * The unpinned control point a drag grabs: the nearest one to `grab`. Throws InputError when
 * every point is pinned, or when `grab` is on a pinned point (nearer to it than half the
 * spacing) — dragging it would silently move another one.
 */
int handleControlPoint(const VesselTree& tree, const std::vector<bool>& pinned, const Eigen::Vector3d& grab);

/** @brief A drag: the handle follows `path` (one time step per position), then relaxes. */
struct DragParameters
{
  int handle = -1;
  std::vector<Eigen::Vector3d> path;
  int relaxationSteps = 20;
  ParticleParameters particles;
};

/** Straight path from `from` to `to` in `steps` equal increments (the last one is `to`). */
std::vector<Eigen::Vector3d> straightPath(const Eigen::Vector3d& from, const Eigen::Vector3d& to, int steps);

/**
 * @class DragSimulation
 * @brief An oriented-particles drag that continues: a path that extends the one followed so far
 * costs only its new steps (a GUI drag adds one position per mouse motion), with the same result
 * as following the whole path from rest.
 */
class DragSimulation
{
public:
  DragSimulation(const VesselTree& tree, std::vector<bool> pinned, int handle, const ParticleParameters& particles);

  /** Whether this simulation is the one for these pins, handle and parameters. */
  bool isFor(const std::vector<bool>& pinned, int handle, const ParticleParameters& particles) const;

  /**
   * Every control point's bone transform after the handle followed `path` (one time step per
   * position) and then `relaxationSteps` steps held at its end. Throws InputError for an empty
   * path or a non-finite position.
   */
  std::vector<BoneTransform> follow(const std::vector<Eigen::Vector3d>& path, int relaxationSteps);

private:
  const VesselTree& Tree;
  std::vector<bool> Pinned;
  int Handle;
  ParticleParameters Parameters;
  OrientedParticles AtRest;
  OrientedParticles Particles; // after the steps of Followed
  std::vector<Eigen::Vector3d> Followed;
};

/** Runs the oriented-particles drag from rest; returns every control point's bone transform. */
std::vector<BoneTransform> simulateDrag(const VesselTree& tree, const std::vector<bool>& pinned,
  const DragParameters& drag);

/**
 * Moves points that lie on the tree (e.g. the input centerline points, at their locations) with
 * the bones of their branch, interpolated linearly in arc length between the two control
 * points around them; `rotations` receives the nearer bone's rotation for direction arrays.
 */
std::vector<Eigen::Vector3d> moveAlongTree(const VesselTree& tree, const std::vector<BoneTransform>& bones,
  const std::vector<Eigen::Vector3d>& points, const std::vector<TreeLocation>& where,
  std::vector<Eigen::Matrix3d>& rotations);
}

#endif
