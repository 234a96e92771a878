#include "SegmentSearch.h"

#include "HugePages.h"
#include "Lanes.h"
#include "Parallel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace vesselmorph
{
namespace
{
constexpr int LeafRuns = 4;
// Median splits keep the tree balanced: a search holds at most its depth plus one pending nodes.
constexpr int MaxPending = 64;
}

SegmentSearch::SegmentSearch(const std::vector<RadiusSegment>& segments)
{
  std::vector<double> radii;
  for (const auto& s : segments)
  {
    const Vec3 ab = s.b - s.a;
    const double length2 = ab.squaredNorm();
    Segments.push_back({ s.a, ab, length2 > 0.0 ? 1.0 / length2 : 0.0, s.radiusA, s.radiusB });
    AllRadiiFinite = AllRadiiFinite && std::isfinite(s.radiusA) && std::isfinite(s.radiusB);
    radii.push_back(std::abs(s.radiusA));
  }
  if (!radii.empty())
  {
    std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
    MedianRadius = radii[radii.size() / 2];
  }
  const int n = static_cast<int>(segments.size());
  for (int first = 0; first < n;)
  {
    int count = 1;
    while (count < RunLength && first + count < n && segments[first + count - 1].b == segments[first + count].a)
    {
      ++count;
    }
    Runs.push_back(makeRun(segments, first, count));
    first += count;
  }
  if (!Runs.empty())
  {
    Nodes.reserve(2 * Runs.size() / LeafRuns + 2);
    build(0, static_cast<int>(Runs.size()));
  }
}

double SegmentSearch::chordDistance(const Run& run, const Vec3& p)
{
  const double t = std::clamp((p - run.a).dot(run.ab) * run.inverseLength2, 0.0, 1.0);
  return (run.a + t * run.ab - p).norm();
}

SegmentSearch::Run SegmentSearch::makeRun(const std::vector<RadiusSegment>& segments, int first, int count)
{
  const RadiusSegment& start = segments[first];
  Run run{ start.a, segments[first + count - 1].b - start.a, 0.0, 0.0, 0.0, 0.0, 0.0, first, count };
  const double length2 = run.ab.squaredNorm();
  run.inverseLength2 = length2 > 0.0 ? 1.0 / length2 : 0.0;
  double scale = 0.0, minRadius = std::numeric_limits<double>::infinity();
  bool oneSign = true;
  for (int i = first; i < first + count; ++i)
  {
    const RadiusSegment& s = segments[i];
    for (const Vec3& p : { s.a, s.b })
    {
      run.deviation = std::max(run.deviation, chordDistance(run, p));
      scale = std::max(scale, p.cwiseAbs().maxCoeff());
    }
    run.maxRadius = std::max({ run.maxRadius, std::abs(s.radiusA), std::abs(s.radiusB) });
    minRadius = std::min({ minRadius, std::abs(s.radiusA), std::abs(s.radiusB) });
    oneSign = oneSign && (s.radiusA > 0.0) == (start.radiusA > 0.0) && (s.radiusB > 0.0) == (start.radiusA > 0.0);
  }
  // (margins far above the roundings of these distances and of the scores they bound)
  run.deviation = run.deviation * (1.0 + 1e-9) + 1e-9 * scale;
  run.inverseMaxRadius = 1.0 / run.maxRadius; // infinite for zero radii: nothing there wins
  run.inverseMinRadius = oneSign ? 1.0 / minRadius : std::numeric_limits<double>::infinity();
  return run;
}

int SegmentSearch::build(int begin, int end)
{
  Node node;
  node.lo = node.hi = Runs[begin].a;
  node.maxRadius2 = 0.0;
  Vec3 centreLo = Vec3::Constant(std::numeric_limits<double>::infinity()), centreHi = -centreLo;
  for (int r = begin; r < end; ++r)
  {
    const Run& run = Runs[r];
    for (int i = run.first; i < run.first + run.count; ++i)
    {
      const Stored& s = Segments[i];
      node.lo = node.lo.cwiseMin(s.a).cwiseMin(s.a + s.ab);
      node.hi = node.hi.cwiseMax(s.a).cwiseMax(s.a + s.ab);
    }
    node.maxRadius2 = std::max(node.maxRadius2, run.maxRadius * run.maxRadius);
    const Vec3 centre = run.a + 0.5 * run.ab;
    centreLo = centreLo.cwiseMin(centre);
    centreHi = centreHi.cwiseMax(centre);
  }
  node.inverseMaxRadius2 = 1.0 / node.maxRadius2; // infinite for zero radii: nothing there wins
  const int id = static_cast<int>(Nodes.size());
  Nodes.push_back(node);
  if (end - begin <= LeafRuns)
  {
    Nodes[id].first = begin;
    Nodes[id].count = end - begin;
    return id;
  }
  // Halve along the longest extent of the chords' midpoints.
  int axis = 0;
  (centreHi - centreLo).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(Runs.begin() + begin, Runs.begin() + mid, Runs.begin() + end, [axis](const Run& x, const Run& y) {
    const double cx = x.a[axis] + 0.5 * x.ab[axis], cy = y.a[axis] + 0.5 * y.ab[axis];
    return cx < cy || (cx == cy && x.first < y.first);
  });
  const int left = build(begin, mid);
  const int right = build(mid, end);
  Nodes[id].left = left;
  Nodes[id].right = right;
  return id;
}

inline void SegmentSearch::score(int i, const Vec3& q, Nearest& best, double& bestScore2, double& bestDistance2) const
{
  const Stored& s = Segments[i];
  const double t = std::clamp((q - s.a).dot(s.ab) * s.inverseLength2, 0.0, 1.0);
  const double d2 = (s.a + t * s.ab - q).squaredNorm();
  const double r = (1.0 - t) * s.radiusA + t * s.radiusB;
  const double r2 = r * r;
  // Most segments lose by far: a product tells them apart before the division, with a margin
  // (1e-12, thousands of roundings) that lets through every score at or below the best.
  if (!(d2 <= bestScore2 * r2 * (1.0 + 1e-12)))
  {
    return;
  }
  const double score2 = d2 / r2;
  if (score2 < bestScore2 || (score2 == bestScore2 && i < best.segment))
  {
    bestScore2 = score2;
    bestDistance2 = d2;
    best.segment = i;
    best.t = t;
  }
}

SegmentSearch::Nearest SegmentSearch::nearest(const Vec3& q) const
{
  Nearest best;
  if (Nodes.empty())
  {
    return best;
  }
  // Scores are compared squared, d^2 / r^2; a box's bound is its distance^2 over its largest r^2.
  double bestScore2 = std::numeric_limits<double>::infinity();
  double bestDistance2 = bestScore2;
  auto bound2 = [&](const Node& node) {
    return (node.lo - q).cwiseMax(q - node.hi).cwiseMax(0.0).squaredNorm() * node.inverseMaxRadius2;
  };
  struct Pending
  {
    int node;
    double bound2;
  };
  Pending stack[MaxPending];
  int size = 0;
  stack[size++] = { 0, 0.0 };
  while (size > 0)
  {
    const Pending pending = stack[--size];
    if (pending.bound2 > bestScore2)
    {
      continue;
    }
    const Node& node = Nodes[pending.node];
    if (node.count > 0)
    {
      for (int r = node.first; r < node.first + node.count; ++r)
      {
        for (int i = Runs[r].first; i < Runs[r].first + Runs[r].count; ++i)
        {
          score(i, q, best, bestScore2, bestDistance2);
        }
      }
      continue;
    }
    // The nearer child last, so that it is searched first.
    Pending left{ node.left, bound2(Nodes[node.left]) }, right{ node.right, bound2(Nodes[node.right]) };
    if (left.bound2 < right.bound2)
    {
      std::swap(left, right);
    }
    for (const Pending& child : { left, right })
    {
      if (child.bound2 <= bestScore2)
      {
        stack[size++] = child;
      }
    }
  }
  best.distance = std::sqrt(bestDistance2);
  return best;
}

void SegmentSearch::candidates(const Vec3& lo, const Vec3& hi, std::vector<Candidate>& out) const
{
  // A point q of the box lies within h of its centre c, so a run scores at q at least
  // (d(c) - deviation - h) / (its largest radius), d(c) the distance from c to its chord; and
  // at most (d(c) + deviation + h) / (its smallest): some point of the run lies within its
  // deviation of the chord's point nearest c (the run goes from one end of its chord to the
  // other). The margins cover the roundings of these bounds.
  out.clear();
  const Vec3 c = 0.5 * (lo + hi);
  const double h = 0.5 * (hi - lo).norm() * (1.0 + 1e-9) + 1e-300;
  double most = std::numeric_limits<double>::infinity(); // the best score is at most this, all over the box
  struct Pending
  {
    int node;
    double least2;
  };
  auto least2 = [&](const Node& node) {
    return (node.lo - hi).cwiseMax(lo - node.hi).cwiseMax(0.0).squaredNorm() * node.inverseMaxRadius2;
  };
  Pending stack[MaxPending];
  int size = 0;
  stack[size++] = { 0, 0.0 };
  while (size > 0)
  {
    const Pending pending = stack[--size];
    if (pending.least2 > most * most)
    {
      continue;
    }
    const Node& node = Nodes[pending.node];
    if (node.count > 0)
    {
      for (int r = node.first; r < node.first + node.count; ++r)
      {
        const Run& run = Runs[r];
        if (!(run.inverseMaxRadius < std::numeric_limits<double>::infinity()))
        {
          continue; // scores infinite or undefined everywhere: never nearest
        }
        const double d = chordDistance(run, c);
        most = std::min(most, (d + run.deviation + h) * run.inverseMinRadius * (1.0 + 1e-9));
        const double least = std::max(0.0, d - run.deviation - h) * run.inverseMaxRadius * (1.0 - 1e-9);
        if (least <= most)
        {
          out.push_back({ least * least, r });
        }
      }
      continue;
    }
    Pending left{ node.left, least2(Nodes[node.left]) }, right{ node.right, least2(Nodes[node.right]) };
    if (left.least2 < right.least2)
    {
      std::swap(left, right);
    }
    for (const Pending& child : { left, right })
    {
      if (child.least2 <= most * most)
      {
        stack[size++] = child;
      }
    }
  }
  const double most2 = most * most;
  out.erase(std::remove_if(out.begin(), out.end(), [most2](const Candidate& k) { return k.leastScore2 > most2; }),
    out.end());
  std::sort(out.begin(), out.end(), [](const Candidate& x, const Candidate& y) {
    return x.leastScore2 < y.leastScore2 || (x.leastScore2 == y.leastScore2 && x.run < y.run);
  });
}

namespace
{
// A field's four values from k, in lanes.
__attribute__((always_inline)) inline Lanes lanes(const std::vector<double>& field, size_t k)
{
  Lanes v;
  std::memcpy(&v, &field[k], sizeof v);
  return v;
}

/**
 * The points of four segments (lanes from k of the fields a x, y, z, ab x, y, z and the inverse
 * squared length of ab) closest to q: their parameters t along ab, and their offsets d from q.
 */
__attribute__((always_inline)) inline void closestPoints(const std::array<const std::vector<double>*, 7>& fields,
  size_t k, const Vec3& q, Lanes& t, Lanes& dx, Lanes& dy, Lanes& dz)
{
  const Lanes ax = lanes(*fields[0], k), ay = lanes(*fields[1], k), az = lanes(*fields[2], k);
  const Lanes abx = lanes(*fields[3], k), aby = lanes(*fields[4], k), abz = lanes(*fields[5], k);
  const Lanes qx = allLanes(q.x()), qy = allLanes(q.y()), qz = allLanes(q.z());
  t = lanesMin(lanesMax(((qx - ax) * abx + (qy - ay) * aby + (qz - az) * abz) * lanes(*fields[6], k), allLanes(0.0)),
    allLanes(1.0));
  dx = ax + t * abx - qx, dy = ay + t * aby - qy, dz = az + t * abz - qz;
}
}

// (The kernels below: Lanes.h's two forms.)
__attribute__((always_inline)) inline void SegmentSearch::CellCandidates::scoreRun(
  int r, const Vec3& q, Nearest& best, double& bestScore2, double& bestDistance2) const
{
  // score()'s arithmetic, the run's four segments at once in vector lanes (the same roundings).
  const size_t k = static_cast<size_t>(r) * Quad;
  Lanes t, dx, dy, dz;
  closestPoints({ &AX, &AY, &AZ, &ABX, &ABY, &ABZ, &InverseLength2 }, k, q, t, dx, dy, dz);
  const Lanes d2 = dx * dx + dy * dy + dz * dz;
  const Lanes radius = (allLanes(1.0) - t) * lanes(RadiusA, k) + t * lanes(RadiusB, k);
  const Lanes score2 = d2 / (radius * radius);
  for (int j = 0; j < Quad; ++j)
  {
    if (score2[j] < bestScore2 || (score2[j] == bestScore2 && Index[k + j] < best.segment))
    {
      bestScore2 = score2[j];
      bestDistance2 = d2[j];
      best.segment = Index[k + j];
      best.t = t[j];
    }
  }
}

VESSELMORPH_AVX_CLONES SegmentSearch::Nearest SegmentSearch::CellCandidates::nearest(size_t cell, const Vec3& q) const
{
  // The cell's runs in the list's order, four chords at a time in vector lanes; a run is scored
  // unless its bound at q is above the best so far, and none is after one whose least is.
  Nearest best;
  double bestScore2 = std::numeric_limits<double>::infinity(), bestDistance2 = bestScore2;
  for (size_t k = Start[cell]; k < Start[cell + 1]; k += Quad)
  {
    Lanes t, dx, dy, dz;
    closestPoints(
      { &ChordAX, &ChordAY, &ChordAZ, &ChordABX, &ChordABY, &ChordABZ, &ChordInverseLength2 }, k, q, t, dx, dy, dz);
    const Lanes gap =
      lanesMax(lanesSqrt(dx * dx + dy * dy + dz * dz) * allLanes(1.0 - 1e-9) - lanes(Deviation, k), allLanes(0.0));
    const Lanes bound2 = gap * gap * lanes(InverseMaxRadius2, k) * allLanes(1.0 - 1e-9);
    for (size_t j = 0; j < Quad; ++j)
    {
      if (Least[k + j] > bestScore2)
      {
        best.distance = std::sqrt(bestDistance2);
        return best; // nor can any after it
      }
      if (!(bound2[j] > bestScore2))
      {
        scoreRun(RunIndex[k + j], q, best, bestScore2, bestDistance2);
      }
    }
  }
  best.distance = std::sqrt(bestDistance2);
  return best;
}

void SegmentSearch::nearestOfEach(ArrayView<Vec3> points, const std::function<bool(size_t)>& wanted,
  const std::function<void(size_t, const Nearest&)>& found, double cellSize) const
{
  const size_t n = points.size();
  if (Nodes.empty() || !AllRadiiFinite)
  {
    parallelFor(n, [&](size_t begin, size_t end) {
      for (size_t i = begin; i < end; ++i)
      {
        if (wanted(i))
        {
          found(i, nearest(points[i]));
        }
      }
    });
    return;
  }
  // The grid: over the wanted points' box, cells of cellSize (half the median radius by
  // default), coarser where there would be more than two cells a point.
  constexpr int NotWanted = -1, Alone = -2; // (Alone: a point with no cell, searched on its own)
  HugeBuffer<int> cellOf(n);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  size_t count = 0;
  for (size_t i = 0; i < n; ++i)
  {
    cellOf[i] = !wanted(i) ? NotWanted : points[i].allFinite() ? 0 : Alone;
    if (cellOf[i] == 0)
    {
      lo = lo.cwiseMin(points[i]);
      hi = hi.cwiseMax(points[i]);
      ++count;
    }
  }
  const Vec3 extent = hi - lo;
  if (count > 0 && !extent.allFinite())
  {
    std::replace(&cellOf[0], &cellOf[0] + n, 0, Alone); // (a box too large for a grid: each on its own)
    count = 0;
  }
  double cell = cellSize > 0.0 ? cellSize : 0.5 * MedianRadius;
  if (!(cell > 0.0) || !std::isfinite(cell))
  {
    cell = std::max(count > 0 ? extent.maxCoeff() : 0.0, 1.0) / 64.0;
  }
  auto cellsOf = [&](double size) { return ((extent / size).array().floor() + 1.0).eval(); };
  while (count > 0 && cellsOf(cell).prod() > 2.0 * static_cast<double>(count) + 64.0)
  {
    cell *= 1.25;
  }
  const Eigen::Array3d dims = count > 0 ? cellsOf(cell) : Eigen::Array3d::Ones().eval();
  const long nx = static_cast<long>(dims[0]), ny = static_cast<long>(dims[1]), nz = static_cast<long>(dims[2]);
  HugeBuffer<int> compact(static_cast<size_t>(nx * ny * nz));
  std::fill(&compact[0], &compact[0] + compact.size(), -1);
  struct Box
  {
    Vec3 lo, hi;
  };
  std::vector<Box> boxes; // of each used cell's points
  // (any split of the points into cells gives the same answers: a cell's list is its points' box's)
  const double perCell = 1.0 / cell;
  for (size_t i = 0; i < n; ++i)
  {
    if (cellOf[i] < 0)
    {
      continue;
    }
    const Eigen::Array3d at = ((points[i] - lo) * perCell).array().floor();
    const long x = std::min(static_cast<long>(at[0]), nx - 1), y = std::min(static_cast<long>(at[1]), ny - 1),
               z = std::min(static_cast<long>(at[2]), nz - 1);
    int& id = compact[static_cast<size_t>(x + nx * (y + ny * z))];
    if (id < 0)
    {
      id = static_cast<int>(boxes.size());
      boxes.push_back({ points[i], points[i] });
    }
    cellOf[i] = id;
    boxes[id].lo = boxes[id].lo.cwiseMin(points[i]);
    boxes[id].hi = boxes[id].hi.cwiseMax(points[i]);
  }
  std::vector<std::vector<Candidate>> lists(boxes.size());
  parallelFor(boxes.size(), [&](size_t begin, size_t end) {
    for (size_t k = begin; k < end; ++k)
    {
      candidates(boxes[k].lo, boxes[k].hi, lists[k]);
    }
  });
  const CellCandidates cells(lists, *this);
  parallelFor(n, [&](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i)
    {
      if (cellOf[i] == Alone)
      {
        found(i, nearest(points[i]));
      }
      if (cellOf[i] >= 0)
      {
        found(i, cells.nearest(static_cast<size_t>(cellOf[i]), points[i]));
      }
    }
  });
}

SegmentSearch::CellCandidates::CellCandidates(
  const std::vector<std::vector<Candidate>>& lists, const SegmentSearch& search)
{
  // (sized first: a dozen arrays grown one value at a time spent as long copying as filling)
  const size_t segments = Quad * search.Runs.size();
  for (auto* field : { &AX, &AY, &AZ, &ABX, &ABY, &ABZ, &InverseLength2, &RadiusA, &RadiusB })
  {
    field->reserve(segments);
  }
  Index.reserve(segments);
  size_t listed = 0;
  for (const auto& list : lists)
  {
    listed += (list.size() + Quad - 1) / Quad * Quad;
  }
  for (auto* field : { &Least, &ChordAX, &ChordAY, &ChordAZ, &ChordABX, &ChordABY, &ChordABZ, &ChordInverseLength2,
         &Deviation, &InverseMaxRadius2 })
  {
    field->reserve(listed);
  }
  RunIndex.reserve(listed);
  for (const Run& run : search.Runs)
  {
    for (int k = 0; k < Quad; ++k)
    {
      // (padded with copies of the last, which can only tie with it: the lower index wins ties anyway)
      const int i = run.first + std::min(k, run.count - 1);
      const Stored& s = search.Segments[i];
      AX.push_back(s.a.x()), AY.push_back(s.a.y()), AZ.push_back(s.a.z());
      ABX.push_back(s.ab.x()), ABY.push_back(s.ab.y()), ABZ.push_back(s.ab.z());
      InverseLength2.push_back(s.inverseLength2);
      RadiusA.push_back(s.radiusA), RadiusB.push_back(s.radiusB);
      Index.push_back(i);
    }
  }
  Start.reserve(lists.size() + 1);
  for (const auto& list : lists)
  {
    Start.push_back(Least.size());
    const size_t padded = (list.size() + Quad - 1) / Quad * Quad;
    for (size_t k = 0; k < padded; ++k)
    {
      const Candidate& candidate = list[std::min(k, list.size() - 1)];
      const Run& run = search.Runs[candidate.run];
      Least.push_back(k < list.size() ? candidate.leastScore2 : std::numeric_limits<double>::infinity());
      ChordAX.push_back(run.a.x()), ChordAY.push_back(run.a.y()), ChordAZ.push_back(run.a.z());
      ChordABX.push_back(run.ab.x()), ChordABY.push_back(run.ab.y()), ChordABZ.push_back(run.ab.z());
      ChordInverseLength2.push_back(run.inverseLength2);
      Deviation.push_back(run.deviation);
      InverseMaxRadius2.push_back(run.inverseMaxRadius * run.inverseMaxRadius);
      RunIndex.push_back(candidate.run);
    }
  }
  Start.push_back(Least.size());
}
}
