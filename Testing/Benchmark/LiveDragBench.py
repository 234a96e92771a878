"""The GUI's live Tortuosity drag on the real models in ../shared/data: each mouse motion appends
one handle position to DragPath, updates the pipeline and renders the view (what the handle
widget does per motion), with the view as the open panel shows it (see-through surface without
depth peeling, centerlines, control points as spheres). Prints the medians of the update and of the render per motion, and
the updates per second they allow.
A bench, not a test.

    PV_PLUGIN_PATH=build/lib/paraview-5.11/plugins/VesselMorph VESSELMORPH_SHARED_DATA=../shared/data \\
        xvfb-run -a -s "-noreset" pvpython Testing/Benchmark/LiveDragBench.py [motions]
"""
import os
import statistics
import sys
import time

import numpy as np

from paraview import servermanager as sm
from paraview.simple import CreateView, OpenDataFile, OutputPort, Render, ResetCamera, Show, Tortuosity

motions = int(sys.argv[1]) if len(sys.argv) > 1 else 40
root = os.path.join(os.environ.get("VESSELMORPH_SHARED_DATA", "../shared/data"), "models")
models = [
    ("SimVascular aorto-iliac demo", "sv_demo_aortoiliac/model_surface.vtp", "sv_demo_aortoiliac/centerlines.vtp"),
    ("VMR 0003 aortic arch", "vmr0003_aortic_arch/svprojects_0003_H_AO_SVD_Models_0065_1001.vtp",
     "vmr0003_aortic_arch/svprojects_0003_H_AO_SVD_Models_0065_1001_slicer.vtp"),
    ("VMTK aorta", "vmtk_aorta/aorta-surface.vtp", "vmtk_aorta/aorta-centerline.vtp"),
    ("VMTK aorta subdivided", "vmtk_aorta/aorta-surface-subdivided-206k.vtp", "vmtk_aorta/aorta-centerline.vtp"),
    ("coronary phantom", "coronary_phantom/coronary-phantom-surface.stl",
     "coronary_phantom/coronary-phantom-centerlines.vtk"),
]
view = CreateView("RenderView")
view.ViewSize = [800, 600]
print("%-30s %9s %10s %10s %10s %10s" % ("model", "vertices", "first (s)", "update ms", "render ms", "updates/s"))
for name, surface_file, centerline_file in models:
    if not os.path.exists(os.path.join(root, surface_file)):
        print("%-30s skipped: shared data not found" % name)
        continue
    surface = OpenDataFile(os.path.join(root, surface_file))
    centerlines = OpenDataFile(os.path.join(root, centerline_file))
    lines = np.asarray(sm.Fetch(centerlines).GetPoints().GetData())
    drag = Tortuosity(Input=surface, Centerlines=centerlines)
    # A first update (binding included) with the handle a quarter along the centerline, or a
    # little farther where that is a pinned point.
    for fraction in np.linspace(0.25, 0.75, 11):
        drag.HandlePosition = list(lines[int(fraction * len(lines))])
        start = time.perf_counter()
        drag.UpdatePipeline()
        first = time.perf_counter() - start
        drag.UpdatePropertyInformation()
        info = np.array(drag.GetProperty("ControlPointInformation")).reshape(-1, 8)
        if len(info):
            break
    # Grab the unpinned control point nearest a quarter along the centerline and move it
    # sideways by one control-point spacing (one mean radius) over the motions, as a mouse does.
    free = np.flatnonzero(info[:, 6] != 1)
    grab = info[free[np.argmin(np.linalg.norm(info[free, :3] - np.array(drag.HandlePosition), axis=1))]]
    spacing = np.linalg.norm(grab[:3] - info[int(grab[7]), :3])
    tangent = (grab[:3] - info[int(grab[7]), :3]) / spacing
    direction = np.cross(tangent, [0.0, 0.0, 1.0] if abs(tangent[2]) < 0.9 else [1.0, 0.0, 0.0])
    direction /= np.linalg.norm(direction)
    drag.HandlePosition = list(grab[:3])
    # What the view shows while the Tortuosity panel is open.
    Show(drag, view).Opacity = 0.35
    Show(OutputPort(drag, 1), view)
    controls = Show(OutputPort(drag, 2), view)
    controls.RenderPointsAsSpheres = 1
    controls.PointSize = 14
    view.DepthPeeling = 0
    ResetCamera(view)
    Render(view)
    path, updates, renders = [], [], []
    for k in range(1, motions + 1):
        start = time.perf_counter()
        path.extend(grab[:3] + direction * spacing * k / motions)
        drag.DragPath = path
        drag.TargetPosition = path[-3:]
        drag.UpdatePipeline()
        updated = time.perf_counter()
        Render(view)
        updates.append(updated - start)
        renders.append(time.perf_counter() - updated)
    update, render = statistics.median(updates), statistics.median(renders)
    points = drag.GetDataInformation().GetNumberOfPoints()
    print("%-30s %9d %10.2f %10.1f %10.1f %10.1f" % (name, points, first, 1e3 * update, 1e3 * render,
                                                      1.0 / (update + render)))
