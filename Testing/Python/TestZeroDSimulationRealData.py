"""0D model of SimVascular's aorto-iliac demo with its face names, rcrt.dat and resistance.dat."""
import json
import os

import numpy as np

import vesselmorph_testing as vt
from paraview.simple import OpenDataFile, ZeroDSimulation
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow

vt.require_plugin()
folder = os.path.dirname(vt.shared_data("models/sv_demo_aortoiliac/demo.mdl"))
path = {name: os.path.join(folder, name) for name in
        ("model_surface.vtp", "centerlines.vtp", "demo.mdl", "rcrt.dat", "resistance.dat", "inflow.flow")}
surface = OpenDataFile(path["model_surface.vtp"])
centerlines = OpenDataFile(path["centerlines.vtp"])


def read_outlet_files():
    """The outlets' values as the files give them: {face: {"Rp", "C", "Rd"} or {"R"}}."""
    outlets = {}
    with open(path["rcrt.dat"]) as f:
        lines = [line.strip() for line in f if line.strip()]
    k = 1
    while k < len(lines):
        rows = int(lines[k])
        outlets[lines[k + 1]] = {"Rp": float(lines[k + 2]), "C": float(lines[k + 3]), "Rd": float(lines[k + 4])}
        k += 5 + rows
    with open(path["resistance.dat"]) as f:
        for line in f:
            if line.strip():
                face, value = line.split()[:2]
                outlets[face] = {"R": float(value)}
    return outlets


expected = read_outlet_files()
saved = os.path.join(vt.output_dir(), "demo-0d.json")
if os.path.exists(saved):
    os.remove(saved)
zerod = ZeroDSimulation(Input=centerlines, Surface=surface, FaceNamesFile=path["demo.mdl"], OutletType="Files",
                        RCRFile=path["rcrt.dat"], ResistanceFile=path["resistance.dat"],
                        InflowFile=path["inflow.flow"], NumberOfCycles=6, ModelFileName=saved)
table = vt.fetch(zerod, 0).VTKObject
columns = [table.GetColumnName(i) for i in range(table.GetNumberOfColumns())]
vt.check("Flow cap_aorta" in columns, "the inlet is named after its cap face: %s" % columns)

# Every outlet of the saved model carries the file's values, named after its cap face.
with open(saved) as f:
    model = json.load(f)
bcs = {bc["bc_name"]: bc for bc in model["boundary_conditions"]}
vt.check(sorted(bcs) == sorted(list(expected) + ["cap_aorta"]), "boundary conditions %s" % sorted(bcs))
for face, values in expected.items():
    bc = bcs.get(face, {"bc_type": None, "bc_values": {}})
    vt.check(bc["bc_type"] == ("RCR" if "Rp" in values else "RESISTANCE"), "%s is %s" % (face, bc["bc_type"]))
    for key, value in values.items():
        vt.check_close(bc["bc_values"].get(key, float("nan")), value, 1e-12 * value, "%s %s from the file" % (face, key))
vt.check(bcs["cap_aorta"]["bc_type"] == "FLOW", "cap_aorta is the inflow")

# The flow splits so that both outlets see the junction pressure: Q (R_out + sum(R + S Q)) with
# R_out the file's Rp + Rd (or R) and the vessels from the junction to the outlet (saved model).
vessels = {v["vessel_id"]: v for v in model["vessels"]}
upstream = {}  # vessel id -> the vessel feeding it in series
for junction in model["junctions"]:
    if len(junction["inlet_vessels"]) == 1 and len(junction["outlet_vessels"]) == 1:
        upstream[junction["outlet_vessels"][0]] = junction["inlet_vessels"][0]
outlet_resistance = {face: sum(v.get(k, 0.0) for k in ("R", "Rp", "Rd")) for face, v in expected.items()}
path_r, path_s = {}, {}
for v in model["vessels"]:
    face = v.get("boundary_conditions", {}).get("outlet")
    if face in expected:
        path_r[face] = path_s[face] = 0.0
        vid = v["vessel_id"]
        while vid is not None:
            path_r[face] += vessels[vid]["zero_d_element_values"]["R_poiseuille"]
            path_s[face] += vessels[vid]["zero_d_element_values"]["stenosis_coefficient"]
            vid = upstream.get(vid)
faces = sorted(expected)
vt.check(len(faces) == 2 and sorted(path_r) == faces, "two outlets, each with its vessels: %s" % sorted(path_r))


def predicted_split(inflow):
    """The first outlet's flow that equalizes the junction pressure (bisection)."""
    drop = {f: (lambda q, f=f: q * (outlet_resistance[f] + path_r[f] + path_s[f] * abs(q))) for f in faces}
    low, high = 0.0, inflow
    for _ in range(200):
        q = 0.5 * (low + high)
        if drop[faces[0]](q) > drop[faces[1]](inflow - q):
            high = q
        else:
            low = q
    return low


def flows(table):
    rows = range(table.GetNumberOfRows())
    time = np.array([table.GetColumnByName("Time").GetValue(j) for j in rows])
    return {f: np.trapz([table.GetColumnByName("Flow " + f).GetValue(j) for j in rows], time) / (time[-1] - time[0])
            for f in faces}


inflow = np.loadtxt(path["inflow.flow"])
mean_inflow = np.trapz(inflow[:, 1], inflow[:, 0]) / (inflow[-1, 0] - inflow[0, 0])
steady = vt.fetch(ZeroDSimulation(Input=centerlines, Surface=surface, FaceNamesFile=path["demo.mdl"],
                                  OutletType="Files", RCRFile=path["rcrt.dat"], ResistanceFile=path["resistance.dat"],
                                  Inflow=mean_inflow), 0).VTKObject
steady_flow = flows(steady)
split = predicted_split(mean_inflow)
vt.check_close(steady_flow[faces[0]], split, 1e-6 * mean_inflow,
               "steady: %s's flow from the file's and the vessels' resistances" % faces[0])
file_only = (1.0 / outlet_resistance[faces[0]]) / sum(1.0 / outlet_resistance[f] for f in faces)
print("     %s's share: %.4f (1/(Rp+Rd) of the files alone: %.4f)" % (faces[0], split / mean_inflow, file_only))
# Pulsatile (inflow.flow): the cycle-mean split follows the steady one roughly (inertia, compliance
# and the stenosis terms' Q|Q| shift it a little).
mean = flows(table)
total = sum(mean.values())
vt.check_close(total, mean_inflow, 1e-3 * mean_inflow, "pulsatile: outlet flows add up to the mean inflow")
small = 1.0 - split / mean_inflow
vt.check_close(mean[faces[1]] / total, small, 0.15 * small, "pulsatile: %s's share of the mean flow" % faces[1])

# The iliac as a coronary outlet (steady: Ra + Ram + Rv in series), the aorta from resistance.dat.
saved_coronary = os.path.join(vt.output_dir(), "demo-0d-coronary.json")
coronary = vt.fetch(ZeroDSimulation(Input=centerlines, Surface=surface, FaceNamesFile=path["demo.mdl"],
                                    OutletType="Coronary", CoronaryOutlets="cap_right_iliac",
                                    ResistanceFile=path["resistance.dat"], CoronaryRa=300.0, CoronaryRam=500.0,
                                    CoronaryRv=200.0, Inflow=mean_inflow, ModelFileName=saved_coronary), 0).VTKObject
with open(saved_coronary) as f:
    coronary_bcs = {bc["bc_name"]: bc for bc in json.load(f)["boundary_conditions"]}
iliac = coronary_bcs["cap_right_iliac"]
vt.check(iliac["bc_type"] == "CORONARY" and [iliac["bc_values"][k] for k in ("Ra1", "Ra2", "Rv1")] == [300, 500, 200],
         "cap_right_iliac is coronary with the given values: %s" % iliac)
outlet_resistance["cap_right_iliac"] = 300.0 + 500.0 + 200.0
vt.check_close(flows(coronary)[faces[0]], predicted_split(mean_inflow), 1e-6 * mean_inflow,
               "coronary: %s's steady flow with Ra + Ram + Rv at the iliac" % faces[0])

# Without resistance.dat, cap_aorta_2 has no entry: a clear error and no output.
errors = vtkStringOutputWindow()
previous = vtkOutputWindow.GetInstance()
vtkOutputWindow.SetInstance(errors)
missing = ZeroDSimulation(Input=centerlines, Surface=surface, FaceNamesFile=path["demo.mdl"], OutletType="Files",
                          RCRFile=path["rcrt.dat"])
missing.UpdatePipeline()
vtkOutputWindow.SetInstance(previous)
vt.check(missing.GetDataInformation().GetNumberOfRows() == 0, "an outlet without an entry fails the request")
message = [line for line in errors.GetOutput().splitlines() if "cap faces" in line]
vt.check(len(message) == 1 and '"cap_aorta", "cap_aorta_2" have no outlet boundary condition' in message[0],
         "the error names the caps without an entry: %s" % message)
vt.finish()
