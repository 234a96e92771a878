"""Stenosis: exact area reduction at the centre, nothing moves beyond 4 sigma, arrays and topology kept."""
import math

import numpy as np

import vesselmorph_testing as vt
from paraview.simple import GenerateSurfaceNormals, IdealizedVessel, OutputPort, Stenosis, VesselModel

vt.require_plugin()

vessel = IdealizedVessel(Shape=0, Radius=1.0, Length=20.0, Resolution=48)
surface = vt.fetch(vessel, 0)
before = np.asarray(surface.Points)
tris = vt.triangles(surface)
area_before = vt.section_area(surface, (0, 0, 10), (0, 0, 1))
sigma = 1.5

# One filter driven through the severities (it keeps the band its centre, width and profile reach).
stenosis = Stenosis(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), Center=[0.3, 0.2, 10.0], Width=sigma)
for p in (30, 50, 70, 90):
    stenosis.AreaReduction = p
    out = vt.fetch(stenosis, 0)
    after = np.asarray(out.Points)
    ratio = vt.section_area(out, (0, 0, 10), (0, 0, 1)) / area_before
    vt.check_close(ratio, 1 - p / 100.0, 0.02 * (1 - p / 100.0), "p=%d: section area ratio at the centre" % p)
    moved = np.linalg.norm(after - before, axis=1)
    far = np.abs(before[:, 2] - 10.0) > 4 * sigma
    vt.check(moved[far].max() == 0.0, "p=%d: nothing moves beyond 4 sigma (max %.3g)" % (p, moved[far].max()))
    # Monotone: the wall radius grows with distance from the centre.
    radius = np.hypot(after[:, 0], after[:, 1])
    wall = np.abs(np.hypot(before[:, 0], before[:, 1]) - 1.0) < 1e-9
    order = np.argsort(np.abs(before[wall, 2] - 10.0))
    vt.check(np.all(np.diff(radius[wall][order]) >= -1e-9), "p=%d: radius grows monotonically away from the centre" % p)
    vt.check(np.array_equal(vt.triangles(out), tris), "p=%d: same cells and connectivity" % p)
    b, nm, inc = vt.edge_report(vt.triangles(out))
    vt.check(b == 0 and nm == 0 and inc == 0, "p=%d: output watertight and oriented" % p)
    vt.check(vt.signed_volume(after, tris) > 0, "p=%d: no inversion (positive volume)" % p)
    caps = np.asarray(out.CellData["ModelFaceID"]) > 1
    cap_points = np.unique(tris[caps])
    vt.check(np.array_equal(after[cap_points], before[cap_points]), "p=%d: caps untouched" % p)
    c = vt.fetch(stenosis, 1)
    z = np.asarray(c.Points)[:, 2]
    centre = np.argmin(np.abs(z - 10.0))
    area = np.asarray(c.PointData["CenterlineSectionArea"])
    r = np.asarray(c.PointData["MaximumInscribedSphereRadius"])
    vt.check_close(area[centre] / math.pi, 1 - p / 100.0, 0.02, "p=%d: centerline section area updated" % p)
    vt.check_close(r[centre], math.sqrt(1 - p / 100.0), 0.02, "p=%d: centerline radius updated" % p)
    vt.check(np.all(area[np.abs(z - 10) > 4 * sigma + 1] == area[0]), "p=%d: far centerline areas unchanged" % p)
    for array in ("BranchId", "Path", "GlobalNodeId", "CenterlineId"):
        vt.check(vt.has_array(c, "POINTS", array), "p=%d: centerline array %s passed" % (p, array))

# The same filter with a new width, centre and profile: what a new filter of those settings gives, to the bit.
for change in ({"Width": 2.5}, {"Center": [0.1, 0.0, 7.0]}, {"Profile": "Cosine"}, {"AreaReduction": 45}):
    for name, value in change.items():
        setattr(stenosis, name, value)
    fresh = Stenosis(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), Center=list(stenosis.Center),
                     AreaReduction=stenosis.AreaReduction, Width=stenosis.Width, Profile=stenosis.Profile)
    vt.check(np.array_equal(np.asarray(vt.fetch(stenosis, 0).Points), np.asarray(vt.fetch(fresh, 0).Points)),
             "after %s: the driven filter's surface is a new filter's" % change)

# With point normals (summed again only around the moved triangles): changes that move the same
# vertices and changes that move others give a new filter's normals, to the bit.
with_normals = GenerateSurfaceNormals(Input=OutputPort(vessel, 0), Splitting=0)
rest_normals = np.asarray(vt.fetch(with_normals, 0).PointData["Normals"])
driven = Stenosis(Input=with_normals, Centerlines=OutputPort(vessel, 1), Center=[0.3, 0.2, 10.0], Width=sigma)
for change in ({"AreaReduction": 50}, {"AreaReduction": 55}, {"Center": [0.1, 0.0, 7.0]}, {"Width": 2.5},
               {"AreaReduction": 60}):
    for name, value in change.items():
        setattr(driven, name, value)
    fresh = Stenosis(Input=with_normals, Centerlines=OutputPort(vessel, 1), Center=list(driven.Center),
                     AreaReduction=driven.AreaReduction, Width=driven.Width)
    normals = np.asarray(vt.fetch(driven, 0).PointData["Normals"])
    vt.check(np.array_equal(normals, np.asarray(vt.fetch(fresh, 0).PointData["Normals"])),
             "after %s: the driven filter's point normals are a new filter's" % change)
    turned = np.abs(normals - rest_normals).max()
    vt.check(turned > 0.05, "after %s: the point normals turned (by up to %.3g)" % (change, turned))

# Cosine profile: zero beyond 2 sigma, same exact centre.
cosine = Stenosis(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), Center=[0, 0, 10],
                  AreaReduction=60, Width=sigma, Profile="Cosine")
out = vt.fetch(cosine, 0)
moved = np.linalg.norm(np.asarray(out.Points) - before, axis=1)
vt.check(moved[np.abs(before[:, 2] - 10) > 2 * sigma].max() == 0.0, "cosine: nothing moves beyond 2 sigma")
vt.check_close(vt.section_area(out, (0, 0, 10), (0, 0, 1)) / area_before, 0.4, 0.008, "cosine: area ratio")

# Only the vessel the centre lies on: a stenosis on one daughter leaves the other alone.
y = IdealizedVessel(Shape=2, Radius=1.0, Length=8.0, DaughterLength=8.0, BifurcationAngle=70.0)
model = vt.fetch(VesselModel(Input=OutputPort(y, 0), Centerlines=OutputPort(y, 1)), 0)
branch = np.asarray(model.PointData["BranchId"])
ybefore = np.asarray(model.Points)
ycentre = vt.fetch(y, 1)
cpts, cb, cpath = (np.asarray(ycentre.Points), np.asarray(ycentre.PointData["BranchId"]),
                   np.asarray(ycentre.PointData["Path"]))
centre = cpts[np.flatnonzero(cb == 1)[np.argmin(np.abs(cpath[cb == 1] - 4.0))]]
ys = Stenosis(Input=OutputPort(y, 0), Centerlines=OutputPort(y, 1), Center=list(centre), AreaReduction=75, Width=0.8)
ymoved = np.linalg.norm(np.asarray(vt.fetch(ys, 0).Points) - ybefore, axis=1)
vt.check(ymoved[branch == 2].max() == 0.0 and ymoved[branch == 0].max() == 0.0,
         "bifurcation: trunk and other daughter untouched")
vt.check(ymoved[branch == 1].max() > 0.3, "bifurcation: the stenosed daughter narrows")

# A real model: SimVascular's aorto-iliac demo, 50 % at a point of the aorta.
model_dir = vt.shared_data("models/sv_demo_aortoiliac")
from paraview.simple import OpenDataFile  # noqa: E402
real = OpenDataFile(model_dir + "/model_surface.vtp")
lines = OpenDataFile(model_dir + "/centerlines.vtp")
rc = vt.fetch(lines)
rp = np.asarray(rc.Points)
k = len(rp) // 4
tangent = rp[k + 3] - rp[k - 3]
tangent /= np.linalg.norm(tangent)
real_before = vt.fetch(real)
for p in (50, 70):
    rs = Stenosis(Input=real, Centerlines=lines, Center=list(rp[k]), AreaReduction=p, Width=0.6)
    ratio = vt.section_area(vt.fetch(rs, 0), rp[k], tangent) / vt.section_area(real_before, rp[k], tangent)
    vt.check_close(ratio, 1 - p / 100.0, 0.02 * (1 - p / 100.0), "SimVascular demo: p=%d area ratio at the centre" % p)
    out = vt.fetch(rs, 0)
    vt.check(out.GetNumberOfPoints() == real_before.GetNumberOfPoints() and
             vt.has_array(out, "CELLS", "ModelFaceID") and vt.has_array(out, "CELLS", "Normals"),
             "SimVascular demo: points and arrays (ModelFaceID, Normals) kept")
    # The cell normals are the narrowed surface's own, not the input's (to the rounding of its
    # float coordinates: the filter computes them before storing the points).
    points, tris = np.asarray(out.Points), vt.triangles(out)
    expected = np.cross(points[tris[:, 1]] - points[tris[:, 0]], points[tris[:, 2]] - points[tris[:, 0]])
    expected /= np.linalg.norm(expected, axis=1)[:, None]
    normals = np.asarray(out.CellData["Normals"])
    vt.check_close(float(np.abs(normals - expected).max()), 0.0, 1e-4, "SimVascular demo: cell normals of the new shape")
    vt.check(float(np.abs(np.asarray(real_before.CellData["Normals"]) - normals).max()) > 0.01,
             "SimVascular demo: the narrowing turned some cell normals")

# The same filter moved along the aorta: the triangles narrowed first are back at rest, with the
# rest shape's normals, and the newly narrowed ones have theirs.
rs.Center = list(rp[k + len(rp) // 8])
out = vt.fetch(rs, 0)
points, tris = np.asarray(out.Points), vt.triangles(out)
expected = np.cross(points[tris[:, 1]] - points[tris[:, 0]], points[tris[:, 2]] - points[tris[:, 0]])
expected /= np.linalg.norm(expected, axis=1)[:, None]
vt.check_close(float(np.abs(np.asarray(out.CellData["Normals"]) - expected).max()), 0.0, 1e-4,
               "SimVascular demo: cell normals after the stenosis moved")

vt.finish()
