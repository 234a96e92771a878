"""Runs inside the ParaView GUI during XML playback (Python shell): traces the session and
records what the GUI did, for a pvpython check after the GUI exits."""
import json
import os

from paraview import smtrace
from paraview.simple import FindSource, GetActiveView, OutputPort, SaveData

OUTPUT = os.environ["VESSELMORPH_TEST_OUTPUT"]


def start_trace():
    smtrace.start_trace()


_frames = []


def count_frames():
    """Counts the frames the active 3D view renders from now on (see record)."""
    GetActiveView().GetRenderWindow().AddObserver("EndEvent", lambda caller, event: _frames.append(event))


def record(stage, tool="Tortuosity1"):
    """Appends the tool's drag properties at this stage to <tool>.json."""
    proxy = FindSource(tool)
    path = os.path.join(OUTPUT, "Gui%s.json" % tool)
    stages = json.load(open(path)) if os.path.exists(path) else {}
    stages[stage] = {name: list(proxy.GetPropertyValue(name)) for name in proxy.ListProperties()
                     if name in ("HandlePosition", "TargetPosition", "DragPath", "Center", "PinnedPointIds")}
    stages[stage]["FramesRendered"] = len(_frames)
    json.dump(stages, open(path, "w"), indent=1)


def finish(tool="Tortuosity1"):
    """Saves the trace and the tool's surface and control points as the GUI has them."""
    with open(os.path.join(OUTPUT, "Gui%sTrace.py" % tool), "w") as trace:
        trace.write(smtrace.stop_trace() or "")
    proxy = FindSource(tool)
    SaveData(os.path.join(OUTPUT, "Gui%sSurface.vtp" % tool), proxy=OutputPort(proxy, 0))
    save_control_points("", tool)


def save_control_points(stage, tool="Tortuosity1"):
    SaveData(os.path.join(OUTPUT, "Gui%sControlPoints%s.vtp" % (tool, stage)), proxy=OutputPort(FindSource(tool), 2))
