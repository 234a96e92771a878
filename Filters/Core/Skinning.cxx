#include "Skinning.h"

#include "HugePages.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vesselmorph
{
VertexWeights skinningWeights(const VesselTree& tree,
  const SurfaceBinding& binding,
  ArrayView<Eigen::Vector3d> points,
  int bonesPerVertex,
  double exponent)
{
  const auto& controls = tree.controlPoints();
  const auto& vertices = binding.vertices();
  VertexWeights result;
  result.stride = std::max(1, bonesPerVertex);
  result.counts.resize(points.size());
  result.bones.resize(points.size() * result.stride);
  result.weights.resize(points.size() * result.stride);
  parallelFor(points.size(),
    [&](size_t begin, size_t end)
    {
      for (size_t i = begin; i < end; ++i)
      {
        const auto& v = vertices[i];
        int* bones = &result.bones[i * result.stride];
        double* weights = &result.weights[i * result.stride];
        if (v.cap >= 0)
        {
          const int node = binding.caps()[v.cap].node;
          const auto& ids = tree.branchControlPoints(v.branch);
          bones[0] = controls[ids.front()].node == node ? ids.front() : ids.back();
          weights[0] = 1.0;
          result.counts[i] = 1;
          continue;
        }
        // The nearest bones of the vertex's own branch (never those of a vessel that is near in
        // space), by arc length from the vertex's projection, as if the vertex sat half a radius from
        // the centerline: at a junction the vertices of every branch then follow the junction's bone,
        // and the seams between branches stay together.
        const auto& ids = tree.branchControlPoints(v.branch);
        const double L = tree.branches()[v.branch].length();
        const double offset = 0.5 * tree.radius(v.branch, v.s);
        std::vector<std::pair<double, int>> candidates;
        candidates.reserve(ids.size());
        for (size_t k = 0; k < ids.size(); ++k)
        {
          const double s = k == 0 ? 0.0 : k + 1 == ids.size() ? L : controls[ids[k]].s;
          candidates.push_back({ std::hypot(v.s - s, offset), ids[k] });
        }
        // Inverse-distance weights minus that of the next-nearest bone: a weight reaches zero just
        // where its bone leaves the nearest set, so vertices move continuously along the vessel.
        const size_t k = std::min<size_t>(static_cast<size_t>(std::max(1, bonesPerVertex)), candidates.size());
        const size_t sorted = std::min(k + 1, candidates.size());
        std::partial_sort(candidates.begin(), candidates.begin() + sorted, candidates.end());
        const double cutoff = sorted > k ? std::pow(1.0 / candidates[k].first, exponent) : 0.0;
        double sum = 0.0;
        for (size_t j = 0; j < k; ++j)
        {
          const double w = std::pow(1.0 / candidates[j].first, exponent) - cutoff;
          if (w <= 0.0)
          {
            continue;
          }
          bones[result.counts[i]] = candidates[j].second;
          weights[result.counts[i]++] = w;
          sum += w;
        }
        for (int j = 0; j < result.counts[i]; ++j)
        {
          weights[j] /= sum;
        }
      }
    });
  return result;
}

namespace
{
/** Unit dual quaternion (real, dual) of a rigid motion x -> R x + t. */
struct DualQuaternion
{
  Eigen::Quaterniond real;
  Eigen::Quaterniond dual;
};

DualQuaternion toDualQuaternion(const BoneTransform& bone)
{
  // x -> R (x - rest) + position  ==  R x + (position - R rest)
  const Eigen::Quaterniond r(bone.rotation);
  const Eigen::Vector3d t = bone.position - bone.rotation * bone.rest;
  const Eigen::Quaterniond tq(0.0, t.x(), t.y(), t.z());
  Eigen::Quaterniond d = tq * r;
  d.coeffs() *= 0.5;
  return { r, d };
}
}

HugeVector<Eigen::Vector3d> skin(ArrayView<Eigen::Vector3d> points, const VertexWeights& weights,
  const std::vector<BoneTransform>& bones, SkinningMethod method, HugeVector<Eigen::Vector3d> storage)
{
  HugeVector<Eigen::Vector3d> result = std::move(storage);
  result.resize(points.size()); // every point is written below
  // (A weighted sum of one point is that point only to rounding: the still parts of a large
  // tree would all count as moved.)
  std::vector<char> still(bones.size());
  std::transform(bones.begin(), bones.end(), still.begin(), [](const BoneTransform& b) { return b.still(); });
  auto stays = [&](size_t i) {
    for (int j = 0; j < weights.count(i); ++j)
    {
      if (!still[weights.bone(i, j)])
      {
        return false;
      }
    }
    return true;
  };
  if (method == SkinningMethod::LinearBlend)
  {
    parallelFor(points.size(),
      [&](size_t begin, size_t end)
      {
        for (size_t i = begin; i < end; ++i)
        {
          if (stays(i))
          {
            result[i] = points[i];
            continue;
          }
          Eigen::Vector3d x = Eigen::Vector3d::Zero();
          for (int j = 0; j < weights.count(i); ++j)
          {
            x += weights.weight(i, j) * bones[weights.bone(i, j)].apply(points[i]);
          }
          result[i] = x;
        }
      });
    return result;
  }
  std::vector<DualQuaternion> dq(bones.size());
  std::transform(bones.begin(), bones.end(), dq.begin(), toDualQuaternion);
  parallelFor(points.size(),
    [&](size_t begin, size_t end)
    {
      for (size_t i = begin; i < end; ++i)
      {
        if (stays(i))
        {
          result[i] = points[i];
          continue;
        }
        Eigen::Vector4d real = Eigen::Vector4d::Zero(), dual = Eigen::Vector4d::Zero();
        const auto& first = dq[weights.bone(i, 0)].real;
        for (int j = 0; j < weights.count(i); ++j)
        {
          const auto& q = dq[weights.bone(i, j)];
          // Blend in the hemisphere of the first bone: q and -q are the same rotation.
          const double sign = q.real.coeffs().dot(first.coeffs()) < 0.0 ? -1.0 : 1.0;
          real += sign * weights.weight(i, j) * q.real.coeffs();
          dual += sign * weights.weight(i, j) * q.dual.coeffs();
        }
        const double norm = real.norm();
        Eigen::Quaterniond r(real / norm), d(dual / norm);
        // Translation t = 2 d r*, rotation r.
        const Eigen::Quaterniond tq = d * r.conjugate();
        const Eigen::Vector3d t = 2.0 * tq.vec();
        result[i] = r * points[i] + t;
      }
    });
  return result;
}
}
