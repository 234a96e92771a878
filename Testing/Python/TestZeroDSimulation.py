"""0D simulation from (morphed) centerlines: Poiseuille pressure, stenosis drop, Murray split."""
import math

import numpy as np

import vesselmorph_testing as vt
from paraview.simple import IdealizedVessel, OutputPort, Stenosis, ZeroDSimulation

vt.require_plugin()

vessel = IdealizedVessel(Shape=0, Radius=0.5, Length=10.0, Resolution=48)
zerod = ZeroDSimulation(Input=OutputPort(vessel, 1), Inflow=5.0, TotalResistance=1000.0)
table = vt.fetch(zerod, 0)
names = [table.VTKObject.GetColumnName(i) for i in range(table.VTKObject.GetNumberOfColumns())]
vt.check("Pressure (mmHg) INFLOW" in names and "Flow INFLOW" in names, "table columns %s" % names)
inlet = table.VTKObject.GetColumnByName("Pressure INFLOW").GetValue(0)
R = 8 * 0.04 * 10.0 / (math.pi * 0.5 ** 4)
vt.check_close(inlet, (R + 1000.0) * 5.0, 1e-6 * (R + 1000.0) * 5.0, "Poiseuille: inlet pressure (R + R_out) Q")
line = vt.fetch(zerod, 1)
pressure = np.asarray(line.PointData["Pressure"])
z = np.asarray(line.Points)[:, 2]
order = np.argsort(z)
vt.check(np.all(np.diff(pressure[order]) <= 1e-9), "pressure falls along the vessel")
vt.check_close(pressure[order][0] - pressure[order][-1], R * 5.0, 1e-3 * R * 5.0, "Poiseuille drop along the centerline")

# A stenosis made by the Stenosis tool shows up as a larger drop, growing with its severity.
drops = []
for p in (0, 50, 75):
    s = Stenosis(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), Center=[0, 0, 5],
                 AreaReduction=max(p, 1e-6), Width=0.4)
    t = vt.fetch(ZeroDSimulation(Input=OutputPort(s, 1), Inflow=5.0, TotalResistance=1000.0), 0).VTKObject
    outlet = [t.GetColumnName(i) for i in range(t.GetNumberOfColumns()) if t.GetColumnName(i).startswith("Pressure OUTLET")][0]
    drops.append(t.GetColumnByName("Pressure INFLOW").GetValue(0) - t.GetColumnByName(outlet).GetValue(0))
vt.check(drops[0] < drops[1] < drops[2], "pressure drop grows with the stenosis: %s" % np.round(drops, 1))
# With the stenosis coefficient, the 75 % drop exceeds the Poiseuille-only estimate by the S Q^2 term.
vt.check(drops[2] > 2.0 * drops[0], "a 75 %% stenosis more than doubles the drop (%.1f vs %.1f)" % (drops[2], drops[0]))

# Pulsatile with RCR outlets: the minimum and maximum pressures bracket the mean everywhere.
pulsatile = vt.fetch(ZeroDSimulation(Input=OutputPort(vessel, 1), Pulsatile=1, Inflow=5.0, TotalResistance=1000.0,
                                     TotalCompliance=1e-3), 1)
pmin, pmean, pmax = (np.asarray(pulsatile.PointData[a]) for a in ("PressureMin", "Pressure", "PressureMax"))
vt.check(np.all(pmin < pmean) and np.all(pmean < pmax), "pulsatile: min < mean < max pressure at every point")
qmin, qmax = np.asarray(pulsatile.PointData["FlowMin"]), np.asarray(pulsatile.PointData["FlowMax"])
vt.check(qmax.max() > 2 * 5.0 and qmin.min() < 5.0, "pulsatile: the flow swings around its mean of 5")

# The built model saved as svZeroDSolver JSON runs in the command-line solver to the same pressure.
import json  # noqa: E402
import os  # noqa: E402
import subprocess  # noqa: E402
saved = os.path.join(vt.output_dir(), "tube-0d.json")
if os.path.exists(saved):
    os.remove(saved)
vt.fetch(ZeroDSimulation(Input=OutputPort(vessel, 1), Inflow=5.0, TotalResistance=1000.0, ModelFileName=saved), 0)
with open(saved) as f:
    model = json.load(f)
vt.check(len(model["vessels"]) == 1 and model["vessels"][0]["zero_d_element_type"] == "BloodVessel",
         "saved JSON has the vessel")
solver = os.environ.get("VESSELMORPH_ZEROD", "")
if solver:
    csv = os.path.join(vt.output_dir(), "tube-0d.csv")
    subprocess.run([solver, saved, csv], check=True)
    with open(csv) as f:
        header = f.readline().strip().split(",")
        row = f.readline().strip().split(",")
    vt.check_close(float(row[header.index("pressure_in")]), (R + 1000.0) * 5.0, 1e-6 * (R + 1000.0) * 5.0,
                   "vesselmorph-zerod on the saved model: inlet pressure")

# A save that fails (here a folder in the way of the temporary name: the tests run as root, so an
# unwritable folder cannot be made) is an error, and the previous model file stays whole.
with open(saved) as f:
    good = f.read()
os.mkdir(saved + ".partial")
failing = ZeroDSimulation(Input=OutputPort(vessel, 1), Inflow=7.0, TotalResistance=1000.0, ModelFileName=saved)
failing.UpdatePipeline()
os.rmdir(saved + ".partial")
with open(saved) as f:
    vt.check(f.read() == good, "failed 0D save: the previous model file is intact")
vt.check(failing.GetDataInformation().GetNumberOfRows() == 0, "failed 0D save: the request fails")
if solver:
    with open(csv) as f:
        good_csv = f.read()
    os.mkdir(csv + ".partial")
    run = subprocess.run([solver, saved, csv], capture_output=True, text=True)
    os.rmdir(csv + ".partial")
    with open(csv) as f:
        vt.check(run.returncode == 1 and "cannot write" in run.stderr and f.read() == good_csv,
                 "vesselmorph-zerod failing to write: exit 1, message, previous CSV intact (%s)" % run.stderr.strip())

# ... and opens in ParaView through the plugin's reader, solved again.
from paraview.simple import OpenDataFile  # noqa: E402
reread = vt.fetch(OpenDataFile(saved)).VTKObject
vt.check_close(reread.GetColumnByName("pressure_in branch0_seg0").GetValue(0), (R + 1000.0) * 5.0,
               1e-6 * (R + 1000.0) * 5.0, "ZeroDModelReader: the saved model solves to the same inlet pressure")
broken = os.path.join(vt.output_dir(), "broken-0d.json")
with open(broken, "w") as f:
    f.write('{"vessels": [')
from paraview.simple import ZeroDModelReader  # noqa: E402
bad = ZeroDModelReader(FileName=broken)
bad.UpdatePipeline()
vt.check(bad.GetDataInformation().GetNumberOfRows() == 0, "a malformed JSON file fails the request")

# A symmetric Y: Murray's law sends half the flow down each daughter.
y = IdealizedVessel(Shape=2, Radius=0.5, Length=5.0, DaughterLength=4.0)
t = vt.fetch(ZeroDSimulation(Input=OutputPort(y, 1), Inflow=6.0), 0).VTKObject
flows = [t.GetColumnByName(t.GetColumnName(i)).GetValue(0) for i in range(t.GetNumberOfColumns())
         if t.GetColumnName(i).startswith("Flow OUTLET")]
# (The junction radii are measured on the meshed surface: the two halves differ by ~1e-4.)
vt.check(len(flows) == 2 and all(abs(f - 3.0) < 3e-3 for f in flows) and abs(sum(flows) - 6.0) < 1e-5,
         "bifurcation: outlet flows %s" % flows)
vt.finish()
