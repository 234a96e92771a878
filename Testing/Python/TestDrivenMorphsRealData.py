"""A Stenosis and an Aneurysm driven like sliders on real models give what new filters give, to the bit.

A filter keeps its band and its sections' last cuts between updates (repeated, or followed from the
last loop); every output array of the surface and the centerlines must still be a new filter's.
"""
import numpy as np

import vesselmorph_testing as vt
from paraview.simple import Aneurysm, Delete, OpenDataFile, Stenosis, Subdivide
from vtkmodules.util.numpy_support import vtk_to_numpy

vt.require_plugin()
vt.shared_data("models")

MODELS = [
    ("vmtk_aorta/aorta-surface.vtp", "vmtk_aorta/aorta-centerline.vtp"),
    ("sv_demo_aortoiliac/model_surface.vtp", "sv_demo_aortoiliac/centerlines.vtp"),
]


def outputs(tool):
    """Every array of both outputs, by port and name (the points too)."""
    arrays = {}
    for port in (0, 1):
        data = vt.fetch(tool, port).VTKObject
        arrays[(port, "points")] = vtk_to_numpy(data.GetPoints().GetData()).copy()
        for attributes in (data.GetPointData(), data.GetCellData()):
            for i in range(attributes.GetNumberOfArrays()):
                if attributes.GetArray(i) is not None:
                    arrays[(port, attributes.GetArrayName(i))] = vtk_to_numpy(attributes.GetArray(i)).copy()
    return arrays


def same(driven, fresh):
    return driven.keys() == fresh.keys() and all(np.array_equal(driven[k], fresh[k], equal_nan=True) for k in driven)


for surface_file, centerline_file in MODELS:
    name = surface_file.split("/")[0]
    surface = Subdivide(Input=OpenDataFile(vt.shared_data("models/" + surface_file)), NumberofSubdivisions=1)
    centerlines = OpenDataFile(vt.shared_data("models/" + centerline_file))
    tree = vt.fetch(centerlines).VTKObject
    points = vtk_to_numpy(tree.GetPoints().GetData()).astype(float)
    k = len(points) // 3  # a third of the way through the points, where the bench puts the tools
    data = tree.GetPointData()
    radii = vtk_to_numpy(data.GetArray("MaximumInscribedSphereRadius"))
    radius = float(radii[k])
    centre = list(points[k])
    # (As the filter does: the input's section areas, else pi r^2.)
    rest_area = vtk_to_numpy(data.GetArray("CenterlineSectionArea")) if data.GetArray("CenterlineSectionArea") \
        else np.pi * radii ** 2

    # Small steps (sections repeated or followed from their last loop), then jumps.
    stenosis = Stenosis(Input=surface, Centerlines=centerlines, Center=centre, Width=2.0 * radius)
    for p in (40.0, 40.1, 40.2, 40.3, 45.0, 45.1, 70.0, 20.0):
        stenosis.AreaReduction = p
        driven = outputs(stenosis)
        fresh_tool = Stenosis(Input=surface, Centerlines=centerlines, Center=centre, Width=2.0 * radius,
                              AreaReduction=p)
        vt.check(same(driven, outputs(fresh_tool)), "%s, Stenosis %g %%: every output array a new filter's" % (name, p))
        Delete(fresh_tool)
        area = driven[(1, "CenterlineSectionArea")]
        # The section at the centre closes by about the area asked (its vertices move toward nearby
        # centerline points, not one centre: within 7 % on these models).
        vt.check_close(area[k] / rest_area[k], 1.0 - p / 100.0, 0.1 * (1.0 - p / 100.0),
                       "%s, Stenosis %g %%: section area ratio at the centre" % (name, p))

    aneurysm = Aneurysm(Input=surface, Centerlines=centerlines, Center=centre, Radius=3.0 * radius)
    widest = []
    for h in (0.5, 0.51, 0.52, 0.8, 0.3):
        aneurysm.Height = h * radius
        driven = outputs(aneurysm)
        fresh_tool = Aneurysm(Input=surface, Centerlines=centerlines, Center=centre, Radius=3.0 * radius,
                              Height=h * radius)
        vt.check(same(driven, outputs(fresh_tool)), "%s, Aneurysm %g radii: every output array a new filter's" % (name, h))
        Delete(fresh_tool)
        widest.append(driven[(1, "MaximumInscribedSphereRadius")][k])
    # A higher bulge widens the lumen at its centre more.
    vt.check(widest[4] < widest[0] < widest[1] < widest[2] < widest[3],
             "%s, Aneurysm: the radius at the centre grows with the height (%s)" % (name, np.round(widest, 4)))

vt.finish()
