"""VesselQuality: watertight idealized vessels pass, volumes match the analytic tube, folds and holes are found."""
import math
import time

import numpy as np

import meshing_testing as mt
import vesselmorph_testing as vt
from paraview.simple import IdealizedVessel, OutputPort, VesselQuality
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersVerdict import vtkMeshQuality

vt.require_plugin()

# Straight tube: closed, manifold, outward; volume of the polygonal tube (n-gon section) exactly.
radius, length, n = 1.0, 20.0, 48
tube = IdealizedVessel(Shape=0, Radius=radius, Length=length, Resolution=n)
start = time.time()
report = mt.fetch(VesselQuality(Input=OutputPort(tube, 0)))
print("VesselQuality on %d triangles: %.3f s" % (report.GetNumberOfCells(), time.time() - start))
for name in ("BoundaryEdges", "NonManifoldEdges", "InconsistentEdges", "DegenerateTriangles", "SelfIntersections",
             "SelfIntersectingTriangles"):
    vt.check(mt.field(report, name) == 0, "tube: %s is 0 (%g)" % (name, mt.field(report, name)))
vt.check(mt.field(report, "ConsistentlyOriented") == 1, "tube: consistently oriented")
vt.check(mt.field(report, "ReadyForVolumeMeshing") == 1, "tube: ready for volume meshing")
polygon_volume = 0.5 * n * math.sin(2 * math.pi / n) * radius ** 2 * length
vt.check_close(mt.field(report, "Volume"), polygon_volume, 1e-9 * polygon_volume, "tube: volume of the 48-gon tube")
vt.check_close(mt.field(report, "Volume"), math.pi * radius ** 2 * length, 0.003 * math.pi * radius ** 2 * length,
               "tube: volume within 0.3 % of pi r^2 L")
vt.check(np.all(np.asarray(report.CellData["SelfIntersecting"]) == 0), "tube: no triangle marked SelfIntersecting")
surface = vt.fetch(tube, 0)
vt.check(report.GetNumberOfCells() == surface.GetNumberOfCells() and
         np.array_equal(np.asarray(report.Points), np.asarray(surface.Points)) and
         mt.cell_array(report, "ModelFaceID") is not None, "tube: output is the input surface with its arrays")

# Angle and aspect ratio agree with VTK's Verdict measures (an independent implementation).
verdict = vtkMeshQuality()
verdict.SetInputData(surface.VTKObject)
verdict.SetTriangleQualityMeasureToMinAngle()
verdict.Update()
min_angle = vtk_to_numpy(verdict.GetOutput().GetCellData().GetArray("Quality")).min()
verdict.SetTriangleQualityMeasureToAspectRatio()
verdict.Update()
max_aspect = vtk_to_numpy(verdict.GetOutput().GetCellData().GetArray("Quality")).max()
vt.check_close(mt.field(report, "MinimumAngle"), min_angle, 1e-9, "tube: MinimumAngle equals Verdict's")
vt.check_close(mt.field(report, "MaximumAspectRatio"), max_aspect, 1e-9 * max_aspect,
               "tube: MaximumAspectRatio equals Verdict's")

# Curved tube and Y bifurcation: closed and free of intersections too (caps, junction).
for shape, label in ((1, "curved tube"), (2, "bifurcation")):
    r = mt.fetch(VesselQuality(Input=OutputPort(IdealizedVessel(Shape=shape, Radius=1.0, Length=8.0), 0)))
    vt.check(mt.field(r, "BoundaryEdges") == 0 and mt.field(r, "NonManifoldEdges") == 0 and
             mt.field(r, "SelfIntersections") == 0 and mt.field(r, "Volume") > 0,
             "%s: closed, manifold, no self-intersection, positive volume" % label)

points = np.asarray(surface.Points).copy()
tris = vt.triangles(surface)
face_ids = np.asarray(surface.CellData["ModelFaceID"])

# Folded: wall vertices on the +x side near the middle pushed through the opposite wall.
folded_points = points.copy()
band = (np.abs(points[:, 2] - 10.0) < 1.0) & (points[:, 0] > 0.5)
wall_points = np.unique(tris[face_ids == 1])
pushed = np.intersect1d(np.flatnonzero(band), wall_points)
folded_points[pushed, 0] -= 2.6 * radius  # from x ~ +1 to ~ -1.6: beyond the wall at x = -1
folded = mt.fetch(VesselQuality(Input=mt.source(mt.polydata(folded_points, tris, {"ModelFaceID": face_ids}))))
marked = np.asarray(folded.CellData["SelfIntersecting"]) == 1
print("folded tube: %d pushed vertices, %d intersecting pairs, %d triangles marked"
      % (len(pushed), mt.field(folded, "SelfIntersections"), marked.sum()))
vt.check(len(pushed) >= 8, "folded tube: some vertices pushed (%d)" % len(pushed))
vt.check(mt.field(folded, "SelfIntersections") > 0, "folded tube: self-intersections found")
vt.check(mt.field(folded, "SelfIntersectingTriangles") == marked.sum(), "folded tube: count equals the marked cells")
centroid_z = points[tris].mean(axis=1)[:, 2]
vt.check(marked.sum() > 0 and np.all(np.abs(centroid_z[marked] - 10.0) < 2.5),
         "folded tube: only triangles near the fold are marked")
moved_triangles = np.isin(tris, pushed).any(axis=1)
vt.check(np.any(marked & moved_triangles) and np.any(marked & ~moved_triangles),
         "folded tube: both the pushed triangles and the opposite wall they cross are marked")
vt.check(mt.field(folded, "BoundaryEdges") == 0 and mt.field(folded, "ReadyForVolumeMeshing") == 0,
         "folded tube: still closed, but not ready for meshing")

# Open: walls only (caps removed) -> one boundary loop of n edges per end.
walls = tris[face_ids == 1]
open_report = mt.fetch(VesselQuality(Input=mt.source(mt.polydata(points, walls))))
vt.check(mt.field(open_report, "BoundaryEdges") == 2 * n, "open tube: %d boundary edges (expected %d)"
         % (mt.field(open_report, "BoundaryEdges"), 2 * n))
vt.check(mt.field(open_report, "ReadyForVolumeMeshing") == 0, "open tube: not ready for meshing")

# Orientation: all reversed -> negative volume, still consistent; one reversed -> 3 inconsistent edges.
reversed_report = mt.fetch(VesselQuality(Input=mt.source(mt.polydata(points, tris[:, ::-1]))))
vt.check_close(mt.field(reversed_report, "Volume"), -polygon_volume, 1e-9 * polygon_volume, "reversed tube: volume negative")
vt.check(mt.field(reversed_report, "ConsistentlyOriented") == 1, "reversed tube: consistently oriented")
one_flipped = tris.copy()
one_flipped[5] = one_flipped[5, ::-1]
flipped_report = mt.fetch(VesselQuality(Input=mt.source(mt.polydata(points, one_flipped))))
vt.check(mt.field(flipped_report, "ConsistentlyOriented") == 0 and mt.field(flipped_report, "InconsistentEdges") == 3,
         "one flipped triangle: not consistently oriented, 3 inconsistent edges")
vt.check(mt.field(flipped_report, "SelfIntersections") == 0 and mt.field(flipped_report, "ReadyForVolumeMeshing") == 1,
         "one flipped triangle: no self-intersection reported, still meshable (orientation does not matter to TetGen)")

# Non-manifold: a triangle duplicated on an existing edge (three triangles share it).
fin_points = np.vstack([points, [[3.0, 0.0, 10.0]]])
a, b = tris[0, 0], tris[0, 1]
fin = np.vstack([tris, [[a, b, len(points)]]])
fin_report = mt.fetch(VesselQuality(Input=mt.source(mt.polydata(fin_points, fin))))
vt.check(mt.field(fin_report, "NonManifoldEdges") == 1 and mt.field(fin_report, "BoundaryEdges") == 2,
         "fin triangle: 1 non-manifold edge, 2 boundary edges")
vt.check(mt.field(fin_report, "SelfIntersections") == 0,
         "fin triangle: touching along the shared edge is no intersection (%g)" % mt.field(fin_report, "SelfIntersections"))

vt.finish()
