"""VesselMorph demo on a built-in idealized Y bifurcation.

Builds the vessel and its model, then chains the three svMorph tools: a tortuosity drag that
bends the trunk, a saccular aneurysm on the outside of the bend (the paper's lopsided case) and
a 60 % stenosis on one daughter; writes the surfaces, centerlines and pictures, checks the
result and writes a SimVascular mesh-complete folder with a TetGen volume mesh. Run by ./demo.sh (pvpython
with the plugin on PV_PLUGIN_PATH); writes into $VESSELMORPH_DEMO_OUTPUT (default ./demo-output).
"""
import os

from paraview import servermanager
from paraview.simple import (Aneurysm, ColorBy, CreateView, Delete, GetColorTransferFunction, IdealizedVessel,
                             OutputPort, SaveData, SaveScreenshot, Show, Stenosis, Tortuosity, Tube, VesselModel,
                             VesselQuality, VolumeMesh, ZeroDSimulation)

out = os.environ.get("VESSELMORPH_DEMO_OUTPUT", os.path.abspath("demo-output"))
os.makedirs(out, exist_ok=True)


def picture(surface_port, centerline_port, name, colour_by_branch=False, controls_port=None):
    view = CreateView("RenderView")
    view.ViewSize = [1000, 700]
    view.OrientationAxesVisibility = 0
    surface = Show(surface_port, view)
    if colour_by_branch:
        ColorBy(surface, ("POINTS", "BranchId"))
        GetColorTransferFunction("BranchId").RescaleTransferFunction(0, 2)
    else:
        surface.DiffuseColor = [0.85, 0.35, 0.3]
    surface.Opacity = 0.5
    Show(Tube(Input=centerline_port, Radius=0.06), view)
    if controls_port is not None:
        controls = Show(controls_port, view)
        controls.SetRepresentationType("Points")
        controls.PointSize = 10
        controls.RenderPointsAsSpheres = 1
        ColorBy(controls, ("POINTS", "Junction"))
    view.CameraPosition = [0, -40, 9]
    view.CameraFocalPoint = [0, 0, 9]
    view.CameraViewUp = [0, 0, 1]
    view.ResetCamera()
    SaveScreenshot(os.path.join(out, name), view, ImageResolution=[1000, 700])
    Delete(view)


vessel = IdealizedVessel(Shape=2, Radius=1.0, Length=8.0, DaughterLength=8.0, BifurcationAngle=60.0)
model = VesselModel(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1))
SaveData(os.path.join(out, "surface.vtp"), proxy=OutputPort(vessel, 0))
SaveData(os.path.join(out, "centerlines.vtp"), proxy=OutputPort(vessel, 1))
SaveData(os.path.join(out, "control-points.vtp"), proxy=OutputPort(model, 2))
picture(OutputPort(model, 0), OutputPort(model, 1), "vessel-model.png", True, OutputPort(model, 2))

# Chained edits: bend the trunk, bulge the outside of the bend, narrow the right daughter.
bend = Tortuosity(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), HandlePosition=[0, 0, 4],
                  TargetPosition=[-1.5, 0, 4])
aneurysm = Aneurysm(Input=OutputPort(bend, 0), Centerlines=OutputPort(bend, 1), Center=[-2.5, 0, 4],
                    SnapToCenterline=0, Radius=2.5, Exponent=2.0, Height=1.2)
stenosis = Stenosis(Input=OutputPort(aneurysm, 0), Centerlines=OutputPort(aneurysm, 1), Center=[2.0, 0, 11.5],
                    AreaReduction=60, Width=0.8)
SaveData(os.path.join(out, "morphed-surface.vtp"), proxy=OutputPort(stenosis, 0))
SaveData(os.path.join(out, "morphed-centerlines.vtp"), proxy=OutputPort(stenosis, 1))
picture(OutputPort(stenosis, 0), OutputPort(stenosis, 1), "morphed.png")

# What the edits do to blood flow: 0D models of the original and the morphed vessel, pulsatile
# inflow (mean 30 cm^3/s), RCR outlets (total 4000 dyn s/cm^5, 2e-4 cm^5/dyn), cgs units.
chart = CreateView("XYChartView")
chart.ViewSize = [1000, 600]
chart.LeftAxisTitle = "pressure (mmHg)"
chart.BottomAxisTitle = "time (s)"
chart.ChartTitle = "0D pressures over the last cardiac cycle: original (thin) and morphed (thick)"
for label, source, width in (("original", vessel, 1), ("morphed", stenosis, 3)):
    zerod = ZeroDSimulation(Input=OutputPort(source, 1), Pulsatile=1, Inflow=30.0, TotalResistance=4000.0,
                            TotalCompliance=2e-4)
    zerod.UpdatePipeline()
    table = servermanager.Fetch(zerod)
    columns = [table.GetColumnName(i) for i in range(table.GetNumberOfColumns())]
    pressures = [c for c in columns if c.startswith("Pressure (mmHg)")]
    shown = Show(OutputPort(zerod, 0), chart)
    shown.UseIndexForXAxis = 0
    shown.XArrayName = "Time"
    shown.SeriesVisibility = pressures
    shown.SeriesLineThickness = [v for c in pressures for v in (c, str(width))]
    shown.SeriesLabel = [v for c in pressures for v in (c, c.replace("Pressure (mmHg) ", "") + " " + label)]
    inlet = table.GetColumnByName("Pressure (mmHg) INFLOW")
    mean = sum(inlet.GetValue(j) for j in range(inlet.GetNumberOfTuples())) / inlet.GetNumberOfTuples()
    print("0D, %s vessel: mean inlet pressure %.1f mmHg" % (label, mean))
SaveScreenshot(os.path.join(out, "0d-pressures.png"), chart, ImageResolution=[1000, 600])
Delete(chart)

# Simulation-ready: check the morphed surface, mesh it with TetGen, write SimVascular's mesh-complete.
quality = VesselQuality(Input=OutputPort(stenosis, 0))
quality.UpdatePipeline()
report = servermanager.Fetch(quality).GetFieldData()
print("Morphed surface: %d boundary edges, %d self-intersections, minimum angle %.1f degrees"
      % (report.GetArray("BoundaryEdges").GetValue(0), report.GetArray("SelfIntersections").GetValue(0),
         report.GetArray("MinimumAngle").GetValue(0)))
mesh = VolumeMesh(Input=OutputPort(stenosis, 0), MaximumEdgeSize=0.3)
writer = servermanager.writers.SimVascularMeshWriter(Input=OutputPort(mesh, 0),
                                                     FileName=os.path.join(out, "mesh-complete"))
writer.UpdatePipeline()

print("Idealized bifurcation: %d surface points, %d control points; outputs in %s"
      % (vessel.GetDataInformation(0).GetNumberOfPoints(), model.GetDataInformation(2).GetNumberOfPoints(), out))
