#ifndef vesselmorph_KdTree_h
#define vesselmorph_KdTree_h

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace vesselmorph
{
using Vec3 = Eigen::Vector3d;

/**
 * @class KdTree
 * @brief Static 3D k-d tree over a point set, for k-nearest-neighbour queries.
 *
 * Built once (O(n log n)); queries are read-only and safe from many threads. Subtrees are
 * pruned by their bounding boxes, not just their splitting planes: queries far from nearly
 * collinear points (a vessel wall around its centerline samples) then stay logarithmic.
 */
class KdTree
{
public:
  KdTree() = default;
  explicit KdTree(std::vector<Vec3> points);

  /** Indices of the (up to) k points nearest to q, nearest first. */
  std::vector<int> nearest(const Vec3& q, int k) const;
  /**
   * The same into the caller's arrays of k entries (no allocation): indices and squared
   * distances, nearest first (ties by index). Returns how many were found.
   */
  int nearest(const Vec3& q, int k, int* ids, double* distances2) const;
  /** Index of the point nearest to q, or -1 when the tree is empty. */
  int nearest(const Vec3& q) const;

  const std::vector<Vec3>& points() const { return Points; }
  bool empty() const { return Points.empty(); }

private:
  struct Node
  {
    int point = -1; // index into Points
    int axis = 0;
    int left = -1, right = -1;
    Vec3 lo, hi; // bounding box of the subtree's points
  };
  /** Squared distance from q to node n's bounding box (0 inside). */
  double boxDistance2(const Vec3& q, int n) const;
  void search(int n, double bound, const Vec3& q, int k, int& found, int* ids, double* distances2) const;
  int build(std::vector<int>& ids, int begin, int end, int depth);

  std::vector<Vec3> Points;
  std::vector<Node> Nodes;
  int Root = -1;
};
}

#endif
