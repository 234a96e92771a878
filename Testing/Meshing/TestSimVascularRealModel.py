"""SimVascular's aorto-iliac demo: Stenosis -> VesselQuality -> VolumeMesh -> mesh-complete with the .mdl names."""
import os
import shutil
import time

import numpy as np

import meshing_testing as mt
import vesselmorph_testing as vt
from paraview import servermanager as sm
from paraview.simple import OpenDataFile, OutputPort, Stenosis, VesselQuality, VolumeMesh

vt.require_plugin()
model_dir = os.path.dirname(vt.shared_data("models/sv_demo_aortoiliac/model_surface.vtp"))
mdl = vt.shared_data("models/sv_demo_aortoiliac/demo.mdl")

surface = OpenDataFile(os.path.join(model_dir, "model_surface.vtp"))
lines = OpenDataFile(os.path.join(model_dir, "centerlines.vtp"))
original = vt.fetch(surface)
centerline_points = np.asarray(vt.fetch(lines).Points)

# The input as it comes: closed and unfolded.
report = mt.fetch(VesselQuality(Input=surface))
vt.check(mt.field(report, "BoundaryEdges") == 0 and mt.field(report, "NonManifoldEdges") == 0 and
         mt.field(report, "SelfIntersections") == 0 and mt.field(report, "ReadyForVolumeMeshing") == 1,
         "demo model: closed, manifold, no self-intersection")
volume_before = mt.field(report, "Volume")

# A 50 % stenosis of the aorta (as TestStenosis): still ready for meshing, smaller volume.
stenosis = Stenosis(Input=surface, Centerlines=lines, Center=list(centerline_points[len(centerline_points) // 4]),
                    AreaReduction=50, Width=0.6)
narrowed = vt.fetch(stenosis, 0)
report = mt.fetch(VesselQuality(Input=stenosis))
print("demo model: volume %.4f -> %.4f after the stenosis" % (volume_before, mt.field(report, "Volume")))
vt.check(mt.field(report, "SelfIntersections") == 0 and mt.field(report, "ReadyForVolumeMeshing") == 1,
         "stenosed model: still closed and unfolded")
vt.check(0.9 * volume_before < mt.field(report, "Volume") < volume_before, "stenosed model: volume decreases a little")

# Coarse volume mesh: the surface triangulation sets the size.
mesh = VolumeMesh(Input=stenosis, MaximumEdgeSize=0.0, RadiusEdgeRatio=2.0)
start = time.time()
grid = mt.fetch(mesh, 0)
print("VolumeMesh: %d triangles -> %d tetrahedra, %d points in %.2f s"
      % (narrowed.GetNumberOfCells(), grid.GetNumberOfCells(), grid.GetNumberOfPoints(), time.time() - start))
points = np.asarray(grid.Points)
tets = mt.tetrahedra(grid)
volumes = mt.tet_volumes(points, tets)
vt.check(volumes.min() > 0, "volume mesh: all tetrahedra positive (min %.3g)" % volumes.min())
vt.check_close(volumes.sum(), mt.field(report, "Volume"), 1e-9 * volumes.sum(), "volume mesh: fills the stenosed lumen")

folder = os.path.join(vt.output_dir(), "SimVascularRealModel", "mesh-complete")
shutil.rmtree(os.path.dirname(folder), ignore_errors=True)
start = time.time()
writer = sm.writers.SimVascularMeshWriter(Input=OutputPort(mesh, 0), Surface=OutputPort(mesh, 1), FileName=folder,
                                          ModelFileName=mdl)
writer.UpdatePipeline()
print("export: %.2f s" % (time.time() - start))
faces = {"wall_aorta": (1, True), "wall_right_iliac": (2, True), "cap_aorta": (3, False),
         "cap_right_iliac": (4, False), "cap_aorta_2": (5, False)}
volume, exterior = mt.check_mesh_complete(folder, faces, vt.check, "demo mesh-complete")
face_ids = np.asarray(exterior.CellData["ModelFaceID"])
vt.check(np.array_equal(np.bincount(face_ids, minlength=6), np.bincount(np.asarray(original.CellData["ModelFaceID"]), minlength=6)),
         "demo mesh-complete: triangles per face as in the SimVascular model %s" % np.bincount(face_ids)[1:])
narrowed_points = np.asarray(narrowed.Points)
vt.check(np.array_equal(np.asarray(volume.Points)[:len(narrowed_points)], narrowed_points) and
         np.array_equal(np.unique(np.asarray(exterior.Points), axis=0), np.unique(narrowed_points, axis=0)),
         "demo mesh-complete: the mesh's boundary points are the stenosed surface's, unchanged")
moved = np.linalg.norm(narrowed_points - np.asarray(original.Points), axis=1)
vt.check(np.sum(moved > 1e-3) > 100, "demo mesh-complete: it is the stenosed model (%d points moved)" % np.sum(moved > 1e-3))

# Without the .mdl the planar faces are found as caps: the names SimVascular would number.
folder = os.path.join(vt.output_dir(), "SimVascularRealModel", "unnamed")
sm.writers.SimVascularMeshWriter(Input=OutputPort(mesh, 0), Surface=OutputPort(mesh, 1), FileName=folder).UpdatePipeline()
unnamed = {"wall_1": (1, True), "wall_2": (2, True), "cap_3": (3, False), "cap_4": (4, False), "cap_5": (5, False)}
mt.check_mesh_complete(folder, unnamed, vt.check, "demo without .mdl")

vt.finish()
