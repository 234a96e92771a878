"""Tortuosity: the handle reaches the target, pinned points stay, the surface stays closed and unfolded."""
import os

import numpy as np

import vesselmorph_testing as vt
from paraview.simple import (CreateView, Delete, IdealizedVessel, OpenDataFile, OutputPort, SaveScreenshot, Show,
                             Tortuosity, Tube)

vt.require_plugin()


def normals(points, tris):
    return np.cross(points[tris[:, 1]] - points[tris[:, 0]], points[tris[:, 2]] - points[tris[:, 0]])


def check_surface(label, before, out):
    tris = vt.triangles(before)
    after = np.asarray(out.Points)
    vt.check(np.array_equal(vt.triangles(out), tris), "%s: same cells and connectivity" % label)
    b, nm, inc = vt.edge_report(tris)
    vt.check(b == 0 and nm == 0 and inc == 0, "%s: watertight" % label)
    inverted = int(np.sum(np.einsum("ij,ij->i", normals(np.asarray(before.Points), tris), normals(after, tris)) <= 0))
    vt.check(inverted == 0, "%s: no inverted triangles (%d)" % (label, inverted))
    faces = np.asarray(out.CellData["ModelFaceID"])
    for face in sorted(set(faces.tolist()) - {1}):
        cap = after[np.unique(tris[faces == face])]
        centre = cap.mean(axis=0)
        normal = np.linalg.svd(cap - centre)[2][2]
        vt.check(np.abs((cap - centre) @ normal).max() < 1e-9, "%s: cap %d planar" % (label, face))
    vt.check(vt.has_array(out, "CELLS", "ModelFaceID"), "%s: ModelFaceID passed" % label)


vessel = IdealizedVessel(Shape=0, Radius=1.0, Length=20.0, Resolution=32)
surface = vt.fetch(vessel, 0)
centerline = vt.fetch(vessel, 1)
cpoints = np.asarray(centerline.Points)
radius = 1.0

for label, target, method in (("LBS 3r", [3, 0, 10], "Linear blend"), ("LBS 90 degrees", [10, 0, 10], "Linear blend"),
                              ("DQS 90 degrees", [10, 0, 10], "Dual quaternion"), ("DQS lift", [0, 4, 12], "Dual quaternion")):
    drag = Tortuosity(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), HandlePosition=[0.2, 0.1, 10.1],
                      TargetPosition=target, SkinningMethod=method)
    out = vt.fetch(drag, 0)
    moved = np.asarray(vt.fetch(drag, 1).Points)
    handle = np.argmin(np.linalg.norm(cpoints - np.array([0, 0, 10]), axis=1))
    vt.check(np.linalg.norm(moved[handle] - target) <= 0.01 * radius,
             "%s: handle within 1%% of the radius of the target (%.2e)" % (label, np.linalg.norm(moved[handle] - target)))
    vt.check(np.array_equal(moved[[0, -1]], cpoints[[0, -1]]), "%s: pinned end points do not move" % label)
    check_surface(label, surface, out)

# Deterministic: two filters with the same properties give identical outputs.
a = Tortuosity(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), HandlePosition=[0, 0, 7],
               TargetPosition=[2, 1, 7], NumberOfSteps=7)
b = Tortuosity(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), HandlePosition=[0, 0, 7],
               TargetPosition=[2, 1, 7], NumberOfSteps=7)
vt.check(np.array_equal(np.asarray(vt.fetch(a, 0).Points), np.asarray(vt.fetch(b, 0).Points)), "deterministic output")
# An explicit drag path replays the straight drag exactly.
c = Tortuosity(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), HandlePosition=[0, 0, 7],
               DragPath=[v for k in range(1, 8) for v in (2 * k / 7.0, k / 7.0, 7.0)])
vt.check(np.allclose(np.asarray(vt.fetch(c, 0).Points), np.asarray(vt.fetch(a, 0).Points), atol=1e-12),
         "a DragPath replays the same drag")

# On a bifurcation the junction stays put and the other daughter's far end too.
y = IdealizedVessel(Shape=2, Radius=1.0, Length=8.0, DaughterLength=8.0)
ycl = vt.fetch(y, 1)
ypts = np.asarray(ycl.Points)
ybranch = np.asarray(ycl.PointData["BranchId"])
ypath = np.asarray(ycl.PointData["Path"])
grab = ypts[np.flatnonzero(ybranch == 1)[np.argmin(np.abs(ypath[ybranch == 1] - 4.0))]]
ydrag = Tortuosity(Input=OutputPort(y, 0), Centerlines=OutputPort(y, 1), HandlePosition=list(grab),
                   TargetPosition=list(grab + np.array([1.0, 0, -0.6])))
ymoved = np.asarray(vt.fetch(ydrag, 1).Points)
junction = np.argmin(np.linalg.norm(ypts - np.array([0, 0, 8.0]), axis=1))
vt.check(np.linalg.norm(ymoved[junction] - ypts[junction]) < 1e-9, "bifurcation: the junction does not move")
check_surface("bifurcation", vt.fetch(y, 0), vt.fetch(ydrag, 0))

# A real model: SimVascular's aorto-iliac demo, a control point of the aorta dragged by one radius.
model_dir = vt.shared_data("models/sv_demo_aortoiliac")
real = OpenDataFile(model_dir + "/model_surface.vtp")
lines = OpenDataFile(model_dir + "/centerlines.vtp")
rc = vt.fetch(lines)
rp = np.asarray(rc.Points)
rr = np.asarray(rc.PointData["MaximumInscribedSphereRadius"])
k = len(rp) // 5
step = np.cross(rp[k + 5] - rp[k - 5], [0, 0, 1.0])
step *= rr[k] / np.linalg.norm(step)
rdrag = Tortuosity(Input=real, Centerlines=lines, HandlePosition=list(rp[k]), TargetPosition=list(rp[k] + step))
rout = vt.fetch(rdrag, 0)
before = vt.fetch(real)
vt.check(rout.GetNumberOfPoints() == before.GetNumberOfPoints(), "SimVascular demo: same points")
vt.check(np.asarray(vt.fetch(rdrag, 1).Points).shape == rp.shape, "SimVascular demo: centerline moved point for point")
moved = np.linalg.norm(np.asarray(rout.Points) - np.asarray(before.Points), axis=1)
vt.check(moved.max() > 0.5 * rr[k], "SimVascular demo: the wall follows the drag (max %.3f)" % moved.max())
tris = vt.triangles(before)
inverted = int(np.sum(np.einsum("ij,ij->i", normals(np.asarray(before.Points), tris),
                                normals(np.asarray(rout.Points), tris)) <= 0))
vt.check(inverted == 0, "SimVascular demo: no inverted triangles (%d)" % inverted)

# What the user sees: the straight tube bent by 90 degrees with both skinning methods.
view = CreateView("RenderView")
view.ViewSize = [800, 500]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
view.UseColorPaletteForBackground = 0
for shift, method in ((0, "Linear blend"), (12, "Dual quaternion")):
    bend = Tortuosity(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), HandlePosition=[0, 0, 10],
                      TargetPosition=[8, 0, 10], SkinningMethod=method)
    shown = Show(OutputPort(bend, 0), view)
    shown.Opacity = 0.6
    shown.DiffuseColor = [0.85, 0.35, 0.3]
    shown.Position = [shift, 0, 0]
    line = Show(Tube(Input=OutputPort(bend, 1), Radius=0.08), view)
    line.Position = [shift, 0, 0]
    line.DiffuseColor = [0.1, 0.1, 0.1]
view.CameraPosition = [10, -60, 10]
view.CameraFocalPoint = [10, 0, 10]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
png = os.path.join(vt.output_dir(), "Tortuosity90.png")
SaveScreenshot(png, view, ImageResolution=[800, 500])
vt.compare_image(png, "Tortuosity90.png")
vt.finish()
