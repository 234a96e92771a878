#ifndef vesselmorph_zerod_ZeroDModelBuilder_h
#define vesselmorph_zerod_ZeroDModelBuilder_h

#include "ZeroDModel.h"

#include "VesselTree.h"

#include <istream>
#include <map>
#include <string>
#include <vector>

namespace vesselmorph::zerod
{
/** @brief Material and boundary settings of a model built from centerlines (cgs units). */
struct BuilderOptions
{
  double density = 1.06;   ///< rho, g/cm^3
  double viscosity = 0.04; ///< mu, dyn s/cm^2
  /// Olufsen's wall stiffness Eh/r = k1 exp(k2 r) + k3.
  double k1 = 0.0, k2 = -22.5267, k3 = 1.0e7;
  double stenosisKt = 1.52; ///< Kt of the stenosis coefficient
  /// A branch is split where its area falls below (1 - threshold) of its median area.
  double stenosisThreshold = 0.1;
  double lengthScale = 1.0; ///< model units to cm (0.1 for models in mm)
  double inflow = 5.0;      ///< steady inflow, cm^3/s (used when inflowTimes is empty)
  std::vector<double> inflowTimes, inflowValues; ///< one cardiac cycle of inflow
  double totalResistance = 1000.0; ///< outlet resistances in parallel, split by Murray's law
  /// When > 0, outlets are RCR: each outlet's resistance R_i splits into Rp = 0.09 R_i and
  /// Rd = 0.91 R_i, and the total compliance is shared in proportion to r_i^3 (Murray).
  double totalCompliance = 0.0;
  double distalPressure = 0.0;
  /// Names of tree ends by tree node (their cap faces): the inlet's and outlets' boundary
  /// conditions take them; unnamed ends are INFLOW and OUTLET_<vessel>.
  std::map<int, std::string> endNames;
  /// Boundary conditions of chosen outlets by tree node (RESISTANCE, RCR, CORONARY; renamed after
  /// the end); the other outlets share the total resistance and compliance by Murray's law.
  std::map<int, BoundaryCondition> outletConditions;
  int cardiacCycles = 1;
  int pointsPerCycle = 100;
};

/**
 * @brief One cardiac cycle of inflow: times (s, strictly increasing from 0) and flows (cm^3/s).
 */
struct Waveform
{
  std::vector<double> times, flows;
};

/**
 * Reads a SimVascular `.flow` file: one "time flow" pair per line (blank lines and lines
 * starting with # are skipped). Throws InputError naming the line for malformed numbers,
 * fewer than two rows, or times that do not increase.
 */
Waveform readFlowFile(std::istream& in);

/**
 * A built-in physiological inflow (systolic peak, small dicrotic dip) over one period,
 * scaled so that its mean is `mean`; the first and last flows are equal (periodic).
 */
Waveform physiologicalWaveform(double mean, double period, int points);

/** @brief Where a 0D vessel lies on the tree. */
struct Segment
{
  std::string name;
  int branch = -1;
  double begin = 0.0, end = 0.0; ///< arc length (model units)
  bool stenotic = false;
};

/** @brief The model and how its vessels map onto the centerline. */
struct BuiltModel
{
  Model model;
  std::vector<Segment> segments;
  std::string inlet;                ///< inflow boundary-condition name
  std::vector<std::string> outlets; ///< outlet boundary-condition names, one per tree end
  std::vector<int> outletNodes;     ///< the tree end of each outlet
};

/**
 * The lumped-parameter model of a vessel tree, as SimVascular's reduced-order pipeline builds
 * it: a BloodVessel per segment with R = 8 mu l / (pi r^4), L = rho l / (pi r^2),
 * C = 3 l pi r^2 / (2 Eh/r) (r from the segment's end areas) and the stenosis coefficient
 * S = Kt rho / (2 A0^2) (A0 / As - 1)^2 (As the smallest area in the segment, A0 the healthy
 * one: the largest within one segment length around it); branches split where the area drops
 * below (1 - threshold) of the branch's median area, so a narrowing is a vessel
 * of its own; normal junctions at branch points; a FLOW inlet and RESISTANCE (or RCR) outlets
 * sharing the total resistance by Murray's law (R_i proportional to 1 / r_i^3), except the
 * outlets given a condition in options.outletConditions. Throws InputError (also for an outlet
 * condition on a node that is not an outlet).
 */
BuiltModel buildFromTree(const VesselTree& tree, const BuilderOptions& options);
}

#endif
