"""After the GUI drag (TestTortuosityDrag.xml): the recorded drag is the mouse path, the dragged
control point reached it, and the session's Python trace replays in pvpython to the same surface."""
import json
import os

import numpy as np

from vesselmorph_testing import (IdealizedVessel, OpenDataFile, check, check_close, fetch, finish,
                                 output_dir, require_plugin, sm)

require_plugin()
out = output_dir()
stages = json.load(open(os.path.join(out, "GuiTortuosity1.json")))
drag = stages["dragged"]
path = np.array(drag["DragPath"]).reshape(-1, 3)
handle = np.array(drag["HandlePosition"])
target = np.array(drag["TargetPosition"])
# Five mouse motions to the right in the +X view move the handle along -Y, in the view plane.
check(len(path) == 5, "one drag step per mouse motion: %d steps" % len(path))
check(bool(np.all(np.diff(path[:, 1]) < 0)), "the handle moves along -Y with the mouse")
check(float(np.ptp(path[:, [0, 2]], axis=0).max()) < 1e-9, "the handle stays in the view plane x = 0, z = 5")
check(np.allclose(path[-1], target, atol=1e-12), "TargetPosition is the last drag position")
check(float(np.linalg.norm(target - handle)) > 2.0, "a drag of more than two radii: %.3f" % np.linalg.norm(target - handle))

reader = OpenDataFile(os.path.join(out, "GuiTortuosity1ControlPoints.vtp"))
controls = fetch(reader)
roles = np.asarray(controls.PointData["Role"])
check(int(np.sum(roles == 2)) == 1, "one dragged control point")
radius = IdealizedVessel().Radius
dragged = np.asarray(controls.Points)[roles == 2][0]
check_close(float(np.linalg.norm(dragged - target)), 0.0, 0.01 * radius, "the dragged control point reaches the handle")
pinned = np.asarray(controls.Points)[roles == 1]
check(len(pinned) == 2 and np.allclose(np.abs(pinned[:, 2] - 5.0), 5.0, atol=1e-12), "both ends pinned in place")

gui = np.asarray(fetch(OpenDataFile(os.path.join(out, "GuiTortuosity1Surface.vtp"))).Points)
rest = np.asarray(fetch(IdealizedVessel()).Points)
moved = np.linalg.norm(gui - rest, axis=1).max()
check_close(float(moved), float(np.linalg.norm(target - handle)), 0.05 * radius,
            "the wall moves as far as the handle")

# Pinning control point 3 from the widget's table: it returns to rest, the drag stays.
pinned_stage = stages["pinned"]
check(pinned_stage["PinnedPointIds"] == [3], "the table pinned control point 3: %s" % pinned_stage["PinnedPointIds"])
check(pinned_stage["DragPath"] == drag["DragPath"], "pinning keeps the recorded drag")
after = fetch(OpenDataFile(os.path.join(out, "GuiTortuosity1ControlPointspinned.vtp")))
check(int(np.asarray(after.PointData["Role"])[3]) == 1, "control point 3 is shown pinned")
check_close(float(np.linalg.norm(np.asarray(after.Points)[3] - np.asarray(after.PointData["RestPosition"])[3])), 0.0,
            1e-12, "the pinned control point is back at rest")

# Three more motions continue the drag; each renders the view once (the handle's own frame,
# showing the new step), besides the four frames of the press and the release (10 frames for
# these motions when each motion rendered twice, doubling the cost of a live drag).
continued = stages["continued"]
steps = len(continued["DragPath"]) // 3 - len(path)
check(steps == 3, "three more drag steps: %d" % steps)
frames = continued["FramesRendered"]
check(steps <= frames <= steps + 4, "one frame per drag motion: %d frames for %d motions" % (frames, steps))

# The trace of the GUI session, replayed here, gives the same surface.
namespace = {}
exec(open(os.path.join(out, "GuiTortuosity1Trace.py")).read(), namespace)
replayed = np.asarray(fetch(namespace["tortuosity1"]).Points)
check(replayed.shape == gui.shape, "replayed surface has the GUI's points")
check_close(float(np.abs(replayed - gui).max()), 0.0, 1e-9, "the Python trace replays the drag exactly")
finish()
