"""The vessel model on the real models in ../shared/data: merged trees, caps and radii."""
import numpy as np

import vesselmorph_testing as vt
from paraview.simple import OpenDataFile, VesselModel

vt.require_plugin()
vt.shared_data("models")

# (surface, centerlines, branches, junctions, ends, caps, radius measured from the surface)
MODELS = [
    ("sv_demo_aortoiliac/model_surface.vtp", "sv_demo_aortoiliac/centerlines.vtp", 3, 1, 3, 3, False),
    ("sv_demo_aortoiliac/demo.vtp", "sv_demo_aortoiliac/demo-centerlines.vtp", 3, 1, 3, 3, False),
    ("vmtk_aorta/aorta-surface.vtp", "vmtk_aorta/aorta-centerline.vtp", 3, 1, 3, 0, False),
    ("vmtk_aorta/aorta-surface.vtp", "vmtk_aorta/aorta-centerline-branches.vtp", 3, 1, 3, 0, False),
    ("vmr0003_aortic_arch/svprojects_0003_H_AO_SVD_Models_0065_1001.vtp",
     "vmr0003_aortic_arch/svprojects_0003_H_AO_SVD_Models_0065_1001_slicer.vtp", 11, 5, 7, 7, False),
    ("coronary_phantom/coronary-phantom-surface.stl", "coronary_phantom/coronary-phantom-centerlines.vtk",
     11, 5, 7, 0, True),
]

for surface_file, centerline_file, branches, junctions, ends, caps, measured in MODELS:
    name = centerline_file
    surface = OpenDataFile(vt.shared_data("models/" + surface_file))
    centerlines = OpenDataFile(vt.shared_data("models/" + centerline_file))
    model = VesselModel(Input=surface, Centerlines=centerlines)
    bound = vt.fetch(model, 0)
    tree = vt.fetch(model, 1)
    controls = vt.fetch(model, 2)
    counts = [int(controls.FieldData[k][0]) for k in ("NumberOfBranches", "NumberOfJunctions", "NumberOfEnds")]
    vt.check(counts == [branches, junctions, ends],
             "%s: branches/junctions/ends %s, expected %s" % (name, counts, [branches, junctions, ends]))
    cap_ids = np.asarray(bound.PointData["CapId"])
    vt.check(len(set(cap_ids[cap_ids >= 0].tolist())) == caps, "%s: %d caps found" % (name, caps))
    junction_flags = np.asarray(controls.PointData["Junction"])
    vt.check(int(junction_flags.sum()) == junctions, "%s: junction control points flagged" % name)

    # Every wall vertex is bound; its distance to the centerline agrees with the lumen radius.
    branch_ids = np.asarray(bound.PointData["BranchId"])
    distance = np.asarray(bound.PointData["CenterlineDistance"])
    vt.check(branch_ids.min() >= 0, "%s: every vertex bound to a branch" % name)
    tree_branch = np.asarray(tree.PointData["BranchId"])
    tree_radius = np.asarray(tree.PointData["Radius"])
    wall = cap_ids < 0
    tree_abscissa = np.asarray(tree.PointData["Abscissa"])
    abscissa = np.asarray(bound.PointData["Abscissa"])
    ratios = []
    for b in range(branches):
        length = tree_abscissa[tree_branch == b].max()
        # The middle half of each branch, away from junctions and caps.
        on_branch = wall & (branch_ids == b) & (abs(abscissa - 0.5 * length) < 0.25 * length)
        # Short pieces between junctions are all junction: no tube-like wall to compare with.
        if on_branch.sum() < 20 or length < 4 * np.median(tree_radius[tree_branch == b]):
            continue
        ratios.append(np.median(distance[on_branch]) / np.median(tree_radius[tree_branch == b]))
    ratios = np.array(ratios)
    # The inscribed sphere touches the wall where it is nearest, so the median wall distance is
    # a little more than the radius on round vessels and more on flattened or kinked ones; with
    # the radius measured from the surface the two agree by construction, up to pooling.
    low, high = (0.75, 1.1) if measured else (0.9, 1.7)
    vt.check(np.all((ratios > low) & (ratios < high)),
             "%s: wall distance / radius per branch %s within [%g, %g]" % (name, np.round(ratios, 3), low, high))
    vt.check(abs(np.median(ratios) - (1.0 if measured else 1.1)) < 0.1,
             "%s: median ratio %.3f" % (name, np.median(ratios)))

vt.finish()
