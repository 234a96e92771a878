"""The live Tortuosity drag as a user sees it: the ParaView GUI plays back a mouse drag of the
handle (40 motions) on each real model in ../shared/data, with the Tortuosity panel open, and
records when every frame of the 3D view ends. Prints, per model, the frames rendered per drag
step, the time per step (first to last frame of the drag over the steps) and the steps per second
a user sees.
A bench, not a test: run it on an otherwise idle machine.

    VESSELMORPH_SHARED_DATA=../shared/data xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \\
        python3 Testing/Benchmark/GuiDragBench.py [build directory]
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile

build = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build")
plugin_dir = os.path.join(build, "lib", "paraview-5.11", "plugins", "VesselMorph")
root = os.path.join(os.environ.get("VESSELMORPH_SHARED_DATA", "../shared/data"), "models")
models = [
    ("SimVascular aorto-iliac demo", "sv_demo_aortoiliac/model_surface.vtp", "sv_demo_aortoiliac/centerlines.vtp"),
    ("VMR 0003 aortic arch", "vmr0003_aortic_arch/svprojects_0003_H_AO_SVD_Models_0065_1001.vtp",
     "vmr0003_aortic_arch/svprojects_0003_H_AO_SVD_Models_0065_1001_slicer.vtp"),
    ("VMTK aorta", "vmtk_aorta/aorta-surface.vtp", "vmtk_aorta/aorta-centerline.vtp"),
    ("coronary phantom", "coronary_phantom/coronary-phantom-surface.stl",
     "coronary_phantom/coronary-phantom-centerlines.vtk"),
]
MOTIONS = 40
VIEWPORT = ("pqClientMainWindow/centralwidget/MultiViewWidget/CoreWidget/qt_tabwidget_stackedwidget/"
            "MultiViewWidget1/Container/Frame.0/CentralWidgetFrame/Viewport")
SHELL = "pqClientMainWindow/pythonShellDock/pythonShell/consoleWidget"

# Runs in the GUI's Python shell: opens the model and adds a Tortuosity with its handle on a free
# control point a third along the centerline.
SETUP = r'''
import time, numpy
from paraview import servermanager as sm
from paraview.simple import *
surface = OpenDataFile(r"{surface}")
centerlines = OpenDataFile(r"{centerlines}")
drag = Tortuosity(Input=surface, Centerlines=centerlines)
view = GetActiveViewOrCreate("RenderView")
lines = numpy.asarray(sm.Fetch(centerlines).GetPoints().GetData())
for fraction in numpy.linspace(0.33, 0.75, 15):
    drag.HandlePosition = list(lines[int(fraction * len(lines))])
    drag.UpdatePipeline()
    drag.UpdatePropertyInformation()
    info = numpy.array(drag.GetProperty("ControlPointInformation")).reshape(-1, 8)
    if len(info):
        break
free = numpy.flatnonzero(info[:, 6] != 1)
grab = info[free[numpy.argmin(numpy.linalg.norm(info[free, :3] - numpy.array(drag.HandlePosition), axis=1))]]
drag.HandlePosition = list(grab[:3])
drag.TargetPosition = list(grab[:3])
Show(drag, view)
Hide(surface, view)
Hide(centerlines, view)
SetActiveSource(drag)
'''

# After Apply (which may reset the camera): look at the grabbed point from the side, from as far
# as the model is large, so that the handle is in the middle and the model fills the view.
CAMERA = r'''
Render(view)  # paraview.simple resets the camera on a view's first render: before setting it
along = grab[:3] - info[int(grab[7]), :3]
along /= numpy.linalg.norm(along)
side = numpy.cross(along, [0, 0, 1] if abs(along[2]) < 0.9 else [1, 0, 0])
side /= numpy.linalg.norm(side)
view.CameraFocalPoint = list(grab[:3])
view.CameraPosition = list(grab[:3] + 1.5 * float(info[:, 3:6].ptp(axis=0).max()) * side)
view.CameraViewUp = list(along)
Render(view)
frames = []
view.GetRenderWindow().AddObserver("EndEvent", lambda caller, event: frames.append(time.perf_counter()))
'''

SAVE = r'''
import json
json.dump({{"frames": frames, "path": len(FindSource("Tortuosity1").DragPath) // 3,
           "points": FindSource("Tortuosity1").GetDataInformation().GetNumberOfPoints()}}, open(r"{result}", "w"))
'''


def shell(command):
    # One line for the playback: the shell runs it with exec.
    return '  <pqevent object="%s" command="executeCommand" arguments="exec(%s)" />\n' % (
        SHELL, json.dumps(command).replace('"', "&quot;").replace("<", "&lt;").replace(">", "&gt;"))


def session(surface, centerlines, result):
    events = shell(SETUP.format(surface=surface, centerlines=centerlines))
    events += '  <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />\n'
    events += shell(CAMERA)
    events += '  <pqevent object="%s" command="mousePress" arguments="(0.5,0.5,1,1,0)" />\n' % VIEWPORT
    for k in range(1, MOTIONS + 1):
        events += '  <pqevent object="%s" command="mouseMove" arguments="(%.4f,0.5,1,1,0)" />\n' % (
            VIEWPORT, 0.5 + 0.15 * k / MOTIONS)
    events += '  <pqevent object="%s" command="mouseRelease" arguments="(%.4f,0.5,1,0,0)" />\n' % (VIEWPORT, 0.65)
    events += shell(SAVE.format(result=result))
    return '<?xml version="1.0" ?>\n<pqevents>\n' + events + "</pqevents>\n"


print("%-30s %9s %8s %11s %11s %13s" % ("model", "vertices", "steps", "frames/step", "ms per step", "steps per s"))
with tempfile.TemporaryDirectory() as scratch:
    for name, surface_file, centerline_file in models:
        surface = os.path.join(root, surface_file)
        if not os.path.exists(surface):
            print("%-30s skipped: shared data not found" % name)
            continue
        result = os.path.join(scratch, "result.json")
        script = os.path.join(scratch, "drag.xml")
        with open(script, "w") as out:
            out.write(session(surface, os.path.join(root, centerline_file), result))
        env = dict(os.environ, PV_PLUGIN_PATH=plugin_dir)
        subprocess.run(["paraview", "--dr", "--test-script=" + script, "--test-directory=" + scratch, "--exit"],
                       env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=600)
        if not os.path.exists(result):
            print("%-30s failed: the playback saved no result" % name)
            continue
        data = json.load(open(result))
        os.remove(result)
        frames = data["frames"]
        if data["path"] == 0 or len(frames) < 2:
            print("%-30s failed: the drag did not move the handle" % name)
            continue
        motion = (frames[-1] - frames[0]) / data["path"]
        print("%-30s %9d %8d %11.2f %11.1f %13.1f" % (name, data["points"], data["path"], (len(frames) - 1) / data["path"],
                                                   1e3 * motion, 1.0 / motion))
