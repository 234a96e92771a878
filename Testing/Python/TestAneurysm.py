"""Aneurysm: maximum displacement equals Height, nothing moves beyond R, monotone falloff, chains."""
import numpy as np

import vesselmorph_testing as vt
from paraview.simple import Aneurysm, IdealizedVessel, OutputPort, Stenosis

vt.require_plugin()

vessel = IdealizedVessel(Shape=0, Radius=1.0, Length=20.0, Resolution=48)
surface = vt.fetch(vessel, 0)
before = np.asarray(surface.Points)
tris = vt.triangles(surface)
# One filter through every setting: what it keeps between updates (the wall's normals, its
# distance from the centre, the band of vertices it moves) must follow the parameters.
aneurysm = Aneurysm(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), Center=[0.2, -0.1, 10.0])
for height, radius, exponent, centre in ((0.5, 3.0, 2.0, (0, 0, 10.0)), (2.0, 4.0, 1.5, (0, 0, 10.0)),
                                         (1.0, 2.5, 3.0, (0, 0, 10.0)), (1.0, 2.5, 3.0, (0, 0, 7.3)),
                                         (1.5, 2.5, 3.0, (0, 0, 7.3)), (1.5, 2.5, 2.0, (0, 0, 7.3))):
    label = "H=%g R=%g lambda=%g at z=%g" % (height, radius, exponent, centre[2])
    centre = np.array(centre)
    aneurysm.Center = [0.2, -0.1, centre[2]]
    aneurysm.Radius, aneurysm.Exponent, aneurysm.Height = radius, exponent, height
    out = vt.fetch(aneurysm, 0)
    after = np.asarray(out.Points)
    moved = np.linalg.norm(after - before, axis=1)
    distance = np.linalg.norm(before - centre, axis=1)
    vt.check_close(moved.max(), height, 1e-9 * height, "%s: maximum displacement = Height" % label)
    vt.check(moved[distance >= radius].max() == 0.0, "%s: nothing moves at or beyond R" % label)
    inside = (distance < radius) & (moved > 0)
    order = np.argsort(distance[inside])
    vt.check(np.all(np.diff(moved[inside][order]) <= 1e-9), "%s: displacement falls off monotonically" % label)
    expected = height * (1 - distance[inside] / radius) ** exponent / (1 - distance.min() / radius) ** exponent
    vt.check(np.allclose(moved[inside], expected, rtol=1e-6), "%s: falloff (1 - d/R)^lambda" % label)
    radial = np.hypot(after[:, 0], after[:, 1]) - np.hypot(before[:, 0], before[:, 1])
    vt.check(np.all(radial[inside] > 0), "%s: the wall moves outward" % label)
    b, nm, inc = vt.edge_report(vt.triangles(out))
    vt.check(b == 0 and nm == 0 and inc == 0 and np.array_equal(vt.triangles(out), tris),
             "%s: same connectivity, watertight" % label)
    c = vt.fetch(aneurysm, 1)
    z = np.asarray(c.Points)[:, 2]
    area = np.asarray(c.PointData["CenterlineSectionArea"])
    k = np.argmin(np.abs(z - centre[2]))
    measured = vt.section_area(out, (0, 0, z[k]), (0, 0, 1)) / vt.section_area(surface, (0, 0, z[k]), (0, 0, 1))
    vt.check_close(area[k] / area[0], measured, 0.03 * measured, "%s: centerline section area follows the wall" % label)

# A Radius the wall is out of reach of is refused; the one before it then works again.
aneurysm.Radius = 0.5
aneurysm.UpdatePipeline()
vt.check(aneurysm.GetDataInformation().GetNumberOfPoints() == 0, "a Radius that reaches no wall vertex is refused")
aneurysm.Radius = 2.5
moved = np.linalg.norm(np.asarray(vt.fetch(aneurysm, 0).Points) - before, axis=1)
vt.check_close(moved.max(), 1.5, 1e-9, "Radius restored after a refusal: maximum displacement = Height")

# Saccular: no snapping, centre on the wall: one side bulges, the opposite side stays.
sac = Aneurysm(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), Center=[1.0, 0.0, 10.0],
               SnapToCenterline=0, Radius=1.5, Exponent=2.0, Height=1.2)
moved = np.linalg.norm(np.asarray(vt.fetch(sac, 0).Points) - before, axis=1)
vt.check_close(moved.max(), 1.2, 1e-9, "saccular: maximum displacement = Height")
vt.check(moved[before[:, 0] < -0.2].max() == 0.0, "saccular: the far side of the vessel does not move")

# Chain aneurysm -> stenosis -> aneurysm (fusiform pair) on a bifurcation: topology and arrays survive.
y = IdealizedVessel(Shape=2, Radius=1.0, Length=8.0, DaughterLength=8.0)
ybefore = vt.fetch(y, 0)
a1 = Aneurysm(Input=OutputPort(y, 0), Centerlines=OutputPort(y, 1), Center=[0, 0, 4], Radius=2.5, Height=0.8)
s = Stenosis(Input=OutputPort(a1, 0), Centerlines=OutputPort(a1, 1), Center=[2.0, 0, 11.0], AreaReduction=50, Width=0.7)
a2 = Aneurysm(Input=OutputPort(s, 0), Centerlines=OutputPort(s, 1), Center=[0, 0, 5.5], Radius=2.5, Height=0.8)
chained = vt.fetch(a2, 0)
b, nm, inc = vt.edge_report(vt.triangles(chained))
vt.check(b == 0 and nm == 0 and inc == 0, "chain: watertight and oriented")
vt.check(np.array_equal(vt.triangles(chained), vt.triangles(ybefore)), "chain: connectivity of the input")
vt.check(np.array_equal(np.asarray(chained.CellData["ModelFaceID"]), np.asarray(ybefore.CellData["ModelFaceID"])),
         "chain: ModelFaceID passed through")
cl = vt.fetch(a2, 1)
for array in ("BranchId", "BifurcationId", "Path", "CenterlineId", "GlobalNodeId", "CenterlineSectionArea"):
    vt.check(vt.has_array(cl, "POINTS", array), "chain: centerline array %s" % array)
vt.check(vt.signed_volume(np.asarray(chained.Points), vt.triangles(chained)) >
         vt.signed_volume(np.asarray(ybefore.Points), vt.triangles(ybefore)), "chain: two bulges add volume")

# Bad parameters fail the request with a message.
bad = Aneurysm(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), Center=[0, 0, 10], Radius=-1.0)
bad.UpdatePipeline()
vt.check(bad.GetDataInformation().GetNumberOfPoints() == 0, "negative Radius is refused")
far = Aneurysm(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), Center=[50, 0, 10])
far.UpdatePipeline()
vt.check(far.GetDataInformation().GetNumberOfPoints() == 0, "a centre far from the vessel is refused")
full = Stenosis(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), Center=[0, 0, 10], AreaReduction=100)
full.UpdatePipeline()
vt.check(full.GetDataInformation().GetNumberOfPoints() == 0, "a 100 % stenosis is refused")

# A real model: the VMTK aorta (open, in mm), a fusiform bulge on the abdominal aorta.
from paraview.simple import OpenDataFile  # noqa: E402
surface_file = vt.shared_data("models/vmtk_aorta/aorta-surface.vtp")
real = OpenDataFile(surface_file)
lines = OpenDataFile(vt.shared_data("models/vmtk_aorta/aorta-centerline.vtp"))
rp = np.asarray(vt.fetch(lines).Points)
centre = rp[60]
real_before = np.asarray(vt.fetch(real).Points)
bulge = Aneurysm(Input=real, Centerlines=lines, Center=list(centre), Radius=15.0, Exponent=2.0, Height=4.0)
real_after = np.asarray(vt.fetch(bulge, 0).Points)
moved = np.linalg.norm(real_after - real_before, axis=1)
snapped = np.linalg.norm(np.asarray(vt.fetch(lines).Points) - centre, axis=1).min()
distance = np.linalg.norm(real_before - centre, axis=1)
vt.check_close(moved.max(), 4.0, 1e-4, "VMTK aorta: maximum displacement = Height (float32 points)")
# This surface is oriented inward: the bulge must still go outward, away from the centerline.
cl = np.asarray(vt.fetch(lines).Points)
near = moved > 1.0
def to_centerline(points):
    return np.array([np.linalg.norm(cl - x, axis=1).min() for x in points])
vt.check(np.all(to_centerline(real_after[near]) > to_centerline(real_before[near])),
         "VMTK aorta (inward-oriented surface): the wall moves away from the centerline")
vt.check(moved[distance >= 15.0 + snapped + 1e-9].max() == 0.0, "VMTK aorta: nothing moves beyond R")
# The sections re-measured on the inward-facing wall (signed areas come out negative there): the
# area grows at the bulge and stays where the sphere leaves the wall alone.
before_area = np.asarray(vt.fetch(Aneurysm(Input=real, Centerlines=lines, Center=list(centre), Radius=15.0,
                                           Exponent=2.0, Height=1e-9), 1).PointData["CenterlineSectionArea"])
after_area = np.asarray(vt.fetch(bulge, 1).PointData["CenterlineSectionArea"])
growth = after_area / before_area
print("VMTK aorta: section area at the bulge x%.3f, largest x%.3f" % (growth[60], growth.max()))
vt.check(growth[60] > 1.5, "VMTK aorta: the section at the bulge's centre grows (x%.3f)" % growth[60])
vt.check(np.all(growth[np.linalg.norm(cl - centre, axis=1) > 15.0 + 10.0] == 1.0),
         "VMTK aorta: sections well away from the sphere keep their area")
vt.finish()
