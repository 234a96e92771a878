"""Renders the idealized Y bifurcation with its centerline and control points; compares with a baseline."""
import os

import vesselmorph_testing as vt
from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, IdealizedVessel, OutputPort,
                             SaveScreenshot, Show, Tube, VesselModel)

vt.require_plugin()

source = IdealizedVessel(Shape=2, Radius=1.0, Length=8.0, DaughterLength=7.0)
model = VesselModel(Input=OutputPort(source, 0), Centerlines=OutputPort(source, 1))

view = CreateView("RenderView")
view.ViewSize = [800, 600]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
view.UseColorPaletteForBackground = 0
surface = Show(OutputPort(model, 0), view)
ColorBy(surface, ("POINTS", "BranchId"))
lut = GetColorTransferFunction("BranchId")
lut.ApplyPreset("Blue Orange (divergent)", True)
lut.RescaleTransferFunction(0, 2)
surface.Opacity = 0.45
tree = Show(Tube(Input=OutputPort(model, 1), Radius=0.06), view)
tree.AmbientColor = tree.DiffuseColor = [0.1, 0.1, 0.1]
controls = Show(OutputPort(model, 2), view)
controls.SetRepresentationType("Points")
controls.PointSize = 9
controls.RenderPointsAsSpheres = 1
ColorBy(controls, ("POINTS", "Junction"))
view.CameraPosition = [0, -40, 9]
view.CameraFocalPoint = [0, 0, 9]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()

png = os.path.join(vt.output_dir(), "IdealizedBifurcation.png")
SaveScreenshot(png, view, ImageResolution=[800, 600])
vt.check(os.path.getsize(png) > 10000, "screenshot written: %s" % png)
vt.compare_image(png, "IdealizedBifurcation.png")
vt.finish()
