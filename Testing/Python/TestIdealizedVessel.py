"""The IdealizedVessel source: closed, outward, capped surfaces around centerlines whose radii match."""
import math

import numpy as np
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkImplicitPolyDataDistance
from vtkmodules.vtkFiltersModeling import vtkSelectEnclosedPoints
from vtkmodules.vtkCommonCore import vtkPoints

import vesselmorph_testing as vt
from paraview.simple import IdealizedVessel, OutputPort

vt.require_plugin()

SHAPES = {
    "straight": dict(Shape=0, Radius=0.6, Length=12.0, Resolution=32),
    "curved": dict(Shape=1, Radius=1.0, Length=15.0, BendAngle=120.0, Resolution=32),
    "bifurcation": dict(Shape=2, Radius=1.0, Length=8.0, DaughterLength=7.0, BifurcationAngle=70.0,
                        Resolution=32),
}

for name, props in SHAPES.items():
    source = IdealizedVessel(**props)
    surface = vt.fetch(source, 0)
    centerlines = vt.fetch(source, 1)
    points = np.asarray(surface.Points)
    tris = vt.triangles(surface)
    boundary, nonmanifold, inconsistent = vt.edge_report(tris)
    vt.check(boundary == 0 and nonmanifold == 0,
             "%s: watertight (%d boundary, %d non-manifold edges)" % (name, boundary, nonmanifold))
    vt.check(inconsistent == 0, "%s: consistently oriented (%d edges disagree)" % (name, inconsistent))
    volume = vt.signed_volume(points, tris)
    vt.check(volume > 0, "%s: normals point outward (signed volume %.4g > 0)" % (name, volume))

    faces = np.asarray(surface.CellData["ModelFaceID"])
    expected_faces = [1, 2, 3, 4] if props["Shape"] == 2 else [1, 2, 3]
    vt.check(sorted(set(faces.tolist())) == expected_faces,
             "%s: ModelFaceID values %s" % (name, sorted(set(faces.tolist()))))
    # Caps are planar: every cap vertex lies on the plane fitted through them.
    for face in expected_faces[1:]:
        ids = np.unique(tris[faces == face])
        cap = points[ids]
        centre = cap.mean(axis=0)
        normal = np.linalg.svd(cap - centre)[2][2]
        vt.check(np.abs((cap - centre) @ normal).max() < 1e-9 * props["Radius"] + 1e-12,
                 "%s: cap %d is planar" % (name, face))

    # Analytic size of the tubes (inscribed polygon of Resolution sides).
    m = props["Resolution"]
    polygon = 0.5 * m * math.sin(2 * math.pi / m)
    if props["Shape"] in (0, 1):
        r, L = props["Radius"], props["Length"]
        vt.check_close(volume, polygon * r * r * L, 0.01 * polygon * r * r * L, "%s: volume" % name)

    # The centerline lies inside the lumen and its radius is the distance to the wall.
    cpoints = np.asarray(centerlines.Points)
    radius = np.asarray(centerlines.PointData["MaximumInscribedSphereRadius"])
    area = np.asarray(centerlines.PointData["CenterlineSectionArea"])
    vt.check(np.allclose(area, math.pi * radius ** 2), "%s: CenterlineSectionArea = pi r^2" % name)
    for array in ("BranchId", "BifurcationId", "Path", "CenterlineId", "GlobalNodeId"):
        vt.check(vt.has_array(centerlines, "POINTS", array), "%s: centerline array %s" % (name, array))
    inside = vtkSelectEnclosedPoints()
    query = vtkPolyData()
    pts = vtkPoints()
    # Points within one radius of an end are nearer to the cap than to the wall: leave them out.
    lines = vt.vtk_to_numpy(centerlines.VTKObject.GetLines().GetConnectivityArray())
    ends = cpoints[np.flatnonzero(np.bincount(lines, minlength=len(cpoints)) == 1)]
    interior = [i for i in range(len(cpoints))
                if np.linalg.norm(ends - cpoints[i], axis=1).min() > 1.05 * radius[i]]
    for i in interior:
        pts.InsertNextPoint(cpoints[i])
    query.SetPoints(pts)
    inside.SetInputData(query)
    inside.SetSurfaceData(surface.VTKObject)
    inside.Update()
    enclosed = sum(inside.IsInside(k) for k in range(len(interior)))
    vt.check(enclosed == len(interior), "%s: %d of %d centerline points inside" % (name, enclosed, len(interior)))

    distance = vtkImplicitPolyDataDistance()
    distance.SetInput(surface.VTKObject)
    # Inscribed-polygon sag: the wall is between r cos(pi/m) and r from the centerline.
    errors = [abs(abs(distance.EvaluateFunction(cpoints[i])) - radius[i]) / radius[i] for i in interior]
    limit = 1 - math.cos(math.pi / m) + (0.03 if props["Shape"] == 2 else 0.002)
    vt.check(max(errors) <= limit,
             "%s: wall distance matches MaximumInscribedSphereRadius (max relative error %.4f <= %.4f)"
             % (name, max(errors), limit))

    # Simulation-ready triangles: the Meshing module's quality report (CGAL self-intersections).
    from paraview.simple import VesselQuality
    report = vt.fetch(VesselQuality(Input=OutputPort(source, 0))).FieldData
    vt.check(int(report["SelfIntersections"][0]) == 0, "%s: no self-intersection" % name)
    vt.check(float(report["MinimumAngle"][0]) > 3.0, "%s: minimum angle %.1f > 3 degrees" % (name, report["MinimumAngle"][0]))
    vt.check(float(report["MaximumAspectRatio"][0]) < 10.0,
             "%s: aspect ratio %.2f < 10" % (name, report["MaximumAspectRatio"][0]))

    branches = sorted(set(np.asarray(centerlines.PointData["BranchId"]).tolist()))
    vt.check(branches == ([-1, 0, 1, 2] if props["Shape"] == 2 else [0]), "%s: BranchId values %s" % (name, branches))

# Murray's law for the default daughters: r0^3 = r1^3 + r2^3.
source = IdealizedVessel(Shape=2, Radius=1.0)
c = vt.fetch(source, 1)
r = np.asarray(c.PointData["MaximumInscribedSphereRadius"])
b = np.asarray(c.PointData["BranchId"])
p = np.asarray(c.PointData["Path"])
trunk = np.median(r[(b == 0) & (p < 5)])
daughter = np.median(r[(b == 1) & (p > 2)])
vt.check_close(2 * daughter ** 3, trunk ** 3, 1e-6, "Murray's law r0^3 = r1^3 + r2^3")

# Out-of-range parameters fail the request with a message instead of producing a surface.
bad = IdealizedVessel(Shape=0, Radius=1.0, Length=1.0)
bad.UpdatePipeline()
vt.check(bad.GetDataInformation().GetNumberOfPoints() == 0, "a length shorter than the diameter is refused")

vt.finish()
