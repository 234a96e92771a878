#ifndef vesselmorph_Skinning_h
#define vesselmorph_Skinning_h

#include "SurfaceBinding.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace vesselmorph
{
/** @brief A bone's rigid motion: x -> rotation * (x - rest) + position. */
struct BoneTransform
{
  Eigen::Vector3d rest = Eigen::Vector3d::Zero();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d apply(const Eigen::Vector3d& x) const { return rotation * (x - rest) + position; }
  /** At rest: the identity, exactly. */
  bool still() const { return position == rest && rotation == Eigen::Matrix3d::Identity(); }
};

/**
 * @brief The bones and weights of every vertex (a vertex's weights sum to 1), up to `stride`
 * per vertex in flat arrays: a few bytes per bone, not two allocations per vertex.
 */
struct VertexWeights
{
  int stride = 0;
  HugeVector<std::uint8_t> counts; // bones of each vertex
  HugeVector<int> bones;           // stride per vertex
  HugeVector<double> weights;      // stride per vertex
  size_t size() const { return counts.size(); }
  int count(size_t vertex) const { return counts[vertex]; }
  int bone(size_t vertex, int k) const { return bones[vertex * stride + k]; }
  double weight(size_t vertex, int k) const { return weights[vertex * stride + k]; }
};

enum class SkinningMethod
{
  LinearBlend = 0,
  DualQuaternion = 1
};

/**
 * Weights of every surface vertex: its `bonesPerVertex` nearest control points of its own
 * branch (the branch's end nodes included), weighted by (1/d)^exponent less the weight of the
 * next-nearest bone (so weights vary continuously along the vessel) and normalised, with d
 * the arc-length distance from the vertex's projection to the bone, floored smoothly at half
 * the lumen radius (d = hypot(ds, r/2)); a cap vertex takes the single control point of the
 * end its cap closes, so the cap moves rigidly.
 */
VertexWeights skinningWeights(const VesselTree& tree, const SurfaceBinding& binding,
  ArrayView<Eigen::Vector3d> points, int bonesPerVertex, double exponent);

/**
 * New vertex positions by linear blend or dual-quaternion skinning (Kavan et al. 2008); a
 * vertex whose bones are all still keeps its position to the bit. `storage`: a vector whose
 * memory the result reuses (an earlier result), or none.
 */
HugeVector<Eigen::Vector3d> skin(ArrayView<Eigen::Vector3d> points, const VertexWeights& weights,
  const std::vector<BoneTransform>& bones, SkinningMethod method, HugeVector<Eigen::Vector3d> storage = {});
}

#endif
