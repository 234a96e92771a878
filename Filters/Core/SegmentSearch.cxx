#include "SegmentSearch.h"

#include "HugePages.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>

namespace vesselmorph
{
namespace
{
constexpr int LeafSize = 16;
// Median splits keep the tree balanced: a search holds at most its depth plus one pending nodes.
constexpr int MaxPending = 64;
}

SegmentSearch::SegmentSearch(const std::vector<RadiusSegment>& segments)
{
  std::vector<Stored> stored;
  stored.reserve(segments.size());
  for (size_t i = 0; i < segments.size(); ++i)
  {
    const auto& s = segments[i];
    const Vec3 ab = s.b - s.a;
    const double length2 = ab.squaredNorm();
    stored.push_back({ s.a, ab, length2 > 0.0 ? 1.0 / length2 : 0.0, s.radiusA, s.radiusB, static_cast<int>(i) });
  }
  if (!stored.empty())
  {
    Nodes.reserve(2 * stored.size() / LeafSize + 2);
    build(stored, 0, static_cast<int>(stored.size()));
  }
  Segments = std::move(stored);
  for (const Stored& s : Segments)
  {
    const double a = std::abs(s.radiusA), b = std::abs(s.radiusB);
    const double smaller = (s.radiusA > 0.0) == (s.radiusB > 0.0) ? std::min(a, b) : 0.0;
    InverseRadii.push_back({ 1.0 / std::max(a, b), 1.0 / smaller });
  }
  std::vector<double> radii;
  for (const auto& segment : segments)
  {
    AllRadiiFinite = AllRadiiFinite && std::isfinite(segment.radiusA) && std::isfinite(segment.radiusB);
    radii.push_back(std::abs(segment.radiusA));
  }
  if (!radii.empty())
  {
    std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
    MedianRadius = radii[radii.size() / 2];
  }
}

int SegmentSearch::build(std::vector<Stored>& segments, int begin, int end)
{
  Node node;
  node.lo = node.hi = segments[begin].a;
  node.maxRadius2 = 0.0;
  Vec3 centreLo = Vec3::Constant(std::numeric_limits<double>::infinity()), centreHi = -centreLo;
  for (int i = begin; i < end; ++i)
  {
    const auto& s = segments[i];
    const Vec3 b = s.a + s.ab;
    node.lo = node.lo.cwiseMin(s.a).cwiseMin(b);
    node.hi = node.hi.cwiseMax(s.a).cwiseMax(b);
    node.maxRadius2 = std::max({ node.maxRadius2, s.radiusA * s.radiusA, s.radiusB * s.radiusB });
    const Vec3 centre = s.a + 0.5 * s.ab;
    centreLo = centreLo.cwiseMin(centre);
    centreHi = centreHi.cwiseMax(centre);
  }
  node.inverseMaxRadius2 = 1.0 / node.maxRadius2; // infinite for zero radii: nothing there wins
  const int id = static_cast<int>(Nodes.size());
  Nodes.push_back(node);
  if (end - begin <= LeafSize)
  {
    Nodes[id].first = begin;
    Nodes[id].count = end - begin;
    return id;
  }
  // Halve along the longest extent of the segments' midpoints.
  int axis = 0;
  (centreHi - centreLo).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(segments.begin() + begin, segments.begin() + mid, segments.begin() + end,
    [axis](const Stored& x, const Stored& y) {
      const double cx = x.a[axis] + 0.5 * x.ab[axis], cy = y.a[axis] + 0.5 * y.ab[axis];
      return cx < cy || (cx == cy && x.index < y.index);
    });
  const int left = build(segments, begin, mid);
  const int right = build(segments, mid, end);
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
  if (score2 < bestScore2 || (score2 == bestScore2 && s.index < best.segment))
  {
    bestScore2 = score2;
    bestDistance2 = d2;
    best.segment = s.index;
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
      for (int i = node.first; i < node.first + node.count; ++i)
      {
        score(i, q, best, bestScore2, bestDistance2);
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
  // A point q of the box lies within h of its centre c, so a segment scores at q at least
  // (d(c) - h) / (its larger radius) and at most (d(c) + h) / (its smaller one). The margins
  // cover the roundings of these bounds.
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
      for (int i = node.first; i < node.first + node.count; ++i)
      {
        const auto [inverseLarger, inverseSmaller] = InverseRadii[i];
        if (!(inverseLarger < std::numeric_limits<double>::infinity()))
        {
          continue; // scores infinite or undefined everywhere: never nearest
        }
        const Stored& s = Segments[i];
        const double t = std::clamp((c - s.a).dot(s.ab) * s.inverseLength2, 0.0, 1.0);
        const double d = (s.a + t * s.ab - c).norm();
        most = std::min(most, (d + h) * inverseSmaller * (1.0 + 1e-9)); // (infinite for a zero or changing sign)
        const double least = std::max(0.0, d - h) * inverseLarger * (1.0 - 1e-9);
        if (least <= most)
        {
          out.push_back({ least * least, i });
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
    return x.leastScore2 < y.leastScore2 || (x.leastScore2 == y.leastScore2 && x.segment < y.segment);
  });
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
  for (size_t i = 0; i < n; ++i)
  {
    if (cellOf[i] < 0)
    {
      continue;
    }
    const Eigen::Array3d at = ((points[i] - lo) / cell).array().floor();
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
  const CellCandidates cells(lists, Segments);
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
  const std::vector<std::vector<Candidate>>& lists, const std::vector<Stored>& segments)
{
  const size_t n = segments.size();
  std::vector<int> leafOf(n); // of each segment of the constructor's list
  for (size_t leaf = 0; leaf < n; ++leaf)
  {
    leafOf[segments[leaf].index] = static_cast<int>(leaf);
  }
  auto followsOn = [](const Stored& earlier, const Stored& later) {
    return (earlier.a + earlier.ab - later.a).squaredNorm() <= 1e-18 * earlier.ab.squaredNorm();
  };
  struct Chord
  {
    Vec3 a, ab;
    double inverseLength2, deviation, inverseMaxRadius2;
  };
  auto distanceFrom = [](const Chord& chord, const Vec3& p) {
    const double t = std::clamp((p - chord.a).dot(chord.ab) * chord.inverseLength2, 0.0, 1.0);
    return (chord.a + t * chord.ab - p).norm();
  };
  std::vector<Chord> chords;
  std::vector<int> runOf(n); // of each segment in leaf order
  for (size_t first = 0; first < n;)
  {
    size_t count = 1;
    while (count < Quad && first + count < n && followsOn(segments[leafOf[first + count - 1]], segments[leafOf[first + count]]))
    {
      ++count;
    }
    const Stored& start = segments[leafOf[first]];
    const Stored& end = segments[leafOf[first + count - 1]];
    Chord chord{ start.a, end.a + end.ab - start.a, 0.0, 0.0, 0.0 };
    const double length2 = chord.ab.squaredNorm();
    chord.inverseLength2 = length2 > 0.0 ? 1.0 / length2 : 0.0;
    double maxRadius = 0.0, scale = 0.0;
    for (size_t k = 0; k < count; ++k)
    {
      const Stored& s = segments[leafOf[first + k]];
      for (const Vec3& p : { s.a, Vec3(s.a + s.ab) })
      {
        chord.deviation = std::max(chord.deviation, distanceFrom(chord, p));
        scale = std::max(scale, p.cwiseAbs().maxCoeff());
      }
      maxRadius = std::max({ maxRadius, std::abs(s.radiusA), std::abs(s.radiusB) });
      runOf[leafOf[first + k]] = static_cast<int>(chords.size());
    }
    // (margins far above the roundings of these distances and of the scores they bound)
    chord.deviation = chord.deviation * (1.0 + 1e-9) + 1e-9 * scale;
    chord.inverseMaxRadius2 = 1.0 / (maxRadius * maxRadius); // (infinite for zero radii: scored, never winning)
    chords.push_back(chord);
    for (size_t k = 0; k < Quad; ++k)
    {
      // (padded with copies of the last, which can only tie with it: the lower index wins ties anyway)
      const Stored& s = segments[leafOf[first + std::min(k, count - 1)]];
      AX.push_back(s.a.x()), AY.push_back(s.a.y()), AZ.push_back(s.a.z());
      ABX.push_back(s.ab.x()), ABY.push_back(s.ab.y()), ABZ.push_back(s.ab.z());
      InverseLength2.push_back(s.inverseLength2);
      RadiusA.push_back(s.radiusA), RadiusB.push_back(s.radiusB);
      Index.push_back(s.index);
    }
    first += count;
  }
  // A cell's runs in the order of their first candidate, whose least score is the run's there.
  std::vector<size_t> listedIn(chords.size(), lists.size());
  std::vector<std::pair<double, int>> runs;
  Start.reserve(lists.size() + 1);
  for (size_t cell = 0; cell < lists.size(); ++cell)
  {
    Start.push_back(Least.size());
    runs.clear();
    for (const Candidate& candidate : lists[cell])
    {
      const int r = runOf[candidate.segment];
      if (listedIn[r] != cell)
      {
        listedIn[r] = cell;
        runs.push_back({ candidate.leastScore2, r });
      }
    }
    const size_t padded = (runs.size() + Quad - 1) / Quad * Quad;
    for (size_t k = 0; k < padded; ++k)
    {
      const auto [least, r] = runs[std::min(k, runs.size() - 1)];
      const Chord& chord = chords[r];
      Least.push_back(k < runs.size() ? least : std::numeric_limits<double>::infinity());
      ChordAX.push_back(chord.a.x()), ChordAY.push_back(chord.a.y()), ChordAZ.push_back(chord.a.z());
      ChordABX.push_back(chord.ab.x()), ChordABY.push_back(chord.ab.y()), ChordABZ.push_back(chord.ab.z());
      ChordInverseLength2.push_back(chord.inverseLength2);
      Deviation.push_back(chord.deviation);
      InverseMaxRadius2.push_back(chord.inverseMaxRadius2);
      Run.push_back(r);
    }
  }
  Start.push_back(Least.size());
}

namespace
{
using Lanes = Eigen::Array<double, 4, 1>;
Eigen::Map<const Lanes> lanes(const std::vector<double>& field, size_t k) { return Eigen::Map<const Lanes>(&field[k]); }
}

inline void SegmentSearch::CellCandidates::scoreRun(
  int r, const Vec3& q, Nearest& best, double& bestScore2, double& bestDistance2) const
{
  // score()'s arithmetic, the run's four segments at once in vector lanes (the same roundings).
  const size_t k = static_cast<size_t>(r) * Quad;
  const Lanes ax = lanes(AX, k), ay = lanes(AY, k), az = lanes(AZ, k);
  const Lanes abx = lanes(ABX, k), aby = lanes(ABY, k), abz = lanes(ABZ, k);
  const Lanes t =
    (((q.x() - ax) * abx + (q.y() - ay) * aby + (q.z() - az) * abz) * lanes(InverseLength2, k)).max(0.0).min(1.0);
  const Lanes dx = ax + t * abx - q.x(), dy = ay + t * aby - q.y(), dz = az + t * abz - q.z();
  const Lanes d2 = dx * dx + dy * dy + dz * dz;
  const Lanes radius = (1.0 - t) * lanes(RadiusA, k) + t * lanes(RadiusB, k);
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

SegmentSearch::Nearest SegmentSearch::CellCandidates::nearest(size_t cell, const Vec3& q) const
{
  // The cell's runs in the list's order, four chords at a time in vector lanes; a run is scored
  // unless its bound at q is above the best so far, and none is after one whose least is.
  Nearest best;
  double bestScore2 = std::numeric_limits<double>::infinity(), bestDistance2 = bestScore2;
  for (size_t k = Start[cell]; k < Start[cell + 1]; k += Quad)
  {
    const Lanes ax = lanes(ChordAX, k), ay = lanes(ChordAY, k), az = lanes(ChordAZ, k);
    const Lanes abx = lanes(ChordABX, k), aby = lanes(ChordABY, k), abz = lanes(ChordABZ, k);
    const Lanes t = (((q.x() - ax) * abx + (q.y() - ay) * aby + (q.z() - az) * abz) * lanes(ChordInverseLength2, k))
                      .max(0.0)
                      .min(1.0);
    const Lanes dx = ax + t * abx - q.x(), dy = ay + t * aby - q.y(), dz = az + t * abz - q.z();
    const Lanes gap = ((dx * dx + dy * dy + dz * dz).sqrt() * (1.0 - 1e-9) - lanes(Deviation, k)).max(0.0);
    const Lanes bound2 = gap * gap * lanes(InverseMaxRadius2, k) * (1.0 - 1e-9);
    for (size_t j = 0; j < Quad; ++j)
    {
      if (Least[k + j] > bestScore2)
      {
        best.distance = std::sqrt(bestDistance2);
        return best; // nor can any after it
      }
      if (!(bound2[j] > bestScore2))
      {
        scoreRun(Run[k + j], q, best, bestScore2, bestDistance2);
      }
    }
  }
  best.distance = std::sqrt(bestDistance2);
  return best;
}
}
