#include "KdTree.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <utility>

namespace vesselmorph
{
KdTree::KdTree(std::vector<Vec3> points)
  : Points(std::move(points))
{
  std::vector<int> ids(Points.size());
  std::iota(ids.begin(), ids.end(), 0);
  Nodes.reserve(Points.size());
  Root = build(ids, 0, static_cast<int>(ids.size()), 0);
}

int KdTree::build(std::vector<int>& ids, int begin, int end, int depth)
{
  if (begin >= end)
  {
    return -1;
  }
  // Split on the axis of largest extent: robust for thin, curved vessels.
  Vec3 lo = Points[ids[begin]], hi = lo;
  for (int i = begin + 1; i < end; ++i)
  {
    lo = lo.cwiseMin(Points[ids[i]]);
    hi = hi.cwiseMax(Points[ids[i]]);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(ids.begin() + begin, ids.begin() + mid, ids.begin() + end,
    [&](int a, int b) { return Points[a][axis] < Points[b][axis]; });
  const int node = static_cast<int>(Nodes.size());
  Nodes.push_back({ ids[mid], axis, -1, -1, lo, hi });
  const int left = build(ids, begin, mid, depth + 1);
  const int right = build(ids, mid + 1, end, depth + 1);
  Nodes[node].left = left;
  Nodes[node].right = right;
  return node;
}

std::vector<int> KdTree::nearest(const Vec3& q, int k) const
{
  if (k <= 0)
  {
    return {};
  }
  std::vector<int> ids(k);
  std::vector<double> distances2(k);
  ids.resize(this->nearest(q, k, ids.data(), distances2.data()));
  return ids;
}

int KdTree::nearest(const Vec3& q, int k, int* ids, double* distances2) const
{
  int found = 0;
  if (k > 0 && Root >= 0)
  {
    search(Root, 0.0, q, k, found, ids, distances2);
  }
  return found;
}

void KdTree::search(int n, double bound, const Vec3& q, int k, int& found, int* ids, double* distances2) const
{
  // `bound`: a lower bound of the squared distance from q to the subtree's points.
  if (found == k && bound >= distances2[k - 1])
  {
    return;
  }
  const Node& node = Nodes[n];
  const double d2 = (Points[node.point] - q).squaredNorm();
  if (found < k || d2 < distances2[k - 1])
  {
    // Insert in order of (distance, index), dropping the farthest when full.
    int i = found < k ? found++ : k - 1;
    for (; i > 0 && (distances2[i - 1] > d2 || (distances2[i - 1] == d2 && ids[i - 1] > node.point)); --i)
    {
      distances2[i] = distances2[i - 1];
      ids[i] = ids[i - 1];
    }
    distances2[i] = d2;
    ids[i] = node.point;
  }
  const double diff = q[node.axis] - Points[node.point][node.axis];
  for (const int side : { diff < 0 ? node.left : node.right, diff < 0 ? node.right : node.left })
  {
    if (side >= 0)
    {
      search(side, std::max(bound, boxDistance2(q, side)), q, k, found, ids, distances2);
    }
  }
}

double KdTree::boxDistance2(const Vec3& q, int n) const
{
  const Node& node = Nodes[n];
  return (node.lo - q).cwiseMax(q - node.hi).cwiseMax(0.0).squaredNorm();
}

int KdTree::nearest(const Vec3& q) const
{
  int id = -1;
  double distance2;
  nearest(q, 1, &id, &distance2);
  return id;
}
}
