"""Runs inside the ParaView GUI during XML playback (Python shell): traces the session and
records what the GUI did, for a pvpython check after the GUI exits."""
import json
import os

from paraview import servermanager, smtrace
from paraview.simple import (FindSource, GetActiveView, GetDisplayProperties, GetLayout, GetViews, OutputPort, Render,
                             SaveData)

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


def show_pressure_series(simulation="ZeroDSimulation1"):
    """Draws the pressures in dyn/cm^2 in the 0D chart instead of its default mmHg ones, as a
    user would tick them in the display properties."""
    chart = [view for view in GetViews() if view.GetXMLName() == "XYChartView"][0]
    display = GetDisplayProperties(FindSource(simulation), view=chart)
    series = display.GetProperty("SeriesVisibility").Available
    display.SeriesVisibility = [name for name in series if name.startswith("Pressure ") and "mmHg" not in name]
    Render(chart)


def record_zerod_chart(stage, simulation="ZeroDSimulation1", stenosis="Stenosis1"):
    """Appends to GuiZeroDChart.json, at this stage: where the chart sits in the layout, the
    series the chart's own plots draw, the simulation's output table and the stenosis severity;
    saves the morphed centerlines the simulation ran on (for an independent estimate)."""
    views = {view.GetXMLName(): view for view in GetViews()}
    chart, render = views["XYChartView"], views["RenderView"]
    layout = GetLayout(chart)
    plots = {}
    context_chart = chart.GetClientSideObject().GetContextItem()
    for index in range(context_chart.GetNumberOfPlots()):
        plot = context_chart.GetPlot(index)
        table = plot.GetInput()
        if plot.GetVisible() and table is not None:
            # The plot's own Y column (input array 1 of its mapper), as the chart drew it.
            column = plot.GetData().GetInputArrayToProcess(1, table)
            plots[column.GetName()] = [column.GetValue(row) for row in range(column.GetNumberOfTuples())]
    output = servermanager.Fetch(FindSource(simulation), idx=0)
    table = {output.GetColumnName(c): [output.GetColumn(c).GetValue(row) for row in range(output.GetNumberOfRows())]
             for c in range(output.GetNumberOfColumns())}
    path = os.path.join(OUTPUT, "GuiZeroDChart.json")
    stages = json.load(open(path)) if os.path.exists(path) else {}
    stages[stage] = {
        "split_direction": layout.GetSplitDirection(0),
        "chart_location": layout.GetViewLocation(chart),
        "render_view_location": layout.GetViewLocation(render),
        "active_view": GetActiveView().GetXMLName(),
        "chart_plots": plots,
        "simulation_output": table,
        "area_reduction": FindSource(stenosis).GetPropertyValue("AreaReduction"),
    }
    json.dump(stages, open(path, "w"), indent=1)
    SaveData(os.path.join(OUTPUT, "GuiZeroDChartCenterlines%s.vtp" % stage), proxy=FindSource(simulation).Input)
