#ifndef vesselmorph_VesselTree_h
#define vesselmorph_VesselTree_h

#include "InputError.h"
#include "SegmentSearch.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

namespace vesselmorph
{
/**
 * @brief Centerlines as plain arrays: points, polylines (point-id chains),
 * an optional radius per point (empty when the input has none) and the inlet point.
 */
struct CenterlineInput
{
  std::vector<Vec3> points;
  std::vector<std::vector<std::int64_t>> lines;
  std::vector<double> radius;
  /** The point at the inlet when the data say so (SimVascular's Path 0 of BranchId 0); -1: the first line's start. */
  std::int64_t inlet = -1;
};

/** @brief A place on the tree: branch, arc length along it, the point, its distance to a query. */
struct TreeLocation
{
  int branch = -1;
  double s = 0.0;
  Vec3 point = Vec3::Zero();
  double distance = 0.0;
};

/** @brief Options of the vessel model. */
struct TreeOptions
{
  /** Two paths overlap where they are closer than this fraction of the local radius. */
  double overlapTolerance = 0.25;
  /** Control-point spacing, in multiples of the branch's mean radius. */
  double controlPointSpacing = 1.0;
  /** When > 0, the control-point spacing in world units (overrides the relative one). */
  double absoluteSpacing = 0.0;
  /** When set, the inlet is the end nearest this point (e.g. the inlet cap's centre); otherwise
   * the end nearest to where the first input path starts. */
  std::optional<Vec3> inlet;
};

/** @brief A branch end: the inlet, an outlet or a junction of three or more branches. */
struct TreeNode
{
  Vec3 position = Vec3::Zero();
  std::vector<int> branches; // branches that start or end here
  bool isJunction() const { return branches.size() >= 3; }
  bool isEnd() const { return branches.size() == 1; }
};

/** @brief One vessel segment between two nodes, oriented away from the inlet. */
struct Branch
{
  int startNode = -1;
  int endNode = -1;
  int parent = -1; // upstream branch, -1 for the inlet branch
  std::vector<Vec3> points;
  std::vector<double> radius; // per point; NaN where unknown
  std::vector<double> arc;    // arc length from the start
  double meanRadius = std::numeric_limits<double>::quiet_NaN();
  double length() const { return arc.empty() ? 0.0 : arc.back(); }
};

/** @brief A control point: a bone of the skinning and a particle of the tortuosity simulation. */
struct ControlPoint
{
  Vec3 position = Vec3::Zero();
  Vec3 tangent = Vec3::UnitZ();
  Vec3 normal = Vec3::UnitX(); // rotation-minimizing frame: (normal, tangent x normal, tangent)
  double radius = 0.0;
  int branch = -1; // for nodes: the branch whose frame it carries (the parent)
  double s = 0.0;
  int node = -1; // tree node id at branch ends, else -1
  bool junction = false;
  bool endpoint = false;
  std::vector<int> neighbours;
};

/**
 * @class VesselTree
 * @brief The centerline skeleton every tool edits: branches, junctions, ends,
 * radii and control points with rotation-minimizing frames.
 *
 * Built from any set of polylines: SimVascular's graph of two-point lines,
 * VMTK's inlet-to-outlet paths that overlap along shared trunks, or VMTK's
 * branch-split tracts. Overlapping paths are merged geometrically into one tree.
 */
class VesselTree
{
public:
  static VesselTree fromCenterlines(const CenterlineInput& input, const TreeOptions& options = {});

  const std::vector<Branch>& branches() const { return Branches; }
  const std::vector<TreeNode>& nodes() const { return Nodes; }
  int inletNode() const { return Inlet; }
  int numberOfJunctions() const;
  int numberOfEnds() const;
  bool hasRadius() const { return RadiusKnown; }

  /**
   * Closest point over the whole tree, radius-weighted when radii are known: the point of
   * smallest d/r over every segment (ties to the lower branch, then segment).
   */
  TreeLocation closestPoint(const Vec3& p) const;
  /**
   * closestPoint() of each point i that `wanted(i)`, passed to `found(i, location)` (possibly on
   * several threads): the same answers, found for all of them together, faster than one by one.
   */
  void closestPoints(ArrayView<Vec3> points, const std::function<bool(size_t)>& wanted,
    const std::function<void(size_t, const TreeLocation&)>& found) const;
  /** Closest point on one branch. */
  TreeLocation closestPointOnBranch(const Vec3& p, int branch) const;

  Vec3 position(int branch, double s) const;
  Vec3 tangent(int branch, double s) const;
  double radius(int branch, double s) const;

  /** Replaces a branch's radii (e.g. measured from the surface), one per branch point. */
  void setBranchRadius(int branch, const std::vector<double>& radius);

  /** Recomputes the control points and their frames (after radii changed). */
  void buildControlPoints(const TreeOptions& options);
  const std::vector<ControlPoint>& controlPoints() const { return Controls; }
  /** Control-point ids along a branch, start node to end node. */
  const std::vector<int>& branchControlPoints(int branch) const { return BranchControls[branch]; }

  /** Where each input point lies on the tree (same order as the input points). */
  const std::vector<TreeLocation>& inputLocations() const { return InputLocations; }

private:
  void finalize(const CenterlineInput& input, const TreeOptions& options);
  void rebuildSearch();
  int segmentAt(int branch, double s, double& t) const;
  /** The tree location of a search answer. */
  TreeLocation location(const SegmentSearch::Nearest& nearest) const;

  std::vector<Branch> Branches;
  std::vector<TreeNode> Nodes;
  int Inlet = -1;
  bool RadiusKnown = false;
  std::vector<ControlPoint> Controls;
  std::vector<std::vector<int>> BranchControls;
  std::vector<TreeLocation> InputLocations;
  // Every segment of the tree, for nearest-point queries.
  SegmentSearch Search;
  std::vector<std::pair<int, int>> SearchSegment; // (branch, segment) per searched segment
};
}

#endif
