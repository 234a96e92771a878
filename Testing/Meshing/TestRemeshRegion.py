"""RemeshRegion after a 90 % stenosis (idealized tube, SimVascular demo): better angles in the
morphed region, everything else exactly as it was, watertight, face ids kept, no self-intersections."""
import numpy as np

import meshing_testing as mt
import vesselmorph_testing as vt
from paraview.simple import IdealizedVessel, OpenDataFile, OutputPort, RemeshRegion, Stenosis, VesselQuality

vt.require_plugin()


def angles(points, tris):
    """The smallest angle (degrees) of each triangle."""
    p = points[tris]
    smallest = np.full(len(tris), 180.0)
    for k in range(3):
        a, b = p[:, (k + 1) % 3] - p[:, k], p[:, (k + 2) % 3] - p[:, k]
        cosine = np.einsum("ij,ij->i", a, b) / (np.linalg.norm(a, axis=1) * np.linalg.norm(b, axis=1))
        smallest = np.minimum(smallest, np.degrees(np.arccos(np.clip(cosine, -1, 1))))
    return smallest


def check_remesh(name, original, surface_port, center, normal, area_before):
    morphed = vt.fetch(surface_port)
    before_points, morphed_points = np.asarray(vt.fetch(original).Points), np.asarray(morphed.Points)
    tris = vt.triangles(morphed)
    moved = np.any(morphed_points[tris] != before_points[tris], axis=(1, 2))
    remesh = RemeshRegion(Input=surface_port, Reference=original)
    out = vt.fetch(remesh)
    out_points, out_tris = np.asarray(out.Points), vt.triangles(out)
    fresh = np.asarray(out.CellData["Remeshed"]) == 1

    # Angles of the morphed region: before (the moved triangles) and after (the new ones).
    region_before, region_after = angles(morphed_points, tris[moved]), angles(out_points, out_tris[fresh])
    print("%s: %d moved triangles -> %d new; smallest angle %.2f -> %.2f, 5th percentile %.2f -> %.2f degrees"
          % (name, moved.sum(), fresh.sum(), region_before.min(), region_after.min(),
             np.percentile(region_before, 5), np.percentile(region_after, 5)))
    # (The smallest angles sit at the region's protected border, next to the kept triangles.)
    vt.check(region_after.min() > 1.25 * region_before.min(),
             "%s: smallest angle in the region improves by a quarter at least (%.2f -> %.2f)"
             % (name, region_before.min(), region_after.min()))
    vt.check(np.percentile(region_after, 5) > 1.5 * np.percentile(region_before, 5),
             "%s: 5th percentile of the region's angles improves by half at least" % name)

    # Outside the region: the same triangles, in order, on the same points, exactly.
    kept = out_tris[~fresh]
    vt.check(len(kept) == (~moved).sum() and np.array_equal(out_points[kept], morphed_points[tris[~moved]]),
             "%s: the %d triangles outside the region keep their points exactly" % (name, len(kept)))
    outside = np.unique(tris[~moved])
    lookup = {tuple(p): i for i, p in enumerate(out_points)}
    vt.check(all(tuple(p) in lookup for p in morphed_points[outside]),
             "%s: all %d points outside the region are output points, unmoved" % (name, len(outside)))
    ids_in, ids_out = np.asarray(morphed.CellData["ModelFaceID"]), np.asarray(out.CellData["ModelFaceID"])
    vt.check(np.array_equal(ids_out[~fresh], ids_in[~moved]) and set(ids_out) == set(ids_in),
             "%s: ModelFaceID kept (faces %s)" % (name, sorted(set(ids_out))))
    for face in sorted(set(ids_in)):
        vt.check((ids_out == face).sum() > 0, "%s: face %d still has triangles" % (name, face))

    boundary, nonmanifold, inconsistent = vt.edge_report(out_tris)
    vt.check(boundary == 0 and nonmanifold == 0 and inconsistent == 0,
             "%s: watertight and oriented (%d, %d, %d)" % (name, boundary, nonmanifold, inconsistent))
    report = mt.fetch(VesselQuality(Input=remesh))
    vt.check(mt.field(report, "SelfIntersections") == 0, "%s: no self-intersections" % name)
    volume_in, volume_out = vt.signed_volume(morphed_points, tris), vt.signed_volume(out_points, out_tris)
    vt.check_close(volume_out, volume_in, 0.002 * abs(volume_in), "%s: volume kept" % name)
    vt.check_close(vt.section_area(out, center, normal) / area_before, 0.1, 0.01,
                   "%s: the stenosis keeps its 90 %% at the centre" % name)


tube = IdealizedVessel(Shape=0, Radius=1.0, Length=20.0, Resolution=48)
stenosis = Stenosis(Input=OutputPort(tube, 0), Centerlines=OutputPort(tube, 1), Center=[0, 0, 10], AreaReduction=90,
                    Width=0.5)
check_remesh("tube", OutputPort(tube, 0), OutputPort(stenosis, 0), (0, 0, 10), (0, 0, 1),
             vt.section_area(vt.fetch(tube, 0), (0, 0, 10), (0, 0, 1)))

# The SimVascular demo, narrowed on the aorta with SimVascular's own centerlines.
demo = OpenDataFile(vt.shared_data("models/sv_demo_aortoiliac/model_surface.vtp"))
centerlines = OpenDataFile(vt.shared_data("models/sv_demo_aortoiliac/centerlines.vtp"))
cl = vt.fetch(centerlines)
cl_points, branch, path = (np.asarray(cl.Points), np.asarray(cl.PointData["BranchId"]),
                           np.asarray(cl.PointData["Path"]))
middle = np.flatnonzero(branch == 0)[np.argmin(np.abs(path[branch == 0] - 10.0))]
centre, direction = cl_points[middle], cl_points[middle + 1] - cl_points[middle - 1]
narrowed = Stenosis(Input=demo, Centerlines=centerlines, Center=list(centre), AreaReduction=90, Width=1.0)
check_remesh("SimVascular demo", demo, OutputPort(narrowed, 0), centre, direction,
             vt.section_area(vt.fetch(demo), centre, direction))

# Bad input: a Reference that is another surface, a surface CGAL cannot hold; the input untouched.
for label, surface, reference, expected in (
        ("another surface as Reference", OutputPort(stenosis, 0), demo, "same points and cells"),
        ("non-manifold surface", mt.source(mt.polydata([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0, -1, 0.5]],
                                                       [[0, 1, 2], [0, 1, 3], [1, 0, 4]])),
         mt.source(mt.polydata([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 2], [0, -1, 0.5]],
                               [[0, 1, 2], [0, 1, 3], [1, 0, 4]])), "non-manifold")):
    before = np.asarray(vt.fetch(surface).Points).copy()
    with mt.CapturedErrors() as errors:
        out = vt.fetch(RemeshRegion(Input=surface, Reference=reference))
    vt.check(out.GetNumberOfCells() == 0 and expected in errors.text,
             "RemeshRegion refuses a %s: %s" % (label, errors.text.strip()[:160]))
    vt.check(np.array_equal(np.asarray(vt.fetch(surface).Points), before), "RemeshRegion leaves the input of the %s" % label)
vt.finish()
