#include "SegmentSearch.h"

#include <algorithm>
#include <cmath>

namespace vesselmorph
{
namespace
{
constexpr int LeafSize = 16;
// Median splits keep the tree balanced: a search holds at most its depth plus one pending nodes.
constexpr int MaxPending = 64;
}

SegmentSearch::SegmentSearch(const std::vector<RadiusSegment>& segments)
{
  std::vector<Stored> stored;
  stored.reserve(segments.size());
  for (size_t i = 0; i < segments.size(); ++i)
  {
    const auto& s = segments[i];
    const Vec3 ab = s.b - s.a;
    const double length2 = ab.squaredNorm();
    stored.push_back({ s.a, ab, length2 > 0.0 ? 1.0 / length2 : 0.0, s.radiusA, s.radiusB, static_cast<int>(i) });
  }
  if (!stored.empty())
  {
    Nodes.reserve(2 * stored.size() / LeafSize + 2);
    build(stored, 0, static_cast<int>(stored.size()));
  }
  Segments = std::move(stored);
}

int SegmentSearch::build(std::vector<Stored>& segments, int begin, int end)
{
  Node node;
  node.lo = node.hi = segments[begin].a;
  node.maxRadius2 = 0.0;
  Vec3 centreLo = Vec3::Constant(std::numeric_limits<double>::infinity()), centreHi = -centreLo;
  for (int i = begin; i < end; ++i)
  {
    const auto& s = segments[i];
    const Vec3 b = s.a + s.ab;
    node.lo = node.lo.cwiseMin(s.a).cwiseMin(b);
    node.hi = node.hi.cwiseMax(s.a).cwiseMax(b);
    node.maxRadius2 = std::max({ node.maxRadius2, s.radiusA * s.radiusA, s.radiusB * s.radiusB });
    const Vec3 centre = s.a + 0.5 * s.ab;
    centreLo = centreLo.cwiseMin(centre);
    centreHi = centreHi.cwiseMax(centre);
  }
  node.inverseMaxRadius2 = 1.0 / node.maxRadius2; // infinite for zero radii: nothing there wins
  const int id = static_cast<int>(Nodes.size());
  Nodes.push_back(node);
  if (end - begin <= LeafSize)
  {
    Nodes[id].first = begin;
    Nodes[id].count = end - begin;
    return id;
  }
  // Halve along the longest extent of the segments' midpoints.
  int axis = 0;
  (centreHi - centreLo).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(segments.begin() + begin, segments.begin() + mid, segments.begin() + end,
    [axis](const Stored& x, const Stored& y) {
      const double cx = x.a[axis] + 0.5 * x.ab[axis], cy = y.a[axis] + 0.5 * y.ab[axis];
      return cx < cy || (cx == cy && x.index < y.index);
    });
  const int left = build(segments, begin, mid);
  const int right = build(segments, mid, end);
  Nodes[id].left = left;
  Nodes[id].right = right;
  return id;
}

SegmentSearch::Nearest SegmentSearch::nearest(const Vec3& q) const
{
  Nearest best;
  if (Nodes.empty())
  {
    return best;
  }
  // Scores are compared squared, d^2 / r^2; a box's bound is its distance^2 over its largest r^2.
  double bestScore2 = std::numeric_limits<double>::infinity();
  double bestDistance2 = bestScore2;
  auto bound2 = [&](const Node& node) {
    return (node.lo - q).cwiseMax(q - node.hi).cwiseMax(0.0).squaredNorm() * node.inverseMaxRadius2;
  };
  struct Pending
  {
    int node;
    double bound2;
  };
  Pending stack[MaxPending];
  int size = 0;
  stack[size++] = { 0, 0.0 };
  while (size > 0)
  {
    const Pending pending = stack[--size];
    if (pending.bound2 > bestScore2)
    {
      continue;
    }
    const Node& node = Nodes[pending.node];
    if (node.count > 0)
    {
      for (int i = node.first; i < node.first + node.count; ++i)
      {
        const Stored& s = Segments[i];
        const double t = std::clamp((q - s.a).dot(s.ab) * s.inverseLength2, 0.0, 1.0);
        const double d2 = (s.a + t * s.ab - q).squaredNorm();
        const double r = (1.0 - t) * s.radiusA + t * s.radiusB;
        const double score2 = d2 / (r * r);
        if (score2 < bestScore2 || (score2 == bestScore2 && s.index < best.segment))
        {
          bestScore2 = score2;
          bestDistance2 = d2;
          best.segment = s.index;
          best.t = t;
        }
      }
      continue;
    }
    // The nearer child last, so that it is searched first.
    Pending left{ node.left, bound2(Nodes[node.left]) }, right{ node.right, bound2(Nodes[node.right]) };
    if (left.bound2 < right.bound2)
    {
      std::swap(left, right);
    }
    for (const Pending& child : { left, right })
    {
      if (child.bound2 <= bestScore2)
      {
        stack[size++] = child;
      }
    }
  }
  best.distance = std::sqrt(bestDistance2);
  return best;
}
}
