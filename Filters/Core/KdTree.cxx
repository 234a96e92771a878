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
  std::vector<std::pair<double, int>> best; // max-heap on distance
  if (k <= 0 || Root < 0)
  {
    return {};
  }
  best.reserve(k + 1);
  // Explicit stack: (node, a lower bound of the squared distance from q to its subtree).
  std::vector<std::pair<int, double>> stack;
  stack.reserve(64);
  stack.push_back({ Root, 0.0 });
  while (!stack.empty())
  {
    auto [n, bound] = stack.back();
    stack.pop_back();
    if (n < 0 || (static_cast<int>(best.size()) == k && bound >= best.front().first))
    {
      continue;
    }
    const Node& node = Nodes[n];
    const double d2 = (Points[node.point] - q).squaredNorm();
    if (static_cast<int>(best.size()) < k)
    {
      best.push_back({ d2, node.point });
      std::push_heap(best.begin(), best.end());
    }
    else if (d2 < best.front().first)
    {
      std::pop_heap(best.begin(), best.end());
      best.back() = { d2, node.point };
      std::push_heap(best.begin(), best.end());
    }
    const double diff = q[node.axis] - Points[node.point][node.axis];
    const int nearSide = diff < 0 ? node.left : node.right;
    const int farSide = diff < 0 ? node.right : node.left;
    for (const int side : { farSide, nearSide })
    {
      if (side >= 0)
      {
        stack.push_back({ side, std::max(bound, boxDistance2(q, side)) });
      }
    }
  }
  std::sort_heap(best.begin(), best.end());
  std::vector<int> result;
  result.reserve(best.size());
  for (const auto& entry : best)
  {
    result.push_back(entry.second);
  }
  return result;
}

double KdTree::boxDistance2(const Vec3& q, int n) const
{
  const Node& node = Nodes[n];
  return (node.lo - q).cwiseMax(q - node.hi).cwiseMax(0.0).squaredNorm();
}

int KdTree::nearest(const Vec3& q) const
{
  const auto ids = nearest(q, 1);
  return ids.empty() ? -1 : ids.front();
}
}
