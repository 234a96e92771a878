#include "SimVascularCenterlines.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

namespace vesselmorph
{
namespace
{
/** Is a point inside the lumen of one of the branches meeting at a junction, other than `self`? */
bool insideOtherLumen(const VesselTree& tree, const Vec3& q, const std::vector<int>& meeting, int self)
{
  for (int other : meeting)
  {
    if (other == self)
    {
      continue;
    }
    const TreeLocation near = tree.closestPointOnBranch(q, other);
    if (near.distance <= tree.radius(other, near.s))
    {
      return true;
    }
  }
  return false;
}

/** Junction-region length on `branch` from its end at `node` (the start when atStart). */
double regionLength(const VesselTree& tree, int node, int branch, bool atStart)
{
  const auto& meeting = tree.nodes()[node].branches;
  const double L = tree.branches()[branch].length();
  const double limit = 0.45 * L;
  auto place = [&](double u) { return tree.position(branch, atStart ? u : L - u); };
  // Steps of a twentieth of the smallest radius at the junction, then bisection to the exit.
  double smallest = std::numeric_limits<double>::infinity();
  for (int b : meeting)
  {
    const auto& other = tree.branches()[b];
    smallest = std::min(smallest, tree.radius(b, other.startNode == node ? 0.0 : other.length()));
  }
  const double step = std::max(0.05 * smallest, 1e-6 * L);
  double inside = 0.0;
  for (double u = step; u < limit; u += step)
  {
    if (insideOtherLumen(tree, place(u), meeting, branch))
    {
      inside = u;
      continue;
    }
    double outside = u;
    for (int k = 0; k < 30; ++k)
    {
      const double mid = 0.5 * (inside + outside);
      (insideOtherLumen(tree, place(mid), meeting, branch) ? inside : outside) = mid;
    }
    return outside;
  }
  return limit;
}
}

std::vector<std::pair<double, double>> junctionExtents(const VesselTree& tree)
{
  const auto& branches = tree.branches();
  std::vector<std::pair<double, double>> extents(branches.size(), { 0.0, 0.0 });
  for (size_t b = 0; b < branches.size(); ++b)
  {
    const int id = static_cast<int>(b);
    if (tree.nodes()[branches[b].startNode].isJunction())
    {
      extents[b].first = regionLength(tree, branches[b].startNode, id, true);
    }
    if (tree.nodes()[branches[b].endNode].isJunction())
    {
      extents[b].second = regionLength(tree, branches[b].endNode, id, false);
    }
  }
  return extents;
}

std::vector<int> outletsInInputOrder(const VesselTree& tree, const std::vector<std::pair<Vec3, int>>& lineEnds)
{
  std::vector<int> outlets;
  for (size_t n = 0; n < tree.nodes().size(); ++n)
  {
    if (tree.nodes()[n].isEnd() && static_cast<int>(n) != tree.inletNode())
    {
      outlets.push_back(static_cast<int>(n));
    }
  }
  std::vector<int> key(tree.nodes().size(), 0);
  for (int node : outlets)
  {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [end, lineKey] : lineEnds)
    {
      const double d = (end - tree.nodes()[node].position).norm();
      if (d < best)
      {
        best = d;
        key[node] = lineKey;
      }
    }
  }
  std::stable_sort(outlets.begin(), outlets.end(), [&](int a, int b) { return key[a] < key[b]; });
  return outlets;
}

SimVascularCenterlines toSimVascularCenterlines(const VesselTree& tree, const std::vector<int>& outlets)
{
  const auto& branches = tree.branches();
  const auto& nodes = tree.nodes();
  std::vector<int> sorted = outlets, expected;
  for (size_t n = 0; n < nodes.size(); ++n)
  {
    if (nodes[n].isEnd() && static_cast<int>(n) != tree.inletNode())
    {
      expected.push_back(static_cast<int>(n));
    }
  }
  std::sort(sorted.begin(), sorted.end());
  if (sorted != expected)
  {
    throw InputError("the outlet order must list each of the tree's " + std::to_string(expected.size()) +
      " outlets once");
  }

  std::vector<int> inflow(nodes.size(), -1); // one per node but the inlet: the tree is oriented
  for (size_t b = 0; b < branches.size(); ++b)
  {
    inflow[branches[b].endNode] = static_cast<int>(b);
  }
  const auto extents = junctionExtents(tree);

  // Paths: a branch is on the path of every outlet downstream of it.
  SimVascularCenterlines out;
  out.numberOfPaths = static_cast<int>(outlets.size());
  std::vector<std::vector<std::uint8_t>> onPath(branches.size(), std::vector<std::uint8_t>(outlets.size(), 0));
  for (size_t k = 0; k < outlets.size(); ++k)
  {
    for (int b = inflow[outlets[k]]; b >= 0; b = branches[b].parent)
    {
      onPath[b][k] = 1;
    }
  }

  // Numbering as SimVascular's: the branches of path 0 from the inlet out, then those that path 1
  // adds, and so on; each junction region after its inflow branch.
  std::vector<std::pair<int, int>> key(branches.size()); // (first path, depth)
  for (size_t b = 0; b < branches.size(); ++b)
  {
    key[b].first = static_cast<int>(std::find(onPath[b].begin(), onPath[b].end(), 1) - onPath[b].begin());
    for (int p = branches[b].parent; p >= 0; p = branches[p].parent)
    {
      ++key[b].second;
    }
  }
  std::vector<int> order(branches.size()), number(branches.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  std::vector<int> region(nodes.size(), -1);
  int regions = 0;
  for (size_t k = 0; k < order.size(); ++k)
  {
    number[order[k]] = static_cast<int>(k);
    if (nodes[branches[order[k]].endNode].isJunction())
    {
      region[branches[order[k]].endNode] = regions++;
    }
  }

  std::vector<std::int64_t> nodePoint(nodes.size(), -1);
  auto addPoint = [&](int b, double s, int node) {
    const Branch& branch = branches[b];
    const double L = branch.length();
    const double start = extents[b].first, end = L - extents[b].second;
    out.where.push_back({ b, s });
    out.points.push_back(node >= 0 ? nodes[node].position : tree.position(b, s));
    out.radius.push_back(tree.radius(b, s));
    out.centerlineId.insert(out.centerlineId.end(), onPath[b].begin(), onPath[b].end());
    const int startRegion = region[branch.startNode], endRegion = region[branch.endNode];
    if (startRegion >= 0 && (node == branch.startNode || s < start))
    {
      // Inside the region at the start: its length on the inflow branch, then along this one.
      out.branchId.push_back(-1);
      out.bifurcationId.push_back(startRegion);
      out.path.push_back(extents[inflow[branch.startNode]].second + s);
    }
    else if (endRegion >= 0 && (node == branch.endNode || s > end))
    {
      out.branchId.push_back(-1);
      out.bifurcationId.push_back(endRegion);
      out.path.push_back(s - end);
    }
    else
    {
      out.branchId.push_back(number[b]);
      out.bifurcationId.push_back(-1);
      out.path.push_back(s - start);
    }
    return static_cast<std::int64_t>(out.points.size()) - 1;
  };

  for (size_t bi = 0; bi < branches.size(); ++bi)
  {
    const int b = static_cast<int>(bi);
    const Branch& branch = branches[b];
    const double L = branch.length();
    // Places along the branch: its own points and the region boundaries, which replace points
    // closer to them than a millionth of the branch.
    std::vector<double> cuts;
    if (extents[b].first > 0.0)
    {
      cuts.push_back(extents[b].first);
    }
    if (extents[b].second > 0.0)
    {
      cuts.push_back(L - extents[b].second);
    }
    std::vector<double> places;
    const double eps = 1e-6 * L;
    for (size_t i = 1; i + 1 < branch.arc.size(); ++i)
    {
      const double s = branch.arc[i];
      if (s > eps && s < L - eps &&
        std::none_of(cuts.begin(), cuts.end(), [&](double c) { return std::abs(c - s) <= eps; }))
      {
        places.push_back(s);
      }
    }
    places.insert(places.end(), cuts.begin(), cuts.end());
    std::sort(places.begin(), places.end());

    if (nodePoint[branch.startNode] < 0)
    {
      nodePoint[branch.startNode] = addPoint(b, 0.0, branch.startNode);
    }
    std::int64_t previous = nodePoint[branch.startNode];
    for (double s : places)
    {
      const std::int64_t id = addPoint(b, s, -1);
      out.lines.push_back({ previous, id });
      previous = id;
    }
    if (nodePoint[branch.endNode] < 0)
    {
      nodePoint[branch.endNode] = addPoint(b, L, branch.endNode);
    }
    out.lines.push_back({ previous, nodePoint[branch.endNode] });
  }
  return out;
}
}
