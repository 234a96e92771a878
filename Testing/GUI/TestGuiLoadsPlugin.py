"""Runs inside the ParaView GUI (paraview --script): the plugin is loaded and its source renders."""
import os

from paraview.simple import GetActiveViewOrCreate, IdealizedVessel, Render, ResetCamera, SaveScreenshot, Show

report = []
try:
    vessel = IdealizedVessel(Shape=2)
    view = GetActiveViewOrCreate("RenderView")
    Show(vessel, view)
    ResetCamera(view)
    Render(view)
    points = vessel.GetDataInformation().GetNumberOfPoints()
    report.append("PASS" if points > 1000 else "FAIL: IdealizedVessel has %d points" % points)
    SaveScreenshot(os.path.join(os.environ["VESSELMORPH_TEST_OUTPUT"], "GuiIdealizedVessel.png"), view)
except Exception as error:  # any failure must reach the marker file, not just the GUI's console
    report.append("FAIL: %s" % error)
with open(os.environ["VESSELMORPH_GUI_RESULT"], "w") as result:
    result.write("\n".join(report) + "\n")
