#ifndef vesselmorph_SegmentSearch_h
#define vesselmorph_SegmentSearch_h

#include "SharedArray.h"

#include <Eigen/Core>

#include <array>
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
 * Boxes with their largest radius bound the score from below, so a query visits only the few
 * segments that could win; the answer is the brute-force one, ties going to the lower index.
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
   * lists once the segments that can win somewhere in it, by their least possible score, and
   * each point scores those in turn (a run of them at a time, unless a bound at the point rules
   * the run out) until none left can beat its best. `found(i, nearest)` is
   * called for each point i that `wanted(i)`, possibly on several threads.
   */
  void nearestOfEach(ArrayView<Vec3> points, const std::function<bool(size_t)>& wanted,
    const std::function<void(size_t, const Nearest&)>& found, double cellSize = 0.0) const;
  int size() const { return static_cast<int>(Segments.size()); }

private:
  struct Node
  {
    Vec3 lo, hi;
    double maxRadius2;        // of the segments below
    double inverseMaxRadius2; // its inverse, for the bound
    int left = -1, right = -1; // children of an inner node
    int first = 0, count = 0;  // a leaf's segments
  };
  struct Stored
  {
    Vec3 a, ab;
    double inverseLength2; // 0 for a degenerate segment
    double radiusA, radiusB;
    int index; // in the constructor's list
  };
  int build(std::vector<Stored>& segments, int begin, int end);
  struct Candidate
  {
    double leastScore2; // no point of the cell scores below it
    int segment;        // in leaf order
  };
  /** The segments that can be nearest somewhere in the box [lo, hi], by their least possible score. */
  void candidates(const Vec3& lo, const Vec3& hi, std::vector<Candidate>& out) const;
  /**
   * @brief The candidate lists of the cells of nearestOfEach(), by runs of up to four segments
   * that follow on from one another in the constructor's list (a branch's consecutive pieces).
   *
   * A run's points all lie within its deviation of its chord, so a point's distance from the
   * chord less that deviation, over the run's largest radius, bounds its score from below: one
   * bound tells a point it need not score the run's four segments. A cell lists the runs of its
   * candidate segments, by their least possible score there; each list and the runs' segments
   * are laid out one array per field, scored four at a time in vector lanes.
   */
  class CellCandidates
  {
  public:
    CellCandidates(const std::vector<std::vector<Candidate>>& lists, const std::vector<Stored>& segments);
    /** What nearest() answers for a point q of the cell. */
    Nearest nearest(size_t cell, const Vec3& q) const;

  private:
    static constexpr int Quad = 4; // segments a run at most, and runs of a list scored together
    /** Scores run r's segments for q, keeping the best as nearest() does. */
    void scoreRun(int r, const Vec3& q, Nearest& best, double& bestScore2, double& bestDistance2) const;
    // (plain vectors: scratch of one binding, a dozen blocks that would crowd out the huge ones kept for reuse)
    // The runs' segments, run r's at [Quad r, Quad (r + 1)), padded with copies of its last.
    std::vector<double> AX, AY, AZ, ABX, ABY, ABZ, InverseLength2, RadiusA, RadiusB;
    std::vector<int> Index;
    // The cells' lists of runs, cell k's at [Start[k], Start[k + 1]), each padded to whole quads:
    // least score in the cell, the run's chord (from AX to AX + ABX, ...), its deviation from
    // it (with the margin its roundings need) and 1 / its largest radius squared.
    std::vector<size_t> Start;
    std::vector<double> Least, ChordAX, ChordAY, ChordAZ, ChordABX, ChordABY, ChordABZ, ChordInverseLength2,
      Deviation, InverseMaxRadius2;
    std::vector<int> Run;
  };
  /** Scores segment s (in leaf order) for q, keeping the best as nearest() does. */
  void score(int s, const Vec3& q, Nearest& best, double& bestScore2, double& bestDistance2) const;

  std::vector<Stored> Segments; // in leaf order
  // Of each segment (leaf order): 1 / its larger |radius| and 1 / its smaller (infinite when the
  // radius is zero or changes sign along it), for candidates()' bounds.
  std::vector<std::array<double, 2>> InverseRadii;
  std::vector<Node> Nodes;
  double MedianRadius = 0.0;  // of the segments' starts
  bool AllRadiiFinite = true; // else nearestOfEach() searches each point alone
};
}

#endif
