"""Rendered images of a stenosis and of a fusiform plus a saccular aneurysm, compared with baselines."""
import os

import vesselmorph_testing as vt
from paraview.simple import (Aneurysm, CreateView, Delete, IdealizedVessel, OutputPort, SaveScreenshot,
                             Show, Stenosis, Tube)

vt.require_plugin()


def render(surface_port, centerline_port, name):
    view = CreateView("RenderView")
    view.ViewSize = [800, 500]
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    view.UseColorPaletteForBackground = 0
    display = Show(surface_port, view)
    display.DiffuseColor = [0.85, 0.35, 0.3]
    display.Opacity = 0.6
    tube = Show(Tube(Input=centerline_port, Radius=0.05), view)
    tube.DiffuseColor = [0.1, 0.1, 0.1]
    view.CameraPosition = [0, -40, 10]
    view.CameraFocalPoint = [0, 0, 10]
    view.CameraViewUp = [1, 0, 0]
    view.ResetCamera()
    png = os.path.join(vt.output_dir(), name)
    SaveScreenshot(png, view, ImageResolution=[800, 500])
    vt.compare_image(png, name)
    Delete(view)


straight = IdealizedVessel(Shape=0, Radius=1.0, Length=20.0, Resolution=48)
stenosis = Stenosis(Input=OutputPort(straight, 0), Centerlines=OutputPort(straight, 1), Center=[0, 0, 10],
                    AreaReduction=70, Width=1.5)
render(OutputPort(stenosis, 0), OutputPort(stenosis, 1), "Stenosis70.png")

y = IdealizedVessel(Shape=2, Radius=1.0, Length=8.0, DaughterLength=8.0, BifurcationAngle=60.0)
fusiform = Aneurysm(Input=OutputPort(y, 0), Centerlines=OutputPort(y, 1), Center=[0, 0, 4], Radius=3.0,
                    Height=1.0)
saccular = Aneurysm(Input=OutputPort(fusiform, 0), Centerlines=OutputPort(fusiform, 1),
                    Center=[3.3, 0, 13.0], SnapToCenterline=0, Radius=1.6, Exponent=1.5, Height=1.0)
render(OutputPort(saccular, 0), OutputPort(saccular, 1), "Aneurysms.png")
vt.finish()
