#include "VesselTree.h"

#include "Frames.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <sstream>
#include <string>

namespace vesselmorph
{
namespace
{
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

/** Squared distance from p to segment ab; t receives the segment parameter of the closest point. */
double segmentDistance2(const Vec3& a, const Vec3& b, const Vec3& p, double& t)
{
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

void computeArc(Branch& branch)
{
  branch.arc.assign(branch.points.size(), 0.0);
  for (size_t i = 1; i < branch.points.size(); ++i)
  {
    branch.arc[i] = branch.arc[i - 1] + (branch.points[i] - branch.points[i - 1]).norm();
  }
}

/** Arc-length weighted mean radius (NaN while unknown). */
void updateMeanRadius(Branch& branch)
{
  double sum = 0.0;
  for (size_t i = 1; i < branch.points.size(); ++i)
  {
    sum += 0.5 * (branch.radius[i - 1] + branch.radius[i]) * (branch.arc[i] - branch.arc[i - 1]);
  }
  branch.meanRadius = branch.length() > 0.0 ? sum / branch.length() : branch.radius.front();
}

/** Fills NaN radii by linear interpolation along the branch (constant beyond the known ends). */
void fillRadiusGaps(Branch& branch)
{
  std::vector<size_t> known;
  for (size_t i = 0; i < branch.radius.size(); ++i)
  {
    if (std::isfinite(branch.radius[i]))
    {
      known.push_back(i);
    }
  }
  if (known.empty())
  {
    return;
  }
  for (size_t i = 0; i < branch.radius.size(); ++i)
  {
    if (std::isfinite(branch.radius[i]))
    {
      continue;
    }
    const auto next = std::lower_bound(known.begin(), known.end(), i);
    if (next == known.begin())
    {
      branch.radius[i] = branch.radius[*next];
    }
    else if (next == known.end())
    {
      branch.radius[i] = branch.radius[known.back()];
    }
    else
    {
      const size_t a = *(next - 1), b = *next;
      const double w = (branch.arc[i] - branch.arc[a]) / std::max(branch.arc[b] - branch.arc[a], 1e-300);
      branch.radius[i] = (1 - w) * branch.radius[a] + w * branch.radius[b];
    }
  }
}

struct Hit
{
  int branch = -1;
  int segment = -1;
  double t = 0.0;
  double distance = std::numeric_limits<double>::infinity();
  Vec3 point = Vec3::Zero();
};

/** The given inlet point, else where the first path starts (VMTK's paths all start at the inlet). */
Vec3 inletPosition(const CenterlineInput& input)
{
  if (input.inlet >= 0)
  {
    return input.points[input.inlet];
  }
  const auto& firstLine =
    *std::find_if(input.lines.begin(), input.lines.end(), [](const auto& line) { return line.size() >= 2; });
  return input.points[firstLine.front()];
}

/**
 * Builds the tree: decomposes the input polylines into chains, then merges the
 * chains one at a time (longest first), keeping only the parts that leave the
 * tree built so far and attaching them where they leave.
 */
class TreeBuilder
{
public:
  TreeBuilder(const CenterlineInput& input, const TreeOptions& options)
    : Input(input)
    , Options(options)
  {
  }

  void run(std::vector<Branch>& branches, std::vector<TreeNode>& nodes)
  {
    auto chains = decompose();
    DefaultTolerance = defaultTolerance(chains);
    // Merge the chain at the inlet first, then always the chain nearest to the tree built so
    // far (the longest among equals), so pieces separated by small gaps still join up.
    const Vec3 inlet = inletPosition(Input);
    std::vector<double> lengths;
    for (const auto& chain : chains)
    {
      double length = 0.0;
      for (size_t i = 1; i < chain.size(); ++i)
      {
        length += (Input.points[chain[i]] - Input.points[chain[i - 1]]).norm();
      }
      lengths.push_back(length);
    }
    std::vector<bool> merged(chains.size(), false);
    for (size_t step = 0; step < chains.size(); ++step)
    {
      int next = -1;
      double nextGap = std::numeric_limits<double>::infinity();
      for (size_t c = 0; c < chains.size(); ++c)
      {
        if (merged[c])
        {
          continue;
        }
        const Vec3& front = Input.points[chains[c].front()];
        const Vec3& back = Input.points[chains[c].back()];
        const double gap = Branches.empty()
          ? std::min((front - inlet).norm(), (back - inlet).norm())
          : std::min(closest(front).distance, closest(back).distance);
        const bool better = gap < nextGap - 1e-12 ||
          (std::abs(gap - nextGap) <= 1e-12 && lengths[c] > lengths[next]);
        if (next < 0 || better)
        {
          next = static_cast<int>(c);
          nextGap = gap;
        }
      }
      merged[next] = true;
      merge(chains[next]);
    }
    bridgeGaps();
    branches = std::move(Branches);
    nodes = std::move(Nodes);
  }

private:
  double radiusOf(std::int64_t id) const { return Input.radius.empty() ? NaN : Input.radius[id]; }

  double tolerance(std::int64_t id) const
  {
    const double r = radiusOf(id);
    return std::isfinite(r) ? Options.overlapTolerance * r : DefaultTolerance;
  }

  /** Without radii: a few typical point spacings. */
  double defaultTolerance(const std::vector<std::vector<std::int64_t>>& chains) const
  {
    std::vector<double> steps;
    for (const auto& chain : chains)
    {
      for (size_t i = 1; i < chain.size(); ++i)
      {
        steps.push_back((Input.points[chain[i]] - Input.points[chain[i - 1]]).norm());
      }
    }
    if (steps.empty())
    {
      return 0.0;
    }
    std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
    return 3.0 * steps[steps.size() / 2];
  }

  /** Maximal chains of the point graph between points of degree other than two. */
  std::vector<std::vector<std::int64_t>> decompose() const
  {
    const size_t n = Input.points.size();
    std::vector<std::vector<std::int64_t>> adjacency(n);
    auto addEdge = [&](std::int64_t a, std::int64_t b) {
      if (a == b || std::find(adjacency[a].begin(), adjacency[a].end(), b) != adjacency[a].end())
      {
        return;
      }
      adjacency[a].push_back(b);
      adjacency[b].push_back(a);
    };
    for (const auto& line : Input.lines)
    {
      for (size_t i = 1; i < line.size(); ++i)
      {
        addEdge(line[i - 1], line[i]);
      }
    }
    std::set<std::pair<std::int64_t, std::int64_t>> used;
    auto key = [](std::int64_t a, std::int64_t b) { return std::make_pair(std::min(a, b), std::max(a, b)); };
    std::vector<std::vector<std::int64_t>> chains;
    auto walk = [&](std::int64_t from, std::int64_t next) {
      std::vector<std::int64_t> chain{ from };
      std::int64_t previous = from, current = next;
      used.insert(key(from, next));
      while (true)
      {
        chain.push_back(current);
        if (adjacency[current].size() != 2)
        {
          break;
        }
        const std::int64_t following =
          adjacency[current][0] == previous ? adjacency[current][1] : adjacency[current][0];
        if (used.count(key(current, following)))
        {
          break;
        }
        used.insert(key(current, following));
        previous = current;
        current = following;
      }
      chains.push_back(std::move(chain));
    };
    for (size_t p = 0; p < n; ++p)
    {
      if (adjacency[p].size() == 2 || adjacency[p].empty())
      {
        continue;
      }
      for (std::int64_t q : adjacency[p])
      {
        if (!used.count(key(static_cast<std::int64_t>(p), q)))
        {
          walk(static_cast<std::int64_t>(p), q);
        }
      }
    }
    for (size_t p = 0; p < n; ++p) // closed loops: every point of degree two
    {
      for (std::int64_t q : adjacency[p])
      {
        if (!used.count(key(static_cast<std::int64_t>(p), q)))
        {
          walk(static_cast<std::int64_t>(p), q);
        }
      }
    }
    return chains;
  }

  /**
   * The closest point of the branches built so far (ties to the lower branch, then segment).
   * `near`, a hit of a point close by (consecutive points of a chain), bounds the search from
   * the start: blocks beyond it cannot hold the answer.
   */
  Hit closest(const Vec3& p, const Hit& near = Hit()) const
  {
    Hit best;
    double bound = best.distance; // squared, as best.distance until the end
    if (near.branch >= 0 && near.branch < static_cast<int>(Branches.size()) && near.segment >= 0 &&
      near.segment + 1 < static_cast<int>(Branches[near.branch].points.size()))
    {
      const auto& pts = Branches[near.branch].points;
      double t;
      bound = segmentDistance2(pts[near.segment], pts[near.segment + 1], p, t);
    }
    for (const Block& block : blocks())
    {
      // (A margin for the roundings: a block is skipped only when far beyond the best.)
      if ((block.lo - p).cwiseMax(p - block.hi).cwiseMax(0.0).squaredNorm() >
        std::min(best.distance, bound) * (1.0 + 1e-9))
      {
        continue;
      }
      const auto& pts = Branches[block.branch].points;
      for (int i = block.first; i < block.end; ++i)
      {
        double t;
        const double d2 = segmentDistance2(pts[i], pts[i + 1], p, t);
        if (d2 < best.distance)
        {
          best = { block.branch, i, t, d2, pts[i] + t * (pts[i + 1] - pts[i]) };
        }
      }
    }
    best.distance = std::sqrt(best.distance);
    return best;
  }

  /** Runs of consecutive segments of a branch, in branch and segment order, with their box. */
  struct Block
  {
    Vec3 lo, hi;
    int branch, first, end; // segments [first, end)
  };
  const std::vector<Block>& blocks() const
  {
    constexpr int Run = 16;
    if (BlocksStale)
    {
      Blocks.clear();
      for (size_t b = 0; b < Branches.size(); ++b)
      {
        const auto& pts = Branches[b].points;
        for (int first = 0; first + 1 < static_cast<int>(pts.size()); first += Run)
        {
          Block block{ pts[first], pts[first], static_cast<int>(b), first,
            std::min(first + Run, static_cast<int>(pts.size()) - 1) };
          for (int i = first + 1; i <= block.end; ++i)
          {
            block.lo = block.lo.cwiseMin(pts[i]);
            block.hi = block.hi.cwiseMax(pts[i]);
          }
          Blocks.push_back(block);
        }
      }
      BlocksStale = false;
    }
    return Blocks;
  }

  int addNode(const Vec3& position)
  {
    Nodes.push_back({ position, {} });
    return static_cast<int>(Nodes.size()) - 1;
  }

  /** The node at a hit: an existing branch end when close, else a new node splitting the branch. */
  int attach(const Hit& hit, double snap)
  {
    Branch& branch = Branches[hit.branch];
    if ((hit.point - branch.points.front()).norm() <= snap)
    {
      return branch.startNode;
    }
    if ((hit.point - branch.points.back()).norm() <= snap)
    {
      return branch.endNode;
    }
    const int node = addNode(hit.point);
    const double r0 = branch.radius[hit.segment], r1 = branch.radius[hit.segment + 1];
    const double r = (1 - hit.t) * r0 + hit.t * r1;
    Branch tail;
    tail.startNode = node;
    tail.endNode = branch.endNode;
    tail.points.push_back(hit.point);
    tail.radius.push_back(r);
    tail.points.insert(tail.points.end(), branch.points.begin() + hit.segment + 1, branch.points.end());
    tail.radius.insert(tail.radius.end(), branch.radius.begin() + hit.segment + 1, branch.radius.end());
    branch.points.resize(hit.segment + 1);
    branch.radius.resize(hit.segment + 1);
    branch.points.push_back(hit.point);
    branch.radius.push_back(r);
    branch.endNode = node;
    const int tailId = static_cast<int>(Branches.size());
    auto& endBranches = Nodes[tail.endNode].branches;
    std::replace(endBranches.begin(), endBranches.end(), hit.branch, tailId);
    Nodes[node].branches = { hit.branch, tailId };
    Branches.push_back(std::move(tail)); // invalidates 'branch'
    BlocksStale = true;
    return node;
  }

  void addBranch(std::vector<Vec3> points, std::vector<double> radius, int startNode, int endNode)
  {
    Branch branch;
    branch.points = std::move(points);
    branch.radius = std::move(radius);
    branch.startNode = startNode;
    branch.endNode = endNode;
    const int id = static_cast<int>(Branches.size());
    Nodes[startNode].branches.push_back(id);
    Nodes[endNode].branches.push_back(id);
    Branches.push_back(std::move(branch));
    BlocksStale = true;
  }

  void merge(const std::vector<std::int64_t>& chain)
  {
    const int n = static_cast<int>(chain.size());
    std::vector<bool> skipped(n, false);
    while (true)
    {
      std::vector<Hit> hits(n);
      std::vector<bool> on(n);
      for (int i = 0; i < n; ++i)
      {
        hits[i] = closest(Input.points[chain[i]], i > 0 ? hits[i - 1] : Hit());
        on[i] = hits[i].distance <= tolerance(chain[i]) || skipped[i];
      }
      int a = 0;
      while (a < n && on[a])
      {
        ++a;
      }
      if (a == n)
      {
        return;
      }
      int b = a;
      while (b + 1 < n && !on[b + 1])
      {
        ++b;
      }
      // Paths part gradually: start the new branch where the distance first grows.
      while (a > 1 && hits[a - 1].distance > 0.2 * tolerance(chain[a - 1]))
      {
        --a;
      }
      while (b < n - 2 && hits[b + 1].distance > 0.2 * tolerance(chain[b + 1]))
      {
        ++b;
      }
      const bool attachStart = a > 0 && !Branches.empty();
      const bool attachEnd = b < n - 1 && !Branches.empty();
      double runLength = 0.0;
      for (int i = a; i < b; ++i)
      {
        runLength += (Input.points[chain[i + 1]] - Input.points[chain[i]]).norm();
      }
      if (attachStart && attachEnd && runLength < 2.0 * tolerance(chain[a]))
      {
        std::fill(skipped.begin() + a, skipped.begin() + b + 1, true); // a wiggle, not a branch
        continue;
      }
      std::vector<Vec3> points;
      std::vector<double> radius;
      int startNode = -1, endNode = -1;
      if (attachStart)
      {
        startNode = attach(hits[a - 1], tolerance(chain[a - 1]) + 1e-12);
        points.push_back(Nodes[startNode].position);
        radius.push_back(radiusOf(chain[a - 1]));
      }
      for (int i = a; i <= b; ++i)
      {
        points.push_back(Input.points[chain[i]]);
        radius.push_back(radiusOf(chain[i]));
      }
      if (attachEnd)
      {
        // The start attachment may have split the branch the end lies on.
        const Hit endHit = closest(Input.points[chain[b + 1]]);
        endNode = attach(endHit, tolerance(chain[b + 1]) + 1e-12);
        points.push_back(Nodes[endNode].position);
        radius.push_back(radiusOf(chain[b + 1]));
      }
      if (!attachStart)
      {
        startNode = addNode(points.front());
      }
      if (!attachEnd)
      {
        endNode = addNode(points.back());
      }
      if (points.size() < 2)
      {
        points.push_back(points.back());
        radius.push_back(radius.back());
      }
      addBranch(std::move(points), std::move(radius), startNode, endNode);
    }
  }

  /** Branch-wise connected components of the tree built so far. */
  std::vector<int> components() const
  {
    std::vector<int> component(Nodes.size(), -1);
    int count = 0;
    for (size_t start = 0; start < Nodes.size(); ++start)
    {
      if (component[start] >= 0)
      {
        continue;
      }
      std::vector<int> stack{ static_cast<int>(start) };
      component[start] = count;
      while (!stack.empty())
      {
        const int n = stack.back();
        stack.pop_back();
        for (int b : Nodes[n].branches)
        {
          for (int m : { Branches[b].startNode, Branches[b].endNode })
          {
            if (component[m] < 0)
            {
              component[m] = count;
              stack.push_back(m);
            }
          }
        }
      }
      ++count;
    }
    return component;
  }

  /**
   * Some centerlines (e.g. reconstructed from angiography) leave gaps of a few point spacings
   * between a parent's end and its daughters' starts: join each island to the inlet's part
   * through its node nearest to it, when that gap is small.
   */
  void bridgeGaps()
  {
    while (!Nodes.empty()) // no nodes: no segment of non-zero length, reported by the caller
    {
      const auto component = components();
      const int main = component[0];
      int bestNode = -1;
      Hit bestHit;
      for (size_t n = 0; n < Nodes.size(); ++n)
      {
        if (component[n] == main)
        {
          continue;
        }
        Hit hit;
        for (size_t b = 0; b < Branches.size(); ++b)
        {
          if (component[Branches[b].startNode] != main)
          {
            continue;
          }
          const auto& pts = Branches[b].points;
          for (size_t i = 0; i + 1 < pts.size(); ++i)
          {
            double t;
            const double d = std::sqrt(segmentDistance2(pts[i], pts[i + 1], Nodes[n].position, t));
            if (d < hit.distance)
            {
              hit = { static_cast<int>(b), static_cast<int>(i), t, d, pts[i] + t * (pts[i + 1] - pts[i]) };
            }
          }
        }
        if (hit.distance < bestHit.distance)
        {
          bestHit = hit;
          bestNode = static_cast<int>(n);
        }
      }
      if (bestNode < 0 || bestHit.distance > 2.5 * DefaultTolerance)
      {
        return; // connected, or too far apart to guess: reported when the tree is finalized
      }
      const int node = attach(bestHit, DefaultTolerance);
      const double r0 = Branches[bestHit.branch].radius[bestHit.segment];
      addBranch({ Nodes[node].position, Nodes[bestNode].position }, { r0, r0 }, node, bestNode);
    }
  }

  const CenterlineInput& Input;
  const TreeOptions& Options;
  double DefaultTolerance = 0.0;
  std::vector<Branch> Branches;
  std::vector<TreeNode> Nodes;
  mutable std::vector<Block> Blocks; // closest()'s, rebuilt after the branches change
  mutable bool BlocksStale = true;
};

void validate(const CenterlineInput& input)
{
  if (input.points.empty())
  {
    throw InputError("centerlines have no points");
  }
  if (std::none_of(input.lines.begin(), input.lines.end(), [](const auto& line) { return line.size() >= 2; }))
  {
    throw InputError("centerlines have no line or polyline cells (of two or more points)");
  }
  for (size_t i = 0; i < input.points.size(); ++i)
  {
    if (!input.points[i].allFinite())
    {
      std::ostringstream msg;
      msg << "centerline point " << i << " is not finite (NaN or Inf)";
      throw InputError(msg.str());
    }
  }
  const auto n = static_cast<std::int64_t>(input.points.size());
  if (input.inlet < -1 || input.inlet >= n)
  {
    throw InputError("centerline inlet point " + std::to_string(input.inlet) + " of " + std::to_string(n));
  }
  for (const auto& line : input.lines)
  {
    for (auto id : line)
    {
      if (id < 0 || id >= n)
      {
        throw InputError("centerline cell refers to point " + std::to_string(id) + " of " + std::to_string(n));
      }
    }
  }
  if (!input.radius.empty())
  {
    if (input.radius.size() != input.points.size())
    {
      throw InputError("centerline radius array has " + std::to_string(input.radius.size()) +
        " values for " + std::to_string(n) + " points");
    }
    for (size_t i = 0; i < input.radius.size(); ++i)
    {
      if (!(input.radius[i] > 0.0) || !std::isfinite(input.radius[i]))
      {
        std::ostringstream msg;
        msg << "centerline radius at point " << i << " is " << input.radius[i] << " (must be positive)";
        throw InputError(msg.str());
      }
    }
  }
}
}

VesselTree VesselTree::fromCenterlines(const CenterlineInput& input, const TreeOptions& options)
{
  validate(input);
  VesselTree tree;
  TreeBuilder(input, options).run(tree.Branches, tree.Nodes);
  double total = 0.0;
  for (auto& branch : tree.Branches)
  {
    for (size_t i = 1; i < branch.points.size(); ++i)
    {
      total += (branch.points[i] - branch.points[i - 1]).norm();
    }
  }
  if (tree.Branches.empty() || !(total > 0.0))
  {
    throw InputError("centerlines have no segment of non-zero length");
  }
  tree.finalize(input, options);
  return tree;
}

void VesselTree::finalize(const CenterlineInput& input, const TreeOptions& options)
{
  // Inlet: the branch end nearest to the given point, else to where the input says it starts.
  const Vec3 first = options.inlet ? *options.inlet : inletPosition(input);
  double bestDistance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < Nodes.size(); ++i)
  {
    const double d = (Nodes[i].position - first).norm();
    if (Nodes[i].isEnd() && d < bestDistance)
    {
      bestDistance = d;
      Inlet = static_cast<int>(i);
    }
  }
  if (Inlet < 0)
  {
    throw InputError("centerlines form a closed loop without an inlet end");
  }

  // Orient branches away from the inlet (breadth first), then join branches through nodes of
  // degree two, then renumber branches and nodes in breadth-first order.
  std::vector<int> order, parentOf(Branches.size(), -1);
  std::vector<bool> seen(Branches.size(), false);
  std::queue<std::pair<int, int>> frontier; // (node, branch arriving there)
  frontier.push({ Inlet, -1 });
  while (!frontier.empty())
  {
    auto [node, from] = frontier.front();
    frontier.pop();
    for (int b : Nodes[node].branches)
    {
      if (seen[b])
      {
        continue;
      }
      seen[b] = true;
      Branch& branch = Branches[b];
      if (branch.startNode != node)
      {
        std::reverse(branch.points.begin(), branch.points.end());
        std::reverse(branch.radius.begin(), branch.radius.end());
        std::swap(branch.startNode, branch.endNode);
      }
      parentOf[b] = from;
      order.push_back(b);
      frontier.push({ branch.endNode, b });
    }
  }
  if (order.size() != Branches.size())
  {
    throw InputError("centerlines are not connected: " + std::to_string(Branches.size() - order.size()) +
      " of " + std::to_string(Branches.size()) + " branches cannot be reached from the inlet");
  }
  std::vector<bool> absorbed(Branches.size(), false);
  for (int b : order)
  {
    if (absorbed[b])
    {
      continue;
    }
    Branch& branch = Branches[b];
    while (Nodes[branch.endNode].branches.size() == 2 && branch.endNode != Inlet)
    {
      const auto& pair = Nodes[branch.endNode].branches;
      const int next = pair[0] == b ? pair[1] : pair[0];
      if (absorbed[next] || next == b)
      {
        break;
      }
      Branch& tail = Branches[next];
      branch.points.insert(branch.points.end(), tail.points.begin() + 1, tail.points.end());
      branch.radius.insert(branch.radius.end(), tail.radius.begin() + 1, tail.radius.end());
      Nodes[branch.endNode].branches.clear();
      branch.endNode = tail.endNode;
      std::replace(Nodes[branch.endNode].branches.begin(), Nodes[branch.endNode].branches.end(), next, b);
      absorbed[next] = true;
    }
  }
  std::vector<int> newBranchId(Branches.size(), -1);
  std::vector<Branch> branches;
  for (int b : order)
  {
    if (!absorbed[b])
    {
      newBranchId[b] = static_cast<int>(branches.size());
      branches.push_back(std::move(Branches[b]));
    }
  }
  std::vector<int> newNodeId(Nodes.size(), -1);
  std::vector<TreeNode> nodes;
  auto mapNode = [&](int n) {
    if (newNodeId[n] < 0)
    {
      newNodeId[n] = static_cast<int>(nodes.size());
      nodes.push_back({ Nodes[n].position, {} });
    }
    return newNodeId[n];
  };
  mapNode(Inlet);
  for (size_t b = 0; b < branches.size(); ++b)
  {
    branches[b].startNode = mapNode(branches[b].startNode);
    branches[b].endNode = mapNode(branches[b].endNode);
    nodes[branches[b].startNode].branches.push_back(static_cast<int>(b));
    nodes[branches[b].endNode].branches.push_back(static_cast<int>(b));
  }
  for (auto& branch : branches)
  {
    branch.parent = -1;
    for (size_t other = 0; other < branches.size(); ++other)
    {
      if (branches[other].endNode == branch.startNode)
      {
        branch.parent = static_cast<int>(other);
      }
    }
  }
  Branches = std::move(branches);
  Nodes = std::move(nodes);
  Inlet = 0;

  RadiusKnown = !input.radius.empty();
  for (auto& branch : Branches)
  {
    computeArc(branch);
    fillRadiusGaps(branch);
    updateMeanRadius(branch);
  }
  rebuildSearch();
  InputLocations.clear();
  InputLocations.reserve(input.points.size());
  for (const auto& p : input.points)
  {
    InputLocations.push_back(closestPoint(p));
  }
  buildControlPoints(options);
}

int VesselTree::numberOfJunctions() const
{
  return static_cast<int>(std::count_if(Nodes.begin(), Nodes.end(), [](const TreeNode& n) { return n.isJunction(); }));
}

int VesselTree::numberOfEnds() const
{
  return static_cast<int>(std::count_if(Nodes.begin(), Nodes.end(), [](const TreeNode& n) { return n.isEnd(); }));
}

void VesselTree::rebuildSearch()
{
  std::vector<RadiusSegment> segments;
  SearchSegment.clear();
  for (size_t b = 0; b < Branches.size(); ++b)
  {
    const auto& branch = Branches[b];
    for (size_t i = 0; i + 1 < branch.points.size(); ++i)
    {
      RadiusSegment segment{ branch.points[i], branch.points[i + 1] };
      if (RadiusKnown)
      {
        segment.radiusA = branch.radius[i];
        segment.radiusB = branch.radius[i + 1];
      }
      segments.push_back(segment);
      SearchSegment.push_back({ static_cast<int>(b), static_cast<int>(i) });
    }
  }
  Search = SegmentSearch(segments);
}

TreeLocation VesselTree::closestPoint(const Vec3& p) const
{
  return location(Search.nearest(p));
}

void VesselTree::closestPoints(ArrayView<Vec3> points, const std::function<bool(size_t)>& wanted,
  const std::function<void(size_t, const TreeLocation&)>& found) const
{
  Search.nearestOfEach(points, wanted, [&](size_t i, const SegmentSearch::Nearest& nearest) { found(i, location(nearest)); });
}

TreeLocation VesselTree::location(const SegmentSearch::Nearest& nearest) const
{
  TreeLocation best;
  if (nearest.segment < 0)
  {
    return best;
  }
  const auto [b, i] = SearchSegment[nearest.segment];
  const auto& branch = Branches[b];
  const double t = nearest.t;
  best.branch = b;
  best.s = branch.arc[i] + t * (branch.arc[i + 1] - branch.arc[i]);
  best.point = branch.points[i] + t * (branch.points[i + 1] - branch.points[i]);
  best.distance = nearest.distance;
  return best;
}

TreeLocation VesselTree::closestPointOnBranch(const Vec3& p, int b) const
{
  const auto& branch = Branches.at(b);
  TreeLocation best;
  best.branch = b;
  best.distance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < branch.points.size(); ++i)
  {
    double t;
    const double d = std::sqrt(segmentDistance2(branch.points[i], branch.points[i + 1], p, t));
    if (d < best.distance)
    {
      best.distance = d;
      best.s = branch.arc[i] + t * (branch.arc[i + 1] - branch.arc[i]);
      best.point = branch.points[i] + t * (branch.points[i + 1] - branch.points[i]);
    }
  }
  return best;
}

int VesselTree::segmentAt(int b, double s, double& t) const
{
  const auto& arc = Branches[b].arc;
  if (arc.size() < 2)
  {
    t = 0.0;
    return 0;
  }
  s = std::clamp(s, 0.0, arc.back());
  // The last point at or before s: guessed from the mean spacing (centerlines are resampled
  // about evenly), then walked a few points, else found by bisection.
  const int last = static_cast<int>(arc.size()) - 2;
  int i = arc.back() > 0.0 ? std::clamp(static_cast<int>(s / arc.back() * (last + 1)), 0, last) : 0;
  for (int steps = 0; steps < 4 && i > 0 && arc[i] > s; ++steps)
  {
    --i;
  }
  for (int steps = 0; steps < 4 && i < last && arc[i + 1] <= s; ++steps)
  {
    ++i;
  }
  if ((i > 0 && arc[i] > s) || (i < last && arc[i + 1] <= s))
  {
    i = std::clamp(static_cast<int>(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin()) - 1, 0, last);
  }
  const double len = arc[i + 1] - arc[i];
  t = len > 0.0 ? (s - arc[i]) / len : 0.0;
  return i;
}

Vec3 VesselTree::position(int b, double s) const
{
  double t;
  const int i = segmentAt(b, s, t);
  const auto& pts = Branches[b].points;
  return pts.size() < 2 ? pts.front() : Vec3((1 - t) * pts[i] + t * pts[i + 1]);
}

Vec3 VesselTree::tangent(int b, double s) const
{
  // A central difference over about one radius smooths the kinks of polyline centerlines; the
  // window narrows toward the ends so that end tangents stay accurate on curved vessels.
  const double L = Branches[b].length();
  // The branch's mean radius: radii often shrink to a few voxels at the ends of image-based
  // centerlines, where a local radius would make the window too small and the tangent noisy.
  const double r = std::isfinite(Branches[b].meanRadius) ? Branches[b].meanRadius : 0.05 * L;
  const double h = std::clamp(std::min(s, L - s), 0.1 * r, 0.5 * r);
  const double lo = std::max(0.0, s - h), hi = std::min(L, s + h);
  Vec3 d = position(b, hi) - position(b, lo);
  if (d.norm() < 1e-12)
  {
    d = Branches[b].points.back() - Branches[b].points.front();
  }
  return d.normalized();
}

double VesselTree::radius(int b, double s) const
{
  double t;
  const int i = segmentAt(b, s, t);
  const auto& r = Branches[b].radius;
  return r.size() < 2 ? r.front() : (1 - t) * r[i] + t * r[i + 1];
}

void VesselTree::setBranchRadius(int b, const std::vector<double>& radius)
{
  auto& branch = Branches.at(b);
  if (radius.size() != branch.points.size())
  {
    throw InputError("branch " + std::to_string(b) + ": " + std::to_string(radius.size()) +
      " radii for " + std::to_string(branch.points.size()) + " points");
  }
  branch.radius = radius;
  fillRadiusGaps(branch);
  bool all = true;
  for (const auto& br : Branches)
  {
    all = all && std::all_of(br.radius.begin(), br.radius.end(), [](double r) { return std::isfinite(r); });
  }
  RadiusKnown = all;
  updateMeanRadius(branch);
  rebuildSearch();
}

void VesselTree::buildControlPoints(const TreeOptions& options)
{
  Controls.clear();
  BranchControls.assign(Branches.size(), {});
  std::vector<int> nodeControl(Nodes.size(), -1);
  auto nodeControlPoint = [&](int node, int b, double s) {
    if (nodeControl[node] < 0)
    {
      ControlPoint cp;
      cp.position = Nodes[node].position;
      cp.node = node;
      cp.branch = b;
      cp.s = s;
      cp.radius = radius(b, s);
      cp.tangent = tangent(b, s);
      cp.junction = Nodes[node].isJunction();
      cp.endpoint = Nodes[node].isEnd();
      nodeControl[node] = static_cast<int>(Controls.size());
      Controls.push_back(cp);
    }
    return nodeControl[node];
  };
  for (size_t bi = 0; bi < Branches.size(); ++bi)
  {
    const int b = static_cast<int>(bi);
    const Branch& branch = Branches[b];
    const double L = branch.length();
    double spacing = options.absoluteSpacing > 0.0 ? options.absoluteSpacing
                                                   : options.controlPointSpacing * branch.meanRadius;
    if (!std::isfinite(spacing) || spacing <= 0.0)
    {
      spacing = L / 8.0;
    }
    const int intervals = std::max(1, static_cast<int>(std::lround(L / spacing)));
    auto& ids = BranchControls[b];
    ids.push_back(nodeControlPoint(branch.startNode, b, 0.0));
    for (int k = 1; k < intervals; ++k)
    {
      ControlPoint cp;
      cp.branch = b;
      cp.s = L * k / intervals;
      cp.position = position(b, cp.s);
      cp.radius = radius(b, cp.s);
      cp.tangent = tangent(b, cp.s);
      ids.push_back(static_cast<int>(Controls.size()));
      Controls.push_back(cp);
    }
    ids.push_back(nodeControlPoint(branch.endNode, b, L));
    for (size_t k = 1; k < ids.size(); ++k)
    {
      auto link = [&](int from, int to) {
        auto& nb = Controls[from].neighbours;
        if (from != to && std::find(nb.begin(), nb.end(), to) == nb.end())
        {
          nb.push_back(to);
        }
      };
      link(ids[k - 1], ids[k]);
      link(ids[k], ids[k - 1]);
    }
    // Rotation-minimizing frames by double reflection (Wang et al. 2008), started from the
    // start node's frame so frames are continuous across junctions.
    const Vec3 t0 = tangent(b, 0.0);
    Vec3 n0 = b == 0 || branch.parent < 0 ? perpendicular(t0) : Controls[ids.front()].normal;
    n0 = n0 - n0.dot(t0) * t0;
    n0 = n0.norm() < 1e-9 ? perpendicular(t0) : n0.normalized();
    if (b == 0 || branch.parent < 0)
    {
      Controls[ids.front()].normal = n0;
    }
    Vec3 r = n0, t = t0;
    for (size_t k = 1; k < ids.size(); ++k)
    {
      ControlPoint& cp = Controls[ids[k]];
      const Vec3 next = cp.node >= 0 ? tangent(b, L) : cp.tangent;
      r = transportNormal(Controls[ids[k - 1]].position, t, r, cp.position, next);
      t = next;
      if (cp.node < 0 || cp.branch == b)
      {
        cp.normal = r;
      }
    }
  }
}
}
