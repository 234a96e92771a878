#ifndef vesselmorph_zerod_ZeroDOutlets_h
#define vesselmorph_zerod_ZeroDOutlets_h

#include "ZeroDModel.h"

#include "VesselTree.h"

#include <istream>
#include <map>
#include <string>
#include <vector>

namespace vesselmorph::zerod
{
/**
 * The RCR outlets of a SimVascular `rcrt.dat`, named by their cap face: a first line with the
 * largest number of distal-pressure rows, then per outlet that outlet's number of rows, the face
 * name, Rp, C and Rd (one per line) and the rows "t Pd". Pd is a constant when the table is, else
 * a periodic time series. Throws InputError naming the line for malformed numbers, negative
 * Rp, C or Rd, a row count that is not a positive integer or exceeds the first line's, missing
 * rows, times that are negative or do not increase, repeated faces, or a file without outlets.
 */
std::vector<BoundaryCondition> readRcrtFile(std::istream& in);

/**
 * The resistance outlets of a SimVascular `resistance.dat`: lines "face R" or "face R Pd"
 * (blank lines and # comments skipped). Throws InputError naming the line for malformed or
 * negative resistances, wrong field counts, repeated faces, or a file without outlets.
 */
std::vector<BoundaryCondition> readResistanceFile(std::istream& in);

/**
 * The outlet boundary conditions of a tree by tree node, from conditions named after the cap
 * faces (`endNames`: tree node -> face name). Throws InputError for a condition whose face closes
 * no end of the tree (or closes its inlet) and, when `everyOutlet`, for an outlet without a name
 * or without a condition.
 */
std::map<int, BoundaryCondition> outletConditionsByEnd(const VesselTree& tree,
  const std::map<int, std::string>& endNames, const std::vector<BoundaryCondition>& conditions, bool everyOutlet);
}

#endif
