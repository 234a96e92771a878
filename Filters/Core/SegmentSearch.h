#ifndef vesselmorph_SegmentSearch_h
#define vesselmorph_SegmentSearch_h

#include "SharedArray.h"

#include <Eigen/Core>

#include <functional>
#include <limits>
#include <vector>

namespace vesselmorph
{
using Vec3 = Eigen::Vector3d;

/** @brief A straight piece of centerline with the lumen radius at each end. */
struct RadiusSegment
{
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  double radiusA = 1.0, radiusB = 1.0;
};

/**
 * @class SegmentSearch
 * @brief Bounding-volume hierarchy over centerline segments, for exact nearest-segment queries
 * by distance relative to radius.
 *
 * The score of a segment for a query q is d / r: d the distance from q to the segment, r the
 * radius interpolated at the segment's point closest to q (with unit radii, the plain distance).
 * The hierarchy holds runs of up to four segments that follow on from one another in the list (a
 * branch's consecutive pieces). A run's points all lie within its deviation of its chord, the
 * straight line from its start to its end; boxes and chords with their largest radius bound the
 * score from below, so a query visits only the few segments that could win; the answer is the
 * brute-force one, ties going to the lower index.
 * Built once; queries are read-only and safe from many threads.
 */
class SegmentSearch
{
public:
  struct Nearest
  {
    int segment = -1;
    double t = 0.0; // parameter of the closest point, 0 at a, 1 at b
    double distance = std::numeric_limits<double>::infinity();
  };

  SegmentSearch() = default;
  explicit SegmentSearch(const std::vector<RadiusSegment>& segments);

  Nearest nearest(const Vec3& q) const;
  /**
   * The nearest segment of each of many points, the answers nearest() gives to the bit, in one
   * sweep: the points fall into grid cells of about `cellSize` (0: from the radii), each cell
   * lists once the runs that can hold the winner somewhere in it, by their least possible
   * score, and each point scores those in turn (but the runs a bound at the point rules out)
   * until none left can beat its best. `found(i, nearest)` is
   * called for each point i that `wanted(i)`, possibly on several threads.
   */
  void nearestOfEach(ArrayView<Vec3> points, const std::function<bool(size_t)>& wanted,
    const std::function<void(size_t, const Nearest&)>& found, double cellSize = 0.0) const;
  int size() const { return static_cast<int>(Segments.size()); }

private:
  struct Node
  {
    Vec3 lo, hi;
    double maxRadius2;        // of the runs below
    double inverseMaxRadius2; // its inverse, for the bound
    int left = -1, right = -1; // children of an inner node
    int first = 0, count = 0;  // a leaf's runs
  };
  struct Stored
  {
    Vec3 a, ab;
    double inverseLength2; // 0 for a degenerate segment
    double radiusA, radiusB;
  };
  struct Run
  {
    Vec3 a, ab;            // the chord
    double inverseLength2; // 0 for a degenerate chord
    double deviation;      // of the segments from the chord, with the margin its roundings need
    double maxRadius;      // the largest |radius|
    double inverseMaxRadius, inverseMinRadius; // (the latter infinite where a radius is zero or changes sign)
    int first, count;      // the run's segments, in the constructor's list
  };
  static constexpr int RunLength = 4;
  static Run makeRun(const std::vector<RadiusSegment>& segments, int first, int count);
  int build(int begin, int end);
  static double chordDistance(const Run& run, const Vec3& p);
  struct Candidate
  {
    double leastScore2; // no point of the cell scores below it
    int run;            // in leaf order
  };
  /** The runs that can hold the nearest segment somewhere in the box [lo, hi], by their least possible score. */
  void candidates(const Vec3& lo, const Vec3& hi, std::vector<Candidate>& out) const;
  /**
   * @brief The candidate runs of the cells of nearestOfEach(), each cell's list and the runs'
   * segments laid out one array per field, four at a time in vector lanes.
   *
   * A run's distance at a point from its chord less its deviation, over its largest radius,
   * bounds its segments' scores from below: one bound tells a point it need not score them.
   */
  class CellCandidates
  {
  public:
    CellCandidates(const std::vector<std::vector<Candidate>>& lists, const SegmentSearch& search);
    /** What nearest() answers for a point q of the cell. */
    Nearest nearest(size_t cell, const Vec3& q) const;

  private:
    static constexpr int Quad = RunLength; // a run's segments, and a list's runs, scored together
    /** Scores run r's segments for q, keeping the best as nearest() does. */
    void scoreRun(int r, const Vec3& q, Nearest& best, double& bestScore2, double& bestDistance2) const;
    // (plain vectors: scratch of one binding, a dozen blocks that would crowd out the huge ones kept for reuse)
    // The runs' segments, run r's at [Quad r, Quad (r + 1)), padded with copies of its last.
    std::vector<double> AX, AY, AZ, ABX, ABY, ABZ, InverseLength2, RadiusA, RadiusB;
    std::vector<int> Index;
    // The cells' lists of runs, cell k's at [Start[k], Start[k + 1]), each padded to whole quads:
    // least score in the cell, the run's chord, deviation and largest radius.
    std::vector<size_t> Start;
    std::vector<double> Least, ChordAX, ChordAY, ChordAZ, ChordABX, ChordABY, ChordABZ, ChordInverseLength2,
      Deviation, InverseMaxRadius2;
    std::vector<int> RunIndex;
  };
  /** Scores segment i for q, keeping the best: the lower score, then the lower index. */
  void score(int i, const Vec3& q, Nearest& best, double& bestScore2, double& bestDistance2) const;

  std::vector<Stored> Segments; // in the constructor's order
  std::vector<Run> Runs;        // in leaf order
  std::vector<Node> Nodes;
  double MedianRadius = 0.0;  // of the segments' starts
  bool AllRadiiFinite = true; // else nearestOfEach() searches each point alone
};
}

#endif
