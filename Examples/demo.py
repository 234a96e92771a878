"""VesselMorph demo: an idealized Y bifurcation, its vessel model and a rendered picture.

Run by ./demo.sh (pvpython with the plugin on PV_PLUGIN_PATH); writes into
$VESSELMORPH_DEMO_OUTPUT (default ./demo-output).
"""
import os

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, IdealizedVessel, OutputPort,
                             SaveData, SaveScreenshot, Show, Tube, VesselModel)

out = os.environ.get("VESSELMORPH_DEMO_OUTPUT", os.path.abspath("demo-output"))
os.makedirs(out, exist_ok=True)

vessel = IdealizedVessel(Shape=2, Radius=1.0, Length=8.0, DaughterLength=7.0, BifurcationAngle=70.0)
model = VesselModel(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1))
SaveData(os.path.join(out, "surface.vtp"), proxy=OutputPort(vessel, 0))
SaveData(os.path.join(out, "centerlines.vtp"), proxy=OutputPort(vessel, 1))
SaveData(os.path.join(out, "control-points.vtp"), proxy=OutputPort(model, 2))

view = CreateView("RenderView")
view.ViewSize = [1000, 800]
view.OrientationAxesVisibility = 0
surface = Show(OutputPort(model, 0), view)
ColorBy(surface, ("POINTS", "BranchId"))
GetColorTransferFunction("BranchId").RescaleTransferFunction(0, 2)
surface.Opacity = 0.5
Show(Tube(Input=OutputPort(model, 1), Radius=0.06), view)
controls = Show(OutputPort(model, 2), view)
controls.SetRepresentationType("Points")
controls.PointSize = 10
controls.RenderPointsAsSpheres = 1
ColorBy(controls, ("POINTS", "Junction"))
view.CameraPosition = [0, -40, 9]
view.CameraFocalPoint = [0, 0, 9]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
SaveScreenshot(os.path.join(out, "vessel-model.png"), view, ImageResolution=[1000, 800])

print("Idealized bifurcation: %d surface points, %d control points"
      % (vessel.GetDataInformation(0).GetNumberOfPoints(), model.GetDataInformation(2).GetNumberOfPoints()))
