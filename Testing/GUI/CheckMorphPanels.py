"""After TestMorphPanels.xml: the stenosis handle dragged off the vessel snapped back onto the
centerline, the band of +-2 sigma is what the widget marked, and the session's trace (with the
Aneurysm chained on the Stenosis's outputs) replays to a 50 % stenosis."""
import json
import os
import re

import numpy as np

from vesselmorph_testing import OpenDataFile, check, check_close, fetch, finish, output_dir, require_plugin

require_plugin()
out = output_dir()
center = np.array(json.load(open(os.path.join(out, "GuiStenosis1.json")))["applied"]["Center"])
check(float(np.abs(center[:2]).max()) < 1e-9, "the stenosis centre snapped onto the centerline x = y = 0")
check(center[2] > 5.5, "the handle moved up the vessel with the mouse: z = %.3f" % center[2])

controls = fetch(OpenDataFile(os.path.join(out, "GuiStenosis1ControlPoints.vtp")))
z = np.asarray(controls.Points)[:, 2]
in_band = np.asarray(controls.PointData["Role"]) == 3
sigma = 1.0  # the default Width
check(bool(in_band.any()), "the widget marks the region of influence")
check(bool(np.all(np.abs(z[in_band] - center[2]) <= 2 * sigma + 1e-9)), "marked points lie within 2 sigma")
check(bool(np.all(np.abs(z[~in_band] - center[2]) > 2 * sigma - 1e-9)), "unmarked points lie beyond 2 sigma")

trace = open(os.path.join(out, "GuiStenosis1Trace.py")).read()
check(re.search(r"Aneurysm\(.*Input=stenosis1\w*,\s*Centerlines=OutputPort\(stenosis1\w*, ?1\)", trace, re.S) is not None,
      "the Aneurysm was chained on the Stenosis's surface and centerlines")
namespace = {}
exec(trace, namespace)
area = np.asarray(fetch(namespace["stenosis1"], 1).PointData["CenterlineSectionArea"])
check_close(float(area.min() / area.max()), 0.5, 0.01, "the replayed stenosis removes 50 % of the lumen area")
finish()
