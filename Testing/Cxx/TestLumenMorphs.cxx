// Unit tests of the stenosis and aneurysm kernels and of the section measurements.
#include "IdealizedVessel.h"
#include "LumenMorphs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace vesselmorph;

namespace
{

struct Tube
{
  IdealizedCenterline centerline;
  SurfaceMesh mesh;
  VesselTree tree;
  SurfaceBinding binding;
};

/** A closed tube 20 long, radius 1; `inward`: its triangles wound the other way (normals inward). */
Tube tube(VesselShape shape = VesselShape::Straight, bool inward = false)
{
  VesselParameters p;
  p.shape = shape;
  p.length = 20.0;
  p.resolution = 48;
  Tube t;
  t.centerline = idealizedCenterline(p);
  t.mesh = sweptTube(t.centerline, p.resolution);
  if (inward)
  {
    std::vector<Triangle> flipped(t.mesh.triangles.begin(), t.mesh.triangles.end());
    for (auto& tri : flipped)
    {
      std::swap(tri[1], tri[2]);
    }
    t.mesh.triangles = std::move(flipped);
  }
  CenterlineInput input;
  input.points = t.centerline.points;
  input.radius = t.centerline.radius;
  for (const auto& line : t.centerline.lines)
  {
    input.lines.push_back({ line[0], line[1] });
  }
  t.tree = VesselTree::fromCenterlines(input);
  t.binding = SurfaceBinding::bind(t.tree, t.mesh);
  return t;
}

/** The tube with aneurysm `a`, from its outward wall normals and its wall's distance from the centre. */
HugeVector<Vec3> aneurysmOn(const Tube& t, const AneurysmParameters& a)
{
  const auto normals = outwardWallNormals(t.tree, t.binding, t.mesh);
  return applyAneurysm(t.binding, t.mesh, normals, a, nearestWallDistance(t.binding, t.mesh, a.center));
}

/**
 * Moves the tube's wall vertices along the vessel by `spacings` of its ring spacing, all round
 * or (`waving`) by sin(3 theta) of that, three waves round each ring of 48: vertices cross the
 * section planes.
 */
void shiftAlong(const Tube& t, HugeVector<Vec3>& points, double spacings, bool waving)
{
  const double pi = 3.14159265358979;
  const double ringSpacing = 2.0 * pi / 48.0;
  for (size_t i = 0; i < points.size(); ++i)
  {
    const auto& v = t.binding.vertices()[i];
    if (v.cap < 0)
    {
      const double angle = 2.0 * pi * static_cast<double>(i % 48) / 48.0;
      points[i] += spacings * ringSpacing * (waving ? std::sin(3.0 * angle) : 1.0) * t.tree.tangent(v.branch, v.s);
    }
  }
}
}

TEST(StenosisProfile, ExactAtTheCentreAndOneBeyondTheSupport)
{
  StenosisParameters p;
  p.areaReduction = 75.0;
  p.width = 2.0;
  EXPECT_DOUBLE_EQ(stenosisScale(0.0, p), 0.5);
  EXPECT_DOUBLE_EQ(stenosisScale(8.0, p), 1.0);
  EXPECT_DOUBLE_EQ(stenosisScale(-8.5, p), 1.0);
  EXPECT_LT(stenosisScale(7.9, p), 1.0);
  double previous = 0.0;
  for (double u = 0.0; u < 8.0; u += 0.1)
  {
    const double f = stenosisScale(u, p);
    EXPECT_GE(f, previous);
    previous = f;
  }
  p.profile = StenosisProfile::Cosine;
  EXPECT_DOUBLE_EQ(stenosisScale(0.0, p), 0.5);
  EXPECT_DOUBLE_EQ(stenosisScale(4.0, p), 1.0);
  EXPECT_NEAR(stenosisScale(2.0, p), 0.75, 1e-12);
}

TEST(StenosisProfile, RejectsOutOfRangeParameters)
{
  StenosisParameters p;
  p.areaReduction = 100.0;
  EXPECT_THROW(validate(p), InputError);
  p.areaReduction = -1.0;
  EXPECT_THROW(validate(p), InputError);
  p.areaReduction = 50.0;
  p.width = 0.0;
  EXPECT_THROW(validate(p), InputError);
}

TEST(TreeDistance, FollowsTheTreeThroughJunctions)
{
  VesselParameters p;
  p.shape = VesselShape::Bifurcation;
  p.length = 10.0;
  p.daughterLength = 8.0;
  const auto c = idealizedCenterline(p);
  CenterlineInput input{ c.points, {}, c.radius };
  for (const auto& line : c.lines)
  {
    input.lines.push_back({ line[0], line[1] });
  }
  const auto tree = VesselTree::fromCenterlines(input);
  const TreeDistance along(tree, { 1, 3.0 });
  EXPECT_NEAR(along({ 1, 5.0 }), 2.0, 1e-9);
  EXPECT_NEAR(along({ 2, 3.0 }), 6.0, 1e-9); // through the junction, not across the gap
  EXPECT_NEAR(along({ 0, 4.0 }), 9.0, 1e-9);
}

TEST(Stenosis, ScalesTheCentralSectionExactly)
{
  auto t = tube();
  for (double p : { 30.0, 60.0, 90.0 })
  {
    StenosisParameters s;
    s.center = { 0, 10.0 };
    s.areaReduction = p;
    s.width = 1.5;
    const auto after = applyStenosis(t.tree, t.binding, t.mesh, s);
    const auto changes = SectionMonitor(t.tree, t.binding, t.mesh, { t.tree.closestPoint(Vec3(0, 0, 10)) }).changes(after, movedVertices(t.mesh, after));
    // The section between two rings meets vertices scaled slightly less: second order in the spacing.
    EXPECT_NEAR(changes[0].areaScale, 1.0 - p / 100.0, 5e-3 * (1.0 - p / 100.0));
    EXPECT_NEAR(changes[0].radiusScale, std::sqrt(1.0 - p / 100.0), 5e-3 * std::sqrt(1.0 - p / 100.0));
    const auto moved = movedTriangles(t.mesh.triangles, movedVertices(t.mesh, after));
    EXPECT_EQ(turnedTriangles(t.mesh.triangles, after, moved, triangleNormals(t.mesh.points, t.mesh.triangles)), 0);
    HugeVector<char> expected(t.mesh.triangles.size(), 0); // every triangle with a vertex of the narrowed part
    for (size_t k = 0; k < t.mesh.triangles.size(); ++k)
    {
      const auto& tri = t.mesh.triangles[k];
      expected[k] = after[tri[0]] != t.mesh.points[tri[0]] || after[tri[1]] != t.mesh.points[tri[1]] ||
        after[tri[2]] != t.mesh.points[tri[2]];
    }
    EXPECT_EQ(moved, expected);
    const auto count = std::count(moved.begin(), moved.end(), 1);
    EXPECT_GT(count, static_cast<long>(t.mesh.triangles.size() / 3)); // 12 of the 20 units of length
    EXPECT_LT(count, static_cast<long>(2 * t.mesh.triangles.size() / 3));
    for (size_t i = 0; i < after.size(); ++i)
    {
      if (std::abs(t.mesh.points[i].z() - 10.0) >= 6.0)
      {
        EXPECT_EQ(after[i], t.mesh.points[i]);
      }
    }
  }
}

TEST(Sections, ChangesOnAnInwardFacingSurface)
{
  // Section areas come out negative where the normals face inward (as the VMTK aorta's do): the
  // change is still their ratio. A stenosis closing half the area, on both windings of one tube.
  for (const bool inward : { false, true })
  {
    auto t = tube(VesselShape::Curved, inward);
    StenosisParameters s;
    s.center = { 0, 10.0 };
    s.areaReduction = 50.0;
    s.width = 1.5;
    const auto after = applyStenosis(t.tree, t.binding, t.mesh, s);
    SectionMonitor monitor(t.tree, t.binding, t.mesh, { t.tree.closestPoint(t.tree.position(0, 10.0)) });
    const auto changes = monitor.changes(after, movedVertices(t.mesh, after));
    EXPECT_NEAR(changes[0].areaScale, 0.5, 5e-3) << inward;
    EXPECT_NEAR(changes[0].radiusScale, std::sqrt(0.5), 5e-3) << inward;
    const auto counts = monitor.lastCounts();
    EXPECT_EQ(counts.followed + counts.walked + counts.spanning, 1u) << inward;
  }
}

TEST(Aneurysm, PeakDisplacementIsTheHeight)
{
  auto t = tube(VesselShape::Curved);
  AneurysmParameters a;
  a.center = t.tree.position(0, 10.0);
  a.radius = 3.0;
  a.exponent = 2.0;
  a.height = 0.7;
  const auto after = aneurysmOn(t, a);
  double largest = 0.0;
  for (size_t i = 0; i < after.size(); ++i)
  {
    const double moved = (after[i] - t.mesh.points[i]).norm();
    largest = std::max(largest, moved);
    if ((t.mesh.points[i] - a.center).norm() >= a.radius)
    {
      EXPECT_EQ(moved, 0.0);
    }
  }
  EXPECT_NEAR(largest, 0.7, 1e-12);
  EXPECT_EQ(turnedTriangles(t.mesh.triangles, after, movedTriangles(t.mesh.triangles, movedVertices(t.mesh, after)),
              triangleNormals(t.mesh.points, t.mesh.triangles)),
    0);
  // The central section grows by about ((r + H) / r)^2 (normals are smoothed, so a little less).
  const auto changes = SectionMonitor(t.tree, t.binding, t.mesh, { t.tree.closestPoint(a.center) }).changes(after, movedVertices(t.mesh, after));
  EXPECT_NEAR(changes[0].areaScale, std::pow(1.7, 2), 0.05 * std::pow(1.7, 2));
}

TEST(Aneurysm, RejectsASphereThatMissesTheWall)
{
  auto t = tube();
  AneurysmParameters a;
  a.center = Vec3(0, 0, 10);
  a.radius = 0.5; // inside the lumen, touching no wall vertex
  EXPECT_THROW(aneurysmOn(t, a), InputError);
  a.radius = -1.0;
  EXPECT_THROW(validate(a), InputError);
}

TEST(TurnedTriangles, CountedWithTheNewNormalsOrWithoutThem)
{
  // A wave running round the tube over a stretch of it: vertices slide along their ring by up
  // to two spacings, so some triangles overlap their neighbours and turn over, others only tilt.
  auto t = tube();
  std::vector<Vec3> after(t.mesh.points.begin(), t.mesh.points.end());
  for (auto& p : after)
  {
    if (std::abs(p.z() - 10.0) < 2.0)
    {
      const double turn = 0.6 * std::sin(7.0 * p.z()) * std::sin(3.0 * std::atan2(p.y(), p.x()));
      p = Eigen::AngleAxisd(turn, Vec3::UnitZ()) * p;
    }
  }
  const auto rest = triangleNormals(t.mesh.points, t.mesh.triangles);
  const auto moved = movedTriangles(t.mesh.triangles, movedVertices(t.mesh, after));
  HugeVector<Vec3> normals;
  const int counted = turnedTriangles(t.mesh.triangles, after, moved, rest, &normals);
  int turned = 0;
  for (size_t k = 0; k < t.mesh.triangles.size(); ++k)
  {
    const auto& tri = t.mesh.triangles[k];
    auto cross = [&](ArrayView<Vec3> x) { return Vec3((x[tri[1]] - x[tri[0]]).cross(x[tri[2]] - x[tri[0]])); };
    const Vec3 before = cross(t.mesh.points), now = cross(after);
    ASSERT_NEAR((rest[k] - before.normalized()).norm(), 0.0, 1e-15) << k;
    if (moved[k])
    {
      ASSERT_NEAR((normals[k] - now.normalized()).norm(), 0.0, 1e-12) << k;
    }
    turned += before.dot(now) <= 0.0;
  }
  EXPECT_EQ(counted, turned);
  EXPECT_EQ(turnedTriangles(t.mesh.triangles, after, moved, rest), turned); // counted the same without the normals
  // And in the pass that sums the vertex normals again, with the same triangle normals to the bit.
  HugeVector<Vec3> summedWith;
  const auto restVertexNormals = vertexNormals(t.mesh.points, t.mesh.triangles);
  const auto corners = movedCorners(t.mesh.triangles, moved, t.mesh.points.size());
  EXPECT_EQ(
    MovedVertexNormals(after, t.mesh.triangles, moved, corners, restVertexNormals, rest, &summedWith).turned(), turned);
  for (size_t k = 0; k < t.mesh.triangles.size(); ++k)
  {
    if (moved[k])
    {
      ASSERT_EQ(summedWith[k], normals[k]) << k;
    }
  }
  EXPECT_GT(turned, 20);
  EXPECT_LT(turned, std::count(moved.begin(), moved.end(), 1) / 2);
}

TEST(VertexNormals, FoundAgainAroundMovedTrianglesOnly)
{
  // A stenosis over the middle of a bent tube: the vertex normals taken from the rest shape's
  // and found again only at the vertices of moved triangles are, to the bit, those found afresh.
  auto t = tube(VesselShape::Curved);
  StenosisParameters st;
  st.center = { 0, 10.0 };
  st.areaReduction = 60.0;
  st.width = 1.0;
  const auto after = applyStenosis(t.tree, t.binding, t.mesh, st);
  const auto moved = movedTriangles(t.mesh.triangles, movedVertices(t.mesh, after));
  const auto rest = vertexNormals(t.mesh.points, t.mesh.triangles);
  const auto afresh = vertexNormals(after, t.mesh.triangles);
  const auto corners = movedCorners(t.mesh.triangles, moved, t.mesh.points.size());
  const MovedVertexNormals updated(
    after, t.mesh.triangles, moved, corners, rest, triangleNormals(t.mesh.points, t.mesh.triangles));
  EXPECT_EQ(updated.turned(), 0);
  ASSERT_EQ(updated.size(), afresh.size());
  int turned = 0;
  for (size_t i = 0; i < afresh.size(); ++i)
  {
    ASSERT_EQ(updated[i], afresh[i]) << i;
    turned += (afresh[i] - rest[i]).norm() > 1e-2;
  }
  EXPECT_GT(turned, 100); // the narrowing's slopes tilted them
  EXPECT_LT(turned, static_cast<int>(afresh.size()) / 2);
}

TEST(Sections, SeedSearchesPassOverBucketsAlreadySearched)
{
  // Triangles accepted only well ahead of each place: a narrow search finds none, and a wider one
  // told so finds the triangle the full search finds.
  auto t = tube();
  const SectionIndex index(t.tree, t.binding, t.mesh);
  int compared = 0;
  for (double s = 2.0; s < 18.0; s += 0.37)
  {
    auto ahead = [&](int k) { return k % 5 == 0 && index.spans(k, 0, s + 0.3, 0.0); };
    if (index.findTriangle(0, s, 0.05, ahead) >= 0)
    {
      continue;
    }
    const int full = index.findTriangle(0, s, 0.5, ahead);
    ASSERT_GE(full, 0) << s;
    EXPECT_EQ(index.findTriangle(0, s, 0.5, ahead, 0.05), full) << s;
    EXPECT_EQ(index.findTriangle(0, s, 0.5, [](int) { return false; }, 0.05), -1);
    ++compared;
  }
  EXPECT_GT(compared, 30);
}

TEST(Sections, AreaOfATubeSection)
{
  auto t = tube();
  std::vector<Vec3> scaled(t.mesh.points.begin(), t.mesh.points.end());
  for (auto& x : scaled)
  {
    x = Vec3(2.0 * x.x(), 2.0 * x.y(), x.z());
  }
  const auto changes = SectionMonitor(t.tree, t.binding, t.mesh, { t.tree.closestPoint(Vec3(0, 0, 7.3)) }).changes(scaled, movedVertices(t.mesh, scaled));
  EXPECT_NEAR(changes[0].areaScale, 4.0, 1e-9);
  EXPECT_NEAR(changes[0].radiusScale, 2.0, 1e-9);
}

namespace
{
/** One piece of a split surface, as far as the section measurements can tell. */
struct SplitPieces : Pieces
{
  bool split() const override { return true; }
};
}

TEST(Sections, CutsWithNoVertexMovedKeepTheirRestSection)
{
  // A stenosis moves the wall within 4 widths of its centre; places up to two radii beyond are
  // measured again, and those whose rest cut kept every vertex give the rest section. The same
  // morph with every other vertex nudged by 1e-12 (so that every cut is measured) agrees. Places
  // listed twice (as paths sharing their first points give) are measured once.
  auto t = tube(VesselShape::Curved);
  std::vector<TreeLocation> where;
  for (double s = 0.5; s < 20.0; s += 0.25)
  {
    where.push_back(t.tree.closestPoint(t.tree.position(0, s)));
  }
  const size_t distinct = where.size();
  for (size_t k = 0; k < distinct; k += 3)
  {
    where.push_back(where[k]);
  }
  StenosisParameters st;
  st.center = { 0, 10.0 };
  st.areaReduction = 50.0;
  st.width = 1.0;
  const HugeVector<Vec3> narrowed = applyStenosis(t.tree, t.binding, t.mesh, st);
  HugeVector<Vec3> nudged = narrowed;
  for (size_t i = 0; i < nudged.size(); ++i)
  {
    if (nudged[i] == t.mesh.points[i])
    {
      nudged[i] += Vec3(1e-12, -1e-12, 1e-12);
    }
  }
  SectionMonitor skipping(t.tree, t.binding, t.mesh, where), measuring(t.tree, t.binding, t.mesh, where);
  const auto kept = skipping.changes(narrowed, movedVertices(t.mesh, narrowed));
  const auto measured = measuring.changes(nudged, movedVertices(t.mesh, nudged));
  EXPECT_GT(skipping.lastCounts().unmoved, 8u);
  EXPECT_EQ(measuring.lastCounts().unmoved, 0u);
  const auto counts = measuring.lastCounts();
  EXPECT_EQ(counts.followed + counts.walked + counts.spanning, distinct); // every place near the nudged wall, once
  for (size_t k = distinct; k < where.size(); ++k)
  {
    EXPECT_EQ(measured[k].areaScale, measured[3 * (k - distinct)].areaScale);
    EXPECT_EQ(measured[k].radiusScale, measured[3 * (k - distinct)].radiusScale);
  }
  int narrowedPlaces = 0;
  for (size_t k = 0; k < where.size(); ++k)
  {
    EXPECT_NEAR(kept[k].areaScale, measured[k].areaScale, 1e-9) << "s = " << where[k].s;
    EXPECT_NEAR(kept[k].radiusScale, measured[k].radiusScale, 1e-9) << "s = " << where[k].s;
    narrowedPlaces += kept[k].areaScale < 0.99;
  }
  EXPECT_GT(narrowedPlaces, 20);
}

TEST(Sections, WalkedCutsGiveTheSpanningTrianglesSections)
{
  // Along a bent tube, an aneurysm (walls moved along the vessel too), a stenosis and the wall
  // shifted along the vessel (so that vertices cross the planes): the sections followed and
  // walked over the wall from the rest cut's triangles are those cut from every triangle
  // spanning the place (what a piece of a split surface takes).
  auto t = tube(VesselShape::Curved);
  std::vector<TreeLocation> where;
  for (double s = 0.5; s < 20.0; s += 0.25)
  {
    where.push_back(t.tree.closestPoint(t.tree.position(0, s)));
  }
  AneurysmParameters a;
  a.center = t.tree.position(0, 8.0);
  a.radius = 3.0;
  a.height = 0.8;
  StenosisParameters st;
  st.center = { 0, 13.0 };
  st.areaReduction = 70.0;
  st.width = 1.0;
  // Shifted along: by a third of the ring spacing, all round or waving.
  HugeVector<Vec3> shifted(t.mesh.points.begin(), t.mesh.points.end()), waved = shifted;
  shiftAlong(t, shifted, 1.0 / 3.0, false);
  shiftAlong(t, waved, 1.0 / 3.0, true);
  const HugeVector<Vec3> aneurysm = aneurysmOn(t, a);
  const HugeVector<Vec3> stenosis = applyStenosis(t.tree, t.binding, t.mesh, st);
  for (const ArrayView<Vec3> after : { ArrayView<Vec3>(aneurysm), ArrayView<Vec3>(stenosis), ArrayView<Vec3>(shifted),
         ArrayView<Vec3>(waved) })
  {
    SectionMonitor whole(t.tree, t.binding, t.mesh, where);
    const auto walked = whole.changes(after, movedVertices(t.mesh, after));
    SectionMonitor piece(t.tree, t.binding, t.mesh, where);
    const auto spanning = piece.changes(after, movedVertices(t.mesh, after), SplitPieces());
    int changed = 0;
    for (size_t k = 0; k < where.size(); ++k)
    {
      EXPECT_NEAR(walked[k].areaScale, spanning[k].areaScale, 1e-12) << "s = " << where[k].s;
      EXPECT_NEAR(walked[k].radiusScale, spanning[k].radiusScale, 1e-12) << "s = " << where[k].s;
      changed += std::abs(walked[k].areaScale - 1.0) > 0.05;
    }
    // The whole surface found every section without a scan of the spanning triangles.
    const auto counts = whole.lastCounts();
    EXPECT_EQ(counts.spanning, 0u);
    if (after.data() == shifted.data())
    {
      // Planes less than a third of a ring spacing ahead of a ring have vertices moved across.
      EXPECT_GT(counts.walked, where.size() / 4);
      EXPECT_EQ(counts.walked + counts.followed, where.size());
    }
    else if (after.data() == waved.data())
    {
      // Every plane has some vertices moved across: the rest cut is followed round with detours.
      EXPECT_EQ(counts.followed, where.size());
      EXPECT_GT(counts.detours, where.size());
    }
    else
    {
      EXPECT_GT(changed, 8); // the morph changed sections
    }
  }
}

TEST(Sections, RepeatedSectionsAreThoseMeasuredAfresh)
{
  // A monitor takes the triangles of its last follow or walk again where they all kept their
  // sides of the plane since, and follows its last moved loop round where not. Along a bent tube,
  // the wall shifted along the vessel all round and waving (vertices cross the planes: follows
  // with detours, and walks), by successive small and large amounts: each change is, to the bit,
  // what a new monitor measures on that surface (which follows or walks from the rest cut).
  auto t = tube(VesselShape::Curved);
  std::vector<TreeLocation> where;
  for (double s = 0.5; s < 20.0; s += 0.25)
  {
    where.push_back(t.tree.closestPoint(t.tree.position(0, s)));
  }
  auto shiftedAlong = [&](double amount, bool waving) {
    HugeVector<Vec3> shifted(t.mesh.points.begin(), t.mesh.points.end());
    shiftAlong(t, shifted, amount, waving);
    return shifted;
  };
  SectionMonitor monitor(t.tree, t.binding, t.mesh, where);
  size_t walkedOrDetoured = 0, followedLast = 0;
  for (const bool waving : { false, true })
  {
    for (const double amount : { 1.0 / 3.0, 1.0 / 3.0 + 1e-6, 1.0 / 3.0 + 2e-6, 0.6 })
    {
      const auto after = shiftedAlong(amount, waving);
      const auto changes = monitor.changes(after, movedVertices(t.mesh, after));
      const auto counts = monitor.lastCounts();
      SectionMonitor fresh(t.tree, t.binding, t.mesh, where);
      const auto measured = fresh.changes(after, movedVertices(t.mesh, after));
      for (size_t k = 0; k < where.size(); ++k)
      {
        EXPECT_EQ(changes[k].areaScale, measured[k].areaScale) << "s = " << where[k].s << ", " << amount;
        EXPECT_EQ(changes[k].radiusScale, measured[k].radiusScale) << "s = " << where[k].s << ", " << amount;
      }
      EXPECT_EQ(counts.followed + counts.followedLast + counts.walked + counts.spanning + counts.repeated, where.size());
      followedLast += counts.followedLast;
      if (amount == 1.0 / 3.0)
      {
        // After a different shape: measured again.
        EXPECT_LT(counts.repeated, where.size() / 2) << waving;
        walkedOrDetoured += waving ? counts.detours : counts.walked;
      }
      else if (amount < 0.5)
      {
        // A millionth of a ring spacing further: the same triangles again (but where the plane
        // moved off every triangle of the rest cut, walked afresh).
        EXPECT_EQ(counts.followed, 0u) << waving;
        EXPECT_GT(counts.repeated, where.size() / 2) << waving;
      }
    }
  }
  EXPECT_GT(walkedOrDetoured, where.size() / 2);
  EXPECT_GT(followedLast, where.size()); // (128: from the last shift, not the rest cut)
}

TEST(Sections, SuccessiveMorphsMeasureAsAfresh)
{
  // An aneurysm growing and a stenosis closing by small and large steps on one monitor, the wall
  // also waving along the vessel (so that vertices cross the planes): its sections are followed
  // with detours and repeated in turn, and each change is, to the bit, a new monitor's.
  auto t = tube(VesselShape::Curved);
  std::vector<TreeLocation> where;
  for (double s = 0.5; s < 20.0; s += 0.25)
  {
    where.push_back(t.tree.closestPoint(t.tree.position(0, s)));
  }
  const auto normals = outwardWallNormals(t.tree, t.binding, t.mesh);
  SectionMonitor monitor(t.tree, t.binding, t.mesh, where);
  SectionMonitor::Counts seen;
  for (int step = 0; step < 24; ++step)
  {
    const double amount = 0.05 * (step % 12) + (step % 3 == 1 ? 1e-7 : 0.0);
    HugeVector<Vec3> after;
    if (step < 12)
    {
      AneurysmParameters a;
      a.center = t.tree.position(0, 9.0);
      a.radius = 3.0;
      a.height = 0.1 + amount;
      after = applyAneurysm(t.binding, t.mesh, normals, a, nearestWallDistance(t.binding, t.mesh, a.center));
    }
    else
    {
      StenosisParameters st;
      st.center = { 0, 11.0 };
      st.areaReduction = 20.0 + 100.0 * amount;
      st.width = 1.0;
      after = applyStenosis(t.tree, t.binding, t.mesh, st);
    }
    shiftAlong(t, after, 2.0 * amount, true);
    const auto moved = movedVertices(t.mesh, after);
    const auto changes = monitor.changes(after, moved);
    const auto counts = monitor.lastCounts();
    seen.repeated += counts.repeated, seen.detours += counts.detours;
    SectionMonitor fresh(t.tree, t.binding, t.mesh, where);
    const auto measured = fresh.changes(after, moved);
    for (size_t k = 0; k < where.size(); ++k)
    {
      ASSERT_EQ(changes[k].areaScale, measured[k].areaScale) << "step " << step << ", s = " << where[k].s;
      ASSERT_EQ(changes[k].radiusScale, measured[k].radiusScale) << "step " << step << ", s = " << where[k].s;
    }
  }
  EXPECT_GT(seen.repeated, where.size());
  EXPECT_GT(seen.detours, where.size());
}

TEST(Sections, SpanningSectionsOfSuccessiveMorphsMeasureAsAfresh)
{
  // A piece of a split surface cuts every section from the triangles spanning its place, kept by
  // their shared vertices after the first: a stenosis closing step by step, the wall waving along
  // the vessel, gives each time, to the bit, a new piece monitor's changes, and within rounding
  // the whole surface's (walked) ones.
  auto t = tube(VesselShape::Curved);
  std::vector<TreeLocation> where;
  for (double s = 0.5; s < 20.0; s += 0.5)
  {
    where.push_back(t.tree.closestPoint(t.tree.position(0, s)));
  }
  SectionMonitor piece(t.tree, t.binding, t.mesh, where);
  size_t spanning = 0;
  for (int step = 0; step < 6; ++step)
  {
    StenosisParameters st;
    st.center = { 0, 10.0 };
    st.areaReduction = 30.0 + 8.0 * step;
    st.width = 1.5;
    HugeVector<Vec3> after = applyStenosis(t.tree, t.binding, t.mesh, st);
    shiftAlong(t, after, 0.1 * step, true);
    const auto moved = movedVertices(t.mesh, after);
    const auto changes = piece.changes(after, moved, SplitPieces());
    spanning += piece.lastCounts().spanning;
    SectionMonitor freshPiece(t.tree, t.binding, t.mesh, where);
    const auto measured = freshPiece.changes(after, moved, SplitPieces());
    SectionMonitor whole(t.tree, t.binding, t.mesh, where);
    const auto walked = whole.changes(after, moved);
    int narrowed = 0;
    for (size_t k = 0; k < where.size(); ++k)
    {
      ASSERT_EQ(changes[k].areaScale, measured[k].areaScale) << "step " << step << ", s = " << where[k].s;
      ASSERT_EQ(changes[k].radiusScale, measured[k].radiusScale) << "step " << step << ", s = " << where[k].s;
      EXPECT_NEAR(changes[k].areaScale, walked[k].areaScale, 1e-12) << "step " << step << ", s = " << where[k].s;
      narrowed += changes[k].areaScale < 0.9;
    }
    EXPECT_GT(narrowed, 3) << "step " << step;
  }
  // (where vertices crossed the planes: the others keep their rest cut's triangles)
  EXPECT_GT(spanning, 2 * where.size());
}
