"""After TestZeroDChart.xml: the 0D results sat in a line chart beside the 3D view; the chart drew
the simulation's current output after each edit (the stenosis made more severe in the panel, the
vessel bent with the Tortuosity handle), and the pressure drops it showed agree with the 0D
builder's formulas recomputed here from the morphed centerlines and with closed-form estimates."""
import json
import math
import os

import numpy as np

from vtkmodules.util.numpy_support import vtk_to_numpy

from vesselmorph_testing import OpenDataFile, check, check_close, fetch, finish, output_dir, require_plugin

# ZeroDSimulation's defaults (XML/ZeroDSimulation.xml) and the builder's Kt (ZeroDModelBuilder.h).
VISCOSITY, DENSITY, INFLOW, STENOSIS_KT, STENOSIS_THRESHOLD = 0.04, 1.06, 5.0, 1.52, 0.1
RADIUS, LENGTH = 1.0, 10.0  # the IdealizedVessel defaults
HORIZONTAL = 2  # vtkSMViewLayoutProxy::HORIZONTAL: side by side
DYN_PER_MMHG = 1333.22  # the conversion of the simulation's mmHg columns


def builder_drop(arc, radius, flow):
    """Inlet-to-outlet drop of the 0D model Filters/Core/ZeroD/ZeroDModelBuilder.cxx builds on one
    branch: segments cut where the area crosses (1 - threshold) of the median; per segment the
    Poiseuille R from its end radii and the stenosis coefficient S from its largest and smallest
    areas; steady flow through them in series drops R Q + S Q^2 each."""
    level = math.sqrt(1.0 - STENOSIS_THRESHOLD) * np.median(radius)
    narrowed = radius < level
    cuts = [0.0]
    for i in np.flatnonzero(narrowed[1:] != narrowed[:-1]) + 1:
        w = (level - radius[i - 1]) / (radius[i] - radius[i - 1])
        cuts.append(arc[i - 1] + w * (arc[i] - arc[i - 1]))
    cuts.append(arc[-1])

    def area(s):
        return math.pi * np.interp(s, arc, radius) ** 2

    drop = 0.0
    for begin, end in zip(cuts[:-1], cuts[1:]):
        reach = end - begin
        near = (arc >= begin - reach) & (arc <= end + reach)
        inside = (arc > begin) & (arc < end)
        healthy = max(area(begin), area(end), float((math.pi * radius[near] ** 2).max()))
        narrowest = min([area(begin), area(end)] + list(math.pi * radius[inside] ** 2))
        r = math.sqrt(0.5 * (area(begin) + area(end)) / math.pi)
        resistance = 8.0 * VISCOSITY * reach / (math.pi * r ** 4)
        coefficient = STENOSIS_KT * DENSITY / (2.0 * healthy ** 2) * (healthy / narrowest - 1.0) ** 2
        drop += resistance * flow + coefficient * flow * flow
    return drop


def closed_form_drop(area_reduction, length=LENGTH):
    """Poiseuille drop of the whole tube plus the stenosis term with A0/As = 1 / (1 - p)."""
    healthy = math.pi * RADIUS ** 2
    tube = 8.0 * VISCOSITY * length / (math.pi * RADIUS ** 4) * INFLOW
    stenosis = STENOSIS_KT * DENSITY / (2.0 * healthy ** 2) * (1.0 / (1.0 - area_reduction) - 1.0) ** 2 * INFLOW ** 2
    return tube + stenosis


def arc_and_radius(path):
    """Arc length and radius along the single-branch centerline, walked from the inlet (z = 0)."""
    centerlines = fetch(OpenDataFile(path))
    points = np.asarray(centerlines.Points)
    neighbours = {i: [] for i in range(len(points))}
    lines = centerlines.VTKObject.GetLines()
    ids = vtk_to_numpy(lines.GetConnectivityArray())
    offsets = vtk_to_numpy(lines.GetOffsetsArray())
    for begin, end in zip(offsets[:-1], offsets[1:]):
        for a, b in zip(ids[begin:end - 1], ids[begin + 1:end]):
            neighbours[a].append(b)
            neighbours[b].append(a)
    ends = [i for i, n in neighbours.items() if len(n) == 1]
    order = [min(ends, key=lambda i: points[i, 2])]
    while len(order) < len(points):
        order.append(next(n for n in neighbours[order[-1]] if len(order) < 2 or n != order[-2]))
    steps = np.linalg.norm(np.diff(points[order], axis=0), axis=1)
    radius = np.asarray(centerlines.PointData["MaximumInscribedSphereRadius"])[order]
    return np.concatenate([[0.0], np.cumsum(steps)]), radius


def inlet_outlet_drop(series):
    """Last-time inlet minus outlet pressure (dyn/cm^2) of a table's (or the chart's) series,
    in dyn/cm^2 or, when only those are there, in mmHg."""
    unit, scale = ("Pressure ", 1.0) if "Pressure INFLOW" in series else ("Pressure (mmHg) ", DYN_PER_MMHG)
    outlets = [name for name in series if name.startswith(unit + "OUTLET")]
    check(len(outlets) == 1, "one outlet pressure series: %s" % outlets)
    return scale * (series[unit + "INFLOW"][-1] - series[outlets[0]][-1])


require_plugin()
out = output_dir()
stages = json.load(open(os.path.join(out, "GuiZeroDChart.json")))
drops, lengths = {}, {}
for stage in ("moderate", "severe", "bent"):
    recorded = stages[stage]
    # The chart shares the layout with the 3D view, the two halves of one side-by-side split.
    check(recorded["split_direction"] == HORIZONTAL and
          {recorded["chart_location"], recorded["render_view_location"]} == {1, 2},
          "%s: the chart is beside the 3D view (split %d, cells %d and %d)" % (
              stage, recorded["split_direction"], recorded["chart_location"], recorded["render_view_location"]))
    plots, table = recorded["chart_plots"], recorded["simulation_output"]
    # Right after Apply the chart draws the pressures in mmHg (the plugin's default for 0D results);
    # after the user chose the pressures in dyn/cm^2 instead, the updates keep that choice.
    shown = [name for name in table if name.startswith("Pressure (mmHg) ")] if stage == "moderate" else [
        name for name in table if name.startswith("Pressure ") and "mmHg" not in name]
    check(sorted(plots) == sorted(shown), "%s: the chart draws %s" % (stage, sorted(plots)))
    check(all(plots[name] == table[name] for name in plots),
          "%s: every plotted series is the simulation's current output" % stage)
    drops[stage] = inlet_outlet_drop(plots)

    arc, radius = arc_and_radius(os.path.join(out, "GuiZeroDChartCenterlines%s.vtp" % stage))
    lengths[stage] = arc[-1]
    check_close(drops[stage], builder_drop(arc, radius, INFLOW), 0.01 * drops[stage],
                "%s: the chart's drop is the builder's R Q + S Q^2 on the morphed centerlines" % stage)
    p = recorded["area_reduction"] / 100.0
    estimate = closed_form_drop(p, arc[-1])
    check_close(drops[stage], estimate, 0.15 * estimate,
                "%s (%.0f %%, length %.2f): the chart's drop against tube Poiseuille + stenosis term" % (
                    stage, 100 * p, arc[-1]))

check(stages["severe"]["active_view"] == "RenderView", "the edit was applied with the 3D view active, not the chart")
check(stages["moderate"]["area_reduction"] == 50.0 and stages["severe"]["area_reduction"] == 75.0,
      "the panel edit took the stenosis from 50 to 75 %")
check(drops["severe"] > 2.0 * drops["moderate"],
      "the chart updated: the drop grew from %.3f to %.3f dyn/cm^2" % (drops["moderate"], drops["severe"]))
# The growth is the stenosis term's: Kt rho Q^2 / (2 A0^2) ((1/0.25 - 1)^2 - (1/0.5 - 1)^2).
expected_growth = closed_form_drop(0.75) - closed_form_drop(0.5)
check_close(drops["severe"] - drops["moderate"], expected_growth, 0.05 * expected_growth,
            "the drop grew by the stenosis coefficient's change")

# The drag bent the vessel without Apply: the centerline stretched with its lumen profile, so the
# viscous (Poiseuille) part of the drop scales with the length; the stenosis term S Q^2 does not.
check(lengths["bent"] > lengths["severe"] + 0.5,
      "the drag lengthened the centerline: %.3f -> %.3f" % (lengths["severe"], lengths["bent"]))
stenosis_term = closed_form_drop(0.75, 0.0)
expected_growth = (drops["severe"] - stenosis_term) * (lengths["bent"] / lengths["severe"] - 1.0)
check_close(drops["bent"] - drops["severe"], expected_growth, 0.15 * expected_growth,
            "the chart updated after the drag: the viscous drop grew with the length")
finish()
