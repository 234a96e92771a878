"""SimVascularMeshWriter: a mesh-complete folder of an idealized bifurcation, read back file by file."""
import os
import shutil

import numpy as np

import meshing_testing as mt
import vesselmorph_testing as vt
from paraview import servermanager as sm
from paraview.simple import IdealizedVessel, OutputPort, SaveData, VolumeMesh

vt.require_plugin()

y = IdealizedVessel(Shape=2, Radius=1.0, Length=6.0, DaughterLength=6.0, Resolution=16)
mesh = VolumeMesh(Input=OutputPort(y, 0), MaximumEdgeSize=0.6)
folder = os.path.join(vt.output_dir(), "SimVascularExport", "mesh-complete")
shutil.rmtree(os.path.dirname(folder), ignore_errors=True)

writer = sm.writers.SimVascularMeshWriter(Input=OutputPort(mesh, 0), Surface=OutputPort(mesh, 1), FileName=folder)
writer.UpdatePipeline()
# No model file: planar faces are caps, the curved one the wall.
expected = {"wall_1": (1, True), "cap_2": (2, False), "cap_3": (3, False), "cap_4": (4, False)}
volume, exterior = mt.check_mesh_complete(folder, expected, vt.check, "bifurcation")
grid = mt.fetch(mesh, 0)
vt.check(volume.GetNumberOfCells() == grid.GetNumberOfCells() and
         np.array_equal(np.asarray(volume.Points), np.asarray(grid.Points)), "bifurcation: the written mesh is VolumeMesh's")

# The original surface (not VolumeMesh's boundary output) works as the Surface input too.
folder2 = os.path.join(vt.output_dir(), "SimVascularExport", "from-surface")
writer2 = sm.writers.SimVascularMeshWriter(Input=OutputPort(mesh, 0), Surface=OutputPort(y, 0), FileName=folder2)
writer2.UpdatePipeline()
_, exterior2 = mt.check_mesh_complete(folder2, expected, vt.check, "from the surface")
vt.check(np.array_equal(np.asarray(exterior2.PointData["GlobalNodeID"]), np.asarray(exterior.PointData["GlobalNodeID"])),
         "from the surface: same GlobalNodeID as from VolumeMesh's boundary")

# The volume mesh alone: the boundary comes from its BoundaryFaceID array; same files.
folder5 = os.path.join(vt.output_dir(), "SimVascularExport", "volume-only")
sm.writers.SimVascularMeshWriter(Input=OutputPort(mesh, 0), FileName=folder5).UpdatePipeline()
volume5, exterior5 = mt.check_mesh_complete(folder5, expected, vt.check, "volume only")
vt.check(mt.cell_array(volume5, "BoundaryFaceID") is None, "volume only: BoundaryFaceID not written to the .vtu")


def face_table(exterior):
    nodes = np.asarray(exterior.PointData["GlobalNodeID"])
    tris = vt.triangles(exterior)
    return sorted(zip(map(tuple, np.sort(nodes[tris], axis=1)), np.asarray(exterior.CellData["ModelFaceID"]),
                      np.asarray(exterior.CellData["GlobalElementID"])))


vt.check(face_table(exterior5) == face_table(exterior),
         "volume only: same exterior faces, face ids and elements as with the Surface input")

# SaveData / File > Save Data pick the writer by the extension .mesh-complete (a folder).
saved = os.path.join(vt.output_dir(), "SimVascularExport", "case.mesh-complete")
SaveData(saved, proxy=OutputPort(mesh, 0))
_, exterior6 = mt.check_mesh_complete(saved, expected, vt.check, "SaveData")
vt.check(face_table(exterior6) == face_table(exterior), "SaveData: the same exterior as the writer proxy")

# An inward-oriented surface (VMTK's test aorta is one) still gives an outward exterior.
tube = IdealizedVessel(Shape=0, Radius=1.0, Length=6.0, Resolution=16)
tube_surface = vt.fetch(tube, 0)
inward = mt.source(mt.polydata(np.asarray(tube_surface.Points), vt.triangles(tube_surface)[:, ::-1],
                               {"ModelFaceID": np.asarray(tube_surface.CellData["ModelFaceID"])}))
inward_mesh = VolumeMesh(Input=inward, MaximumEdgeSize=0.6)
folder4 = os.path.join(vt.output_dir(), "SimVascularExport", "inward")
sm.writers.SimVascularMeshWriter(Input=OutputPort(inward_mesh, 0), Surface=OutputPort(inward_mesh, 1),
                                 FileName=folder4).UpdatePipeline()
mt.check_mesh_complete(folder4, {"wall_1": (1, True), "cap_2": (2, False), "cap_3": (3, False)}, vt.check, "inward tube")

# A surface that is not the mesh's boundary is refused, and nothing is written.
other = IdealizedVessel(Shape=0, Radius=1.0, Length=6.0, Resolution=16)
folder3 = os.path.join(vt.output_dir(), "SimVascularExport", "mismatch")
with mt.CapturedErrors() as errors:
    bad = sm.writers.SimVascularMeshWriter(Input=OutputPort(mesh, 0), Surface=OutputPort(other, 0), FileName=folder3)
    bad.UpdatePipeline()
vt.check("SimVascular export" in errors.text and not os.path.exists(folder3),
         "mismatched surface: refused, nothing written (%s)" % errors.text.strip().splitlines()[-1:])

# A failed export leaves the previous folder as it was, file for file, and no temporary behind.
# (The tests run as root, so an unwritable folder cannot be made: a folder in the way of the
# last file's temporary name makes that write fail instead.)
def folder_bytes(root):
    files = {}
    for where, _, names in os.walk(root):
        for name in names:
            with open(os.path.join(where, name), "rb") as f:
                files[os.path.relpath(os.path.join(where, name), root)] = f.read()
    return files


before = folder_bytes(folder)
blocker = os.path.join(folder, "mesh-surfaces", ".cap_4.vtp.part")
os.mkdir(blocker)
finer = VolumeMesh(Input=OutputPort(y, 0), MaximumEdgeSize=0.4)
with mt.CapturedErrors() as errors:
    failing = sm.writers.SimVascularMeshWriter(Input=OutputPort(finer, 0), Surface=OutputPort(finer, 1), FileName=folder)
    failing.UpdatePipeline()
os.rmdir(blocker)
vt.check("cannot write" in errors.text and "cap_4.vtp" in errors.text,
         "failed write: reported (%s)" % errors.text.strip().splitlines()[-1:])
vt.check(folder_bytes(folder) == before, "failed write: every previous file intact, no temporary left (%d files)" % len(before))
vt.check(mt.fetch(finer, 0).GetNumberOfCells() != volume.GetNumberOfCells(), "failed write: the new mesh differs")
# The same export without the obstacle replaces the folder's files.
failing.UpdatePipeline()
after = folder_bytes(folder)
vt.check(sorted(after) == sorted(before) and after["mesh-complete.mesh.vtu"] != before["mesh-complete.mesh.vtu"],
         "rewrite: the folder now holds the new mesh")

vt.finish()
