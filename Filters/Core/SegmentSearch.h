#ifndef vesselmorph_SegmentSearch_h
#define vesselmorph_SegmentSearch_h

#include <Eigen/Core>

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

  std::vector<Stored> Segments; // in leaf order
  std::vector<Node> Nodes;
};
}

#endif
