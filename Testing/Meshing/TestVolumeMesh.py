"""VolumeMesh: TetGen mesh whose boundary is exactly the input surface, positive tets, size bound, clear errors."""
import math
import time

import numpy as np

import meshing_testing as mt
import vesselmorph_testing as vt
from paraview.simple import IdealizedVessel, OutputPort, VesselQuality, VolumeMesh

vt.require_plugin()

vessel = IdealizedVessel(Shape=0, Radius=1.0, Length=10.0, Resolution=24)
surface = vt.fetch(vessel, 0)
spoints = np.asarray(surface.Points)
stris = vt.triangles(surface)
enclosed = vt.signed_volume(spoints, stris)

h = 0.5
mesh = VolumeMesh(Input=OutputPort(vessel, 0), MaximumEdgeSize=h, RadiusEdgeRatio=1.5)
start = time.time()
grid = mt.fetch(mesh, 0)
elapsed = time.time() - start
points = np.asarray(grid.Points)
tets = mt.tetrahedra(grid)
print("tube: %d surface triangles -> %d points, %d tetrahedra in %.2f s" % (len(stris), len(points), len(tets), elapsed))

volumes = mt.tet_volumes(points, tets)
vt.check(volumes.min() > 0, "tube: every tetrahedron has positive volume (min %.3g)" % volumes.min())
vt.check_close(volumes.sum(), enclosed, 1e-9 * enclosed, "tube: tetrahedra fill the enclosed volume")
bound = h ** 3 / (6 * math.sqrt(2))
# TetGen's final mesh optimisation (edge/face flips) may leave a few tetrahedra slightly above a.
over = np.mean(volumes > bound)
vt.check(over < 0.01 and volumes.max() <= 1.1 * bound,
         "tube: tetrahedra within a = h^3/(6 sqrt 2) = %.4g (%.2f %% above, largest %.4g)" % (bound, 100 * over, volumes.max()))
vt.check(np.array_equal(points[:len(spoints)], spoints), "tube: the surface points come first, unchanged")
vt.check(len(points) > len(spoints), "tube: interior points added (%d)" % (len(points) - len(spoints)))

# The boundary of the tetrahedra is the input triangulation: same triangles, same area.
faces, owner = mt.boundary_faces(tets)
vt.check(len(faces) == len(stris), "tube: %d boundary faces, %d input triangles" % (len(faces), len(stris)))
same = np.array_equal(np.unique(np.sort(stris, axis=1), axis=0), np.unique(faces, axis=0))
vt.check(same, "tube: boundary faces are exactly the input triangles")
vt.check_close(vt.surface_area(points, faces), vt.surface_area(spoints, stris), 1e-9 * vt.surface_area(spoints, stris),
               "tube: boundary area equals the surface area")

node_ids = np.asarray(grid.PointData["GlobalNodeID"])
element_ids = np.asarray(grid.CellData["GlobalElementID"])
vt.check(np.array_equal(node_ids, np.arange(1, len(points) + 1)), "tube: GlobalNodeID is 1..N")
vt.check(np.array_equal(element_ids, np.arange(1, len(tets) + 1)), "tube: GlobalElementID is 1..M")
vt.check(np.all(np.asarray(grid.CellData["ModelRegionID"]) == 1), "tube: ModelRegionID 1")

# BoundaryFaceID: component k is the ModelFaceID of the face opposite vertex k (-1 inside).
bfid = np.asarray(grid.CellData["BoundaryFaceID"])
recorded = {}
for e, k in zip(*np.nonzero(bfid >= 0)):
    recorded[tuple(sorted(np.delete(tets[e], k)))] = bfid[e, k]
expected_ids = {tuple(sorted(t)): f for t, f in zip(stris, np.asarray(surface.CellData["ModelFaceID"]))}
vt.check(recorded == expected_ids, "tube: BoundaryFaceID names exactly the input triangles with their ModelFaceID (%d of %d)"
         % (len(recorded), len(expected_ids)))

# Output 1: the boundary with face ids and the tetrahedron of each face.
boundary = mt.fetch(mesh, 1)
btris = vt.triangles(boundary)
vt.check(np.array_equal(btris, stris) and
         np.array_equal(np.asarray(boundary.CellData["ModelFaceID"]), np.asarray(surface.CellData["ModelFaceID"])),
         "boundary: the input triangles with their ModelFaceID")
bnodes = np.asarray(boundary.PointData["GlobalNodeID"])
vt.check(np.array_equal(points[bnodes - 1], np.asarray(boundary.Points)), "boundary: GlobalNodeID points at the same volume point")
belem = np.asarray(boundary.CellData["GlobalElementID"]) - 1
contains = [set(btris[f]) <= set(tets[belem[f]]) for f in range(len(btris))]
vt.check(all(contains), "boundary: each face's GlobalElementID is a tetrahedron having that face")
b, nm, inc = vt.edge_report(btris)
vt.check(b == 0 and nm == 0, "boundary: watertight")

# Finer size bound -> more tetrahedra; no quality refinement and no size bound -> fewest.
fine = mt.tetrahedra(mt.fetch(VolumeMesh(Input=OutputPort(vessel, 0), MaximumEdgeSize=0.3), 0))
coarse = mt.tetrahedra(mt.fetch(VolumeMesh(Input=OutputPort(vessel, 0), MaximumEdgeSize=0, RadiusEdgeRatio=0), 0))
print("tetrahedra: h=0.3 %d, h=0.5 %d, unrefined %d" % (len(fine), len(tets), len(coarse)))
vt.check(len(fine) > 2 * len(tets) > 2 * len(coarse), "tetrahedron count grows as MaximumEdgeSize shrinks")

# The Y bifurcation meshes too; ModelFaceID 1..4 carried to the boundary.
y = IdealizedVessel(Shape=2, Radius=1.0, Length=6.0, DaughterLength=6.0, Resolution=16)
ymesh = VolumeMesh(Input=OutputPort(y, 0), MaximumEdgeSize=0.6)
ygrid = mt.fetch(ymesh, 0)
ytets = mt.tetrahedra(ygrid)
vt.check(len(ytets) > 0 and mt.tet_volumes(np.asarray(ygrid.Points), ytets).min() > 0,
         "bifurcation: meshed, all tetrahedra positive (%d)" % len(ytets))
vt.check(sorted(set(np.asarray(mt.fetch(ymesh, 1).CellData["ModelFaceID"]))) == [1, 2, 3, 4],
         "bifurcation: boundary ModelFaceID 1..4")

# Failures: open, self-intersecting, bad parameters -> empty output and an error saying why.
face_ids = np.asarray(surface.CellData["ModelFaceID"])


def fails(source, expected_text, label, **properties):
    with mt.CapturedErrors() as errors:
        out = mt.fetch(VolumeMesh(Input=source, **properties), 0)
    vt.check(out.GetNumberOfCells() == 0 and expected_text in errors.text,
             "%s: refused with '%s' (%d cells; message: %s)" % (label, expected_text, out.GetNumberOfCells(),
                                                               errors.text.strip()[:160]))


fails(mt.source(mt.polydata(spoints, stris[face_ids == 1])), "boundary edges", "open tube")
folded = spoints.copy()
push = np.intersect1d(np.flatnonzero((np.abs(spoints[:, 2] - 5) < 1) & (spoints[:, 0] > 0.5)), np.unique(stris[face_ids == 1]))
folded[push, 0] -= 2.6
fails(mt.source(mt.polydata(folded, stris)), "intersecting triangles", "folded tube")
# Two tubes 1e-10 apart: no exact intersection (CGAL), but closer than TetGen's tolerance, which
# merges the touching points. (TetGen's own errors crash TetGen 1.5.0; TestMeshingCore covers that.)
gap = spoints[:, 0].max() - spoints[:, 0].min() + 1e-10
twin = mt.polydata(np.vstack([spoints, spoints + [gap, 0, 0]]), np.vstack([stris, stris + len(spoints)]))
twin_report = mt.fetch(VesselQuality(Input=mt.source(twin)))
vt.check(mt.field(twin_report, "ReadyForVolumeMeshing") == 1, "touching twins: pass the exact checks")
fails(mt.source(twin), "closer than its tolerance", "touching twins (TetGen's tolerance)")
fails(OutputPort(vessel, 0), "RadiusEdgeRatio", "RadiusEdgeRatio 0.5", RadiusEdgeRatio=0.5)
fails(OutputPort(vessel, 0), "MaximumEdgeSize", "MaximumEdgeSize -1", MaximumEdgeSize=-1.0)

vt.finish()
