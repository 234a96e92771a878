"""Interactive Tortuosity from pvpython: the median time of one update after a small change of the
drag target, on a straight tube of about 1M vertices, against WarpByVector moving the same surface
by a precomputed displacement in the same run. A bench, not a test.

    PV_PLUGIN_PATH=build/lib/paraview-5.11/plugins/VesselMorph \\
        pvpython Testing/Benchmark/TortuosityDragBench.py [updates] [vertices]
"""
import math
import statistics
import sys
import time

from paraview import servermanager as sm
from paraview.simple import IdealizedVessel, OutputPort, PVTrivialProducer, Tortuosity, WarpByVector
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPolyData

updates = int(sys.argv[1]) if len(sys.argv) > 1 else 50
vertices = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0e6
if not hasattr(sys.modules["paraview.simple"], "IdealizedVessel"):
    sys.exit("the VesselMorph plugin is not loaded (set PV_PLUGIN_PATH)")

# A straight tube of radius 1 and length 20 has about m^2 * 20 / (2 pi) vertices.
m = int(round(math.sqrt(vertices * 2.0 * math.pi / 20.0)))
vessel = IdealizedVessel(Shape=0, Radius=1.0, Length=20.0, Resolution=m)
vessel.UpdatePipeline()
n = vessel.GetDataInformation().GetNumberOfPoints()
drag = Tortuosity(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), HandlePosition=[0, 0, 10],
                  TargetPosition=[2.0, 0, 10])
start = time.perf_counter()
drag.UpdatePipeline()
first = time.perf_counter() - start


def timed(update):
    start = time.perf_counter()
    update()
    return time.perf_counter() - start


def drag_step(k):
    # One small change of the drag, as a mouse move: 0.01 radius along a slow circle.
    angle = 0.01 * k
    drag.TargetPosition = [2.0 * math.cos(angle), 2.0 * math.sin(angle), 10]
    drag.UpdatePipeline()


# The baseline: the drag's displacement, precomputed, applied by WarpByVector.
surface, dragged = sm.Fetch(vessel), sm.Fetch(drag)
moved = vtk_to_numpy(dragged.GetPoints().GetData()) - vtk_to_numpy(surface.GetPoints().GetData())
displacement = numpy_to_vtk(moved, deep=True)
displacement.SetName("Displacement")
displaced = vtkPolyData()
displaced.ShallowCopy(surface)
displaced.GetPointData().AddArray(displacement)
producer = PVTrivialProducer()
producer.GetClientSideObject().SetOutput(displaced)
warp = WarpByVector(Input=producer, Vectors=["POINTS", "Displacement"])
warp.UpdatePipeline()


def warp_step(k):
    warp.ScaleFactor = 1.0 + 1e-6 * k
    warp.UpdatePipeline()


times, base = [], []
for k in range(1, updates + 1):
    times.append(timed(lambda: drag_step(k)))
    base.append(timed(lambda: warp_step(k)))
median, median_base = statistics.median(times), statistics.median(base)
print("Tortuosity from pvpython, %d vertices, NumberOfSteps %d, first run %.2f s" % (n, drag.NumberOfSteps, first))
print("median of %d small drag changes: %.1f ms (WarpByVector baseline %.1f ms, %.1fx)"
      % (updates, 1e3 * median, 1e3 * median_base, median / median_base))
