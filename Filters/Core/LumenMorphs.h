#ifndef vesselmorph_LumenMorphs_h
#define vesselmorph_LumenMorphs_h

#include "MeshTopology.h"
#include "Pieces.h"
#include "SurfaceBinding.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

namespace vesselmorph
{
/** @brief A point of the tree given by branch and arc length. */
struct TreePoint
{
  int branch = -1;
  double s = 0.0;
};

/**
 * @brief Arc-length distances along the tree from one point to any other (through the
 * junctions), for profiles that follow the vessel rather than space.
 */
class TreeDistance
{
public:
  TreeDistance(const VesselTree& tree, TreePoint origin);
  double operator()(TreePoint p) const;

private:
  const VesselTree& Tree;
  TreePoint Origin;
  std::vector<double> FromStart, FromEnd; // node distances from the origin branch's two ends
};

enum class StenosisProfile
{
  Gaussian = 0,
  Cosine = 1
};

/** @brief A stenosis: centre on the tree, percent area reduction, width sigma, profile. */
struct StenosisParameters
{
  TreePoint center;
  double areaReduction = 50.0; // percent, 0 <= p < 100
  double width = 1.0;          // sigma, along the centerline
  StenosisProfile profile = StenosisProfile::Gaussian;
};

/**
 * Lumen scale factor at arc-length distance u from the stenosis centre: sqrt(1 - p/100) at
 * the centre, exactly 1 beyond 4 sigma (Gaussian, shifted to reach zero there) or beyond
 * 2 sigma (raised cosine). Scaling a cross-section about its centerline point by f scales
 * its area by f^2, whatever its shape.
 */
double stenosisScale(double u, const StenosisParameters& p);

/** Throws InputError for parameters out of range. */
void validate(const StenosisParameters& p);

/**
 * New wall positions: each wall vertex moves toward its centerline projection. Caps stay.
 * `storage`: a vector whose memory the result reuses (an earlier result), or none.
 */
HugeVector<Vec3> applyStenosis(const VesselTree& tree, const SurfaceBinding& binding,
  const SurfaceMesh& mesh, const StenosisParameters& p, HugeVector<Vec3> storage = {});

/**
 * @brief The wall vertices a stenosis of one centre, width and profile moves (in increasing
 * order), each with its centerline projection and its profile's value there (in (0, 1]).
 */
struct StenosisBand
{
  HugeVector<std::uint32_t> vertices;
  HugeVector<Vec3> projections;
  HugeVector<double> profile;
};

/** The band of p's centre, width and profile (its area reduction aside). */
StenosisBand stenosisBand(
  const VesselTree& tree, const SurfaceBinding& binding, const SurfaceMesh& mesh, const StenosisParameters& p);

/**
 * applyStenosis() from a band of p's centre, width and profile: a new area reduction moves
 * its vertices again without looking up the tree.
 */
HugeVector<Vec3> applyStenosis(
  const SurfaceMesh& mesh, const StenosisBand& band, const StenosisParameters& p, HugeVector<Vec3> storage = {});

/** @brief An aneurysm: sphere of influence (centre, radius R), falloff exponent, height. */
struct AneurysmParameters
{
  Vec3 center = Vec3::Zero();
  double radius = 1.0;   // R
  double exponent = 2.0; // lambda
  double height = 0.5;   // largest outward displacement
};

void validate(const AneurysmParameters& p);

/**
 * The rest wall's area-weighted normals smoothed by two rounds over each 1-ring, turned to point
 * away from the centerline (surfaces from some tools are oriented inward): what an aneurysm
 * moves vertices along, computed once per surface.
 */
HugeVector<Vec3> outwardWallNormals(const VesselTree& tree, const SurfaceBinding& binding,
  const SurfaceMesh& mesh, const Pieces& pieces = Pieces());

/**
 * The distance from `center` to the nearest wall vertex (caps excluded) of the whole surface
 * (over all `pieces`): what an aneurysm there scales its weights by, found once per centre.
 */
double nearestWallDistance(
  const SurfaceBinding& binding, const SurfaceMesh& mesh, const Vec3& center, const Pieces& pieces = Pieces());

/**
 * New wall positions: vertices within R of the centre move along their outward wall normal
 * (from outwardWallNormals) by height * w / w_max with w = (1 - |x - c| / R)^lambda, w_max the
 * weight of the wall vertex nearest the centre, at `nearestWall` (from nearestWallDistance for
 * p.center). Caps stay. `storage` as for applyStenosis.
 */
HugeVector<Vec3> applyAneurysm(const SurfaceBinding& binding, const SurfaceMesh& mesh,
  ArrayView<Vec3> outwardNormals, const AneurysmParameters& p, double nearestWall, HugeVector<Vec3> storage = {});

/**
 * @brief The wall vertices an aneurysm of one centre, radius and exponent moves (in increasing
 * order), each with its falloff weight, and the weight of the wall vertex nearest the centre.
 */
struct AneurysmBand
{
  HugeVector<std::uint32_t> vertices;
  HugeVector<double> weights;
  double peak = 1.0;
};

/** The band of p's centre, radius and exponent (its height aside); `nearestWall` as for applyAneurysm(). */
AneurysmBand aneurysmBand(
  const SurfaceBinding& binding, const SurfaceMesh& mesh, const AneurysmParameters& p, double nearestWall);

/** applyAneurysm() from a band of p's centre, radius and exponent: a new height moves its vertices again. */
HugeVector<Vec3> applyAneurysm(const SurfaceMesh& mesh, ArrayView<Vec3> outwardNormals, const AneurysmBand& band,
  const AneurysmParameters& p, HugeVector<Vec3> storage = {});

/** Area-weighted vertex normals (unit()), then `smoothing` rounds of averaging over each 1-ring. */
HugeVector<Vec3> vertexNormals(ArrayView<Vec3> points, ArrayView<Triangle> triangles,
  int smoothing = 0, const Pieces& pieces = Pieces());

/**
 * @brief vertexNormals(after, triangles) of a whole surface (one piece) from `restNormals`,
 * those of its rest shape (held by reference): summed again only at `corners` (from
 * movedCorners, held by reference), the vertices of the triangles `moved` (from movedTriangles),
 * and made unit when read, to the bit the same. The same pass over the triangles does what
 * turnedTriangles() does (its `restNormals` here `restTriangleNormals`; `triangleNormals` as its
 * `normals`): their cross products are at hand.
 */
class MovedVertexNormals
{
public:
  MovedVertexNormals(ArrayView<Vec3> after, ArrayView<Triangle> triangles, ArrayView<char> moved,
    ArrayView<char> corners, ArrayView<Vec3> restNormals, ArrayView<Vec3> restTriangleNormals,
    HugeVector<Vec3>* triangleNormals = nullptr);
  size_t size() const { return Again.size(); }
  /** How many moved triangles turned over, as turnedTriangles() counts them. */
  int turned() const { return Turned; }
  Vec3 operator[](size_t i) const
  {
    return Again[i] ? unit(Sums[i]) : Rest[i];
  }

private:
  ArrayView<Vec3> Rest;
  ArrayView<char> Again; // the vertices of moved triangles
  HugeVector<Vec3> Sums;  // theirs (only theirs are written)
  int Turned = 0;
};

/** Per vertex, 1 when it is at a new place in `after`, else 0. */
HugeVector<char> movedVertices(const SurfaceMesh& mesh, ArrayView<Vec3> after);

/** Per triangle, 1 when a vertex of it moved (`movedVertices`, from movedVertices), else 0. */
HugeVector<char> movedTriangles(ArrayView<Triangle> triangles, ArrayView<char> movedVertices);

/** Per vertex, 1 when it is a corner of a triangle `moved` (from movedTriangles), else 0. */
HugeVector<char> movedCorners(ArrayView<Triangle> triangles, ArrayView<char> moved, size_t vertices);

/**
 * How many of the triangles `moved` (from movedTriangles) turned over at `after`: their normal
 * by 90 degrees or more from the rest shape's, `restNormals` (from triangleNormals), or
 * degenerated. When `normals` is given (sized to the triangles) it also receives, in the same
 * pass, the unit normal at `after` of each moved triangle; the others' (restNormals') are left.
 */
int turnedTriangles(ArrayView<Triangle> triangles, ArrayView<Vec3> after, ArrayView<char> moved,
  ArrayView<Vec3> restNormals, HugeVector<Vec3>* normals = nullptr);

/**
 * @brief The wall triangles of each branch bucketed by where their arc-length span on it begins,
 * and the triangles across each triangle's edges: the triangles that a section plane normal to
 * the centerline can cut at a place are those spanning it, and its section loop is found by
 * walking from one cut triangle to the next. Built once per surface binding, in linear time (a
 * branch's buckets when first asked for: a morph is measured on few branches); holds references
 * to both. Queries are safe from many threads.
 */
class SectionIndex
{
public:
  SectionIndex(const VesselTree& tree, const SurfaceBinding& binding, const SurfaceMesh& mesh);
  /**
   * The triangles of `branch` whose span contains s (within `margin`), in bucket order; but
   * those beginning in the buckets within `searched` of s, when given (where findTriangle()
   * with that margin found none the plane cuts), which add nothing to a section.
   */
  void triangles(int branch, double s, double margin, std::vector<int>& out, double searched = -1.0) const;
  /** Whether triangle t is a wall triangle of `branch` whose span reaches within `margin` of s. */
  bool spans(int t, int branch, double s, double margin) const
  {
    // (inline: a walk asks it of every triangle it enters)
    const auto& vertices = Binding.vertices();
    bool wall = false, before = false, after = false; // a wall vertex; one within s + margin; within s - margin
    for (auto id : Mesh.triangles[t])
    {
      const auto& v = vertices[id];
      if (v.branch == branch)
      {
        wall = wall || v.cap < 0;
        before = before || v.s <= s + margin;
        after = after || v.s >= s - margin;
      }
    }
    return wall && before && after;
  }
  /**
   * A triangle of `branch` whose span begins within `margin` of s that `accept`s, or -1: those
   * beginning nearest s first (bucket by bucket, down from s, then up). The buckets within
   * `searched` of s (a narrower margin that a search with the same `accept` found nothing in)
   * are passed over: the triangle found is the same.
   */
  template <class Accept>
  int findTriangle(int branch, double s, double margin, Accept&& accept, double searched = -1.0) const;
  /** The triangle across edge (tri[k], tri[k + 1]) of triangle t; -1 at boundary and non-manifold edges. */
  int across(int t, int k) const { return Neighbours[t][k]; }
  /** Starts loading triangle t's neighbours (a walk asks for them a step later). */
  void prefetchAcross(int t) const { __builtin_prefetch(&Neighbours[t]); }

private:
  /** Arc-length span of triangle t on branch b (over its vertices bound to b). */
  void span(int t, int b, double& begin, double& end) const;
  struct BranchBuckets
  {
    HugeVector<int> triangles;       // by bucket of the span's begin, then by index
    HugeVector<double> begins, ends; // each one's span on the branch
    std::vector<size_t> bucketStart; // triangles of bucket k: [bucketStart[k], bucketStart[k + 1])
    size_t count = 1;                // of buckets
    double inverseBucketWidth = 1.0;
    double widest = 0.0; // the longest span
  };
  /** Branch b's buckets, sorted from its Walls the first time they are asked for. */
  const BranchBuckets& buckets(int b) const;
  static size_t bucket(const BranchBuckets& branch, double s)
  {
    const double k = std::floor(s * branch.inverseBucketWidth);
    return k <= 0.0 ? 0 : std::min(branch.count - 1, static_cast<size_t>(k));
  }

  const SurfaceBinding& Binding;
  const SurfaceMesh& Mesh;
  struct Wall
  {
    int triangle;
    double begin, end; // its span on the branch
  };
  mutable std::vector<std::vector<Wall>> Walls; // each branch's, by index, until its buckets are sorted
  mutable std::vector<BranchBuckets> Branches;
  std::unique_ptr<std::once_flag[]> Sorted; // one per branch
  HugeVector<std::array<int, 3>> Neighbours;
};

template <class Accept>
int SectionIndex::findTriangle(int b, double s, double margin, Accept&& accept, double searched) const
{
  const auto& branch = buckets(b);
  const size_t at = bucket(branch, s), lowest = bucket(branch, s - margin), highest = bucket(branch, s + margin);
  const size_t doneFrom = searched >= 0.0 ? bucket(branch, s - searched) : at + 1;
  const size_t doneTo = searched >= 0.0 ? bucket(branch, s + searched) : at;
  auto search = [&](size_t k) {
    if (k >= doneFrom && k <= doneTo)
    {
      return -1;
    }
    for (size_t i = branch.bucketStart[k]; i < branch.bucketStart[k + 1]; ++i)
    {
      if (accept(branch.triangles[i]))
      {
        return branch.triangles[i];
      }
    }
    return -1;
  };
  for (size_t k = at + 1; k-- > lowest;)
  {
    if (const int t = search(k); t >= 0)
    {
      return t;
    }
  }
  for (size_t k = at + 1; k <= highest; ++k)
  {
    if (const int t = search(k); t >= 0)
    {
      return t;
    }
  }
  return -1;
}

/**
 * Lumen area at tree places: the plane section normal to the centerline of the wall triangles of
 * the place's branch that span it (the loop around the place, walked from triangle to triangle,
 * else every triangle spanning it); NaN where that section is not closed (inside junctions,
 * where the wall belongs to several branches, or past the ends).
 */
std::vector<double> sectionAreas(const VesselTree& tree, const SectionIndex& index, const SurfaceMesh& mesh,
  const std::vector<TreePoint>& where);

/**
 * @brief How the lumen changed at each centerline point: the ratios of the plane section normal
 * to the centerline (cut from the wall triangles of the same branch that span that place)
 * after and before.
 */
struct SectionChange
{
  double radiusScale = 1.0; // nearest wall distance in the section
  double areaScale = 1.0;   // section area
};

/**
 * @brief A plane section of some wall triangles: its area and nearest wall, and (added up only
 * where a loop round the centre is looked for) what tells whether it is one.
 */
struct PlaneSection
{
  double area = 0.0;
  double nearest = std::numeric_limits<double>::infinity(); // nearest wall distance from the centre
  Vec3 gap = Vec3::Zero(); // sum of the oriented segments: zero when they close up
  double perimeter = 0.0;
  int rayCrossings = 0; // of the segments with a ray in the plane from the centre: odd around it
  bool closed() const { return perimeter > 0.0 && gap.norm() <= 1e-6 * perimeter; }
  bool surroundsCenter() const { return rayCrossings % 2 == 1; }
};

/**
 * @brief A triangle a plane cuts, its vertices (kept here: re-measuring a section then reads
 * them in the cut's order rather than across the mesh's triangles) and which of them lie above
 * the plane (bit k: vertex k).
 */
struct CutTriangle
{
  int triangle = -1;
  Triangle vertices{};
  unsigned char sides = 0;
};

/**
 * @brief Triangles by their vertices: each vertex once, and each triangle's three as positions in
 * that list (a section cut from them finds each vertex's distance from the plane once).
 */
struct SharedCorners
{
  std::vector<std::uint32_t> vertices;
  std::vector<std::array<std::uint32_t, 3>> corners; // in the triangles' order
};

/** @brief A section plane at a tree place and the wall triangles its rest section cut. */
struct SectionPlace
{
  Vec3 center = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();
  double margin = 0.0;          // of the triangles spanning the place, when the loop walked did not close
  bool loop = false;            // the rest section is a loop walked round, `cut` in its order
  std::vector<CutTriangle> cut; // (kept by a SectionMonitor within its budget)
  /**
   * The last moved section followed or walked: the triangles it summed, in order, and the others
   * of the loop or cut it came from, each with its sides then. Those sides alone decided it, so
   * while all keep them the moved section is the sum over `lastSummed` again.
   */
  std::vector<CutTriangle> lastSummed, lastOthers;
  /**
   * `lastSummed` is one closed loop round the place, in its order (there are no `lastOthers`): the
   * next moved section is followed from it, and is the same while its triangles keep their sides.
   */
  bool lastLoop = false;
  /**
   * Once a section was repeated from them: `lastSummed` then `lastOthers` by their vertices, and
   * each vertex's side then (1 above the plane, as CutTriangle::sides), for the next repeats.
   */
  SharedCorners lastShared;
  std::vector<unsigned char> lastSides;
  /** The triangles spanning the place within `margin`, once a moved section was cut from them (within the budget). */
  SharedCorners spanning;
};

/**
 * @class SectionMonitor
 * @brief The lumen sections at fixed tree places (the input centerline's points), measured on
 * the rest surface once each (when a morph first moves the wall near them) and re-measured on
 * each moved surface. Holds references to the tree, binding and mesh it is built from.
 */
class SectionMonitor
{
public:
  SectionMonitor(const VesselTree& tree, const SurfaceBinding& binding, const SurfaceMesh& mesh,
    std::vector<TreeLocation> where);

  /**
   * One change per place of the surface `after`, whose moved vertices are flagged in `moved`
   * (from movedVertices); places away from every moved vertex keep 1. Not thread-safe. Each
   * place keeps the triangles its rest section cut, as long as all places together keep at most
   * four per surface triangle (with the spanning triangles of those cut from them; and its last
   * moved section's, about as many). Where none of their vertices moved the section is the rest
   * one; else the moved section reuses them: a loop is followed round, walking only where
   * vertices crossed the plane; another cut is taken again where no vertex crossed,
   * else walked from the triangles still cut, both ways along each piece until it closes or
   * leaves the branch or the span. Where the wall moved off all of them, a loop is walked as at
   * rest; failing that (split surfaces, junctions: no loop at rest either) it is cut from every
   * triangle spanning the place (kept by their vertices: each vertex's distance is found once).
   * A place whose last follow or walk met triangles that all kept their sides since takes that
   * follow's or walk's triangles again (successive small changes of a morph mostly do), to the
   * bit the same section; from its second repeat on it checks them by their vertices, each once
   * (those places keep their last section's triangles twice over). Where the last moved section
   * was a loop round a place whose rest section was one, the loop is followed from that one
   * first (a morph changed a little moves it little, however far it is from rest). A loop's
   * section is summed in an order of its own, so that it is the same to the bit however it was
   * found: a monitor's changes are a new monitor's on the same surface.
   */
  std::vector<SectionChange> changes(ArrayView<Vec3> after, ArrayView<char> moved, const Pieces& pieces = Pieces());

  /** @brief How the last `changes` found the moved sections it measured. */
  struct Counts
  {
    size_t unmoved = 0;      // no vertex of the rest cut moved: the rest section
    size_t followed = 0;     // the rest cut's triangles again (a loop followed round; another cut unchanged)
    size_t followedLast = 0; // the last moved loop followed round
    size_t detours = 0;      // the walks off the loop followed and back, in all
    size_t walked = 0;       // walked from the rest cut's triangles still cut
    size_t spanning = 0;     // from every triangle spanning the place
    size_t repeated = 0;     // the last follow's or walk's triangles again
  };
  Counts lastCounts() const { return { Unmoved, Followed, FollowedLast, Detours, Walked, Spanning, Repeated }; }

private:
  const VesselTree& Tree;
  const SurfaceBinding& Binding;
  const SurfaceMesh& Mesh;
  SectionIndex Index;
  std::vector<TreeLocation> Where;
  std::vector<PlaneSection> Rest;
  std::vector<SectionPlace> Places; // each place's plane and the triangles its sections are cut from
  std::vector<char> Measured;
  // The last update's moved vertices and their arc-length range on each branch (a slider moves
  // the same vertices at each update: the range is found again only when they change).
  HugeVector<char> LastMoved;
  std::vector<double> MovedFirst, MovedLast;
  std::vector<size_t> First; // the first place at the same tree location (itself, mostly): measured for both
  std::atomic<size_t> Kept{ 0 }; // triangles kept by the places
  std::atomic<size_t> Unmoved{ 0 }, Followed{ 0 }, FollowedLast{ 0 }, Detours{ 0 }, Walked{ 0 }, Spanning{ 0 }, Repeated{ 0 };
};
}

#endif
