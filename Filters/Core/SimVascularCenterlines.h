#ifndef vesselmorph_SimVascularCenterlines_h
#define vesselmorph_SimVascularCenterlines_h

#include "LumenMorphs.h"
#include "VesselTree.h"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace vesselmorph
{
/**
 * @brief A vessel tree laid out as SimVascular's reduced-order pipeline expects its centerlines:
 * every place once, joined by two-point lines, each point in a branch or a junction region.
 */
struct SimVascularCenterlines
{
  std::vector<Vec3> points;
  std::vector<std::array<std::int64_t, 2>> lines;
  std::vector<TreePoint> where; // the place of each point on the tree
  std::vector<int> branchId;      // -1 inside junction regions
  std::vector<int> bifurcationId; // junction region, -1 inside branches
  std::vector<double> path;       // arc length from the start of the point's region
  std::vector<double> radius;
  int numberOfPaths = 0;                  // one per outlet
  std::vector<std::uint8_t> centerlineId; // numberOfPaths flags per point: on the inlet-to-outlet path
};

/**
 * Length of the junction region at each end of each branch (start, end), 0 at the inlet and the
 * outlets. A junction region covers, on every branch meeting there, the stretch from the
 * junction that still lies inside the lumen (the tube of the local radius) of another branch
 * meeting there, as VMTK's branch splitting blanks it; at most 45 % of a branch, so every
 * branch keeps a part of its own.
 */
std::vector<std::pair<double, double>> junctionExtents(const VesselTree& tree);

/**
 * The outlets (end nodes other than the inlet) ordered by the key of the input line end nearest
 * to each; `lineEnds` holds the end points of the input lines with their keys (e.g. the line's
 * index, or VMTK's CenterlineIds). Ties keep the tree's order.
 */
std::vector<int> outletsInInputOrder(const VesselTree& tree, const std::vector<std::pair<Vec3, int>>& lineEnds);

/**
 * SimVascular-style centerlines of a tree: the tree's points (plus one at each junction-region
 * boundary, which belongs to the branch), paths (CenterlineId components) in the order of
 * `outlets`, branches numbered as SimVascular does (those of path 0 from the inlet out, then those
 * path 1 adds, ...), each junction region numbered after its inflow branch. Throws InputError when
 * `outlets` is not a permutation of the tree's outlets.
 */
SimVascularCenterlines toSimVascularCenterlines(const VesselTree& tree, const std::vector<int>& outlets);
}

#endif
