"""Applying and deleting every VesselMorph tool again and again leaks nothing: the proxy manager's
proxies return to their count before, and the resident memory of the (built-in session) process,
which holds the VTK objects, stays flat after a warm-up. Debian's VTK is not built with
VTK_DEBUG_LEAKS, so vtkDebugLeaks cannot count the objects."""
import os
import shutil

import vesselmorph_testing as vt
from paraview import servermanager as sm
from paraview.simple import (Aneurysm, Delete, IdealizedVessel, OpenDataFile, OutputPort, SaveData, Stenosis,
                             Tortuosity, VesselModel, VesselQuality, VolumeMesh, ZeroDModelReader, ZeroDSimulation)

vt.require_plugin()

folder = os.path.join(vt.output_dir(), "RepeatedApplyDelete")
shutil.rmtree(folder, ignore_errors=True)
os.makedirs(folder)
model_file = os.path.join(folder, "model.json")
surface_file = os.path.join(folder, "surface.vtp")


def resident_kib():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return -1


def registered_proxies():
    iterator = sm.vtkSMProxyIterator()
    iterator.SetSessionProxyManager(sm.ProxyManager().SMProxyManager)
    iterator.SetModeToAll()
    count = 0
    iterator.Begin()
    while not iterator.IsAtEnd():
        count += 1
        iterator.Next()
    return count


def apply_every_tool(round_number):
    """Creates, updates and deletes each tool once; the parameters change from round to round."""
    proxies = []

    def apply(proxy):
        proxy.UpdatePipeline()
        proxies.append(proxy)
        return proxy

    vessel = apply(IdealizedVessel(Shape=2, Radius=1.0, Length=6.0, DaughterLength=5.0, Resolution=12))
    centre = [0, 0, 2.0 + 0.01 * round_number]
    apply(VesselModel(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1)))
    stenosis = apply(Stenosis(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), Center=centre,
                              AreaReduction=40 + round_number % 20, Width=0.5))
    aneurysm = apply(Aneurysm(Input=OutputPort(stenosis, 0), Centerlines=OutputPort(stenosis, 1), Center=centre,
                              Radius=1.5, Height=0.3))
    tortuosity = apply(Tortuosity(Input=OutputPort(aneurysm, 0), Centerlines=OutputPort(aneurysm, 1),
                                  HandlePosition=[0, 0, 3], TargetPosition=[0.5, 0.1 * (round_number % 5), 3]))
    apply(ZeroDSimulation(Input=OutputPort(tortuosity, 1), Inflow=5.0, ModelFileName=model_file))
    apply(ZeroDModelReader(FileName=model_file))
    apply(VesselQuality(Input=OutputPort(tortuosity, 0)))
    mesh = apply(VolumeMesh(Input=OutputPort(vessel, 0), MaximumEdgeSize=0.8))
    SaveData(os.path.join(folder, "case.mesh-complete"), proxy=OutputPort(mesh, 0))
    SaveData(surface_file, proxy=OutputPort(tortuosity, 0))
    apply(OpenDataFile(surface_file))  # the plugin's reparse-safe XML reader
    for proxy in reversed(proxies):
        Delete(proxy)


baseline = registered_proxies()
warm_up, rounds = 5, 40
counts = []
for r in range(rounds):
    apply_every_tool(r)
    counts.append(registered_proxies())
    if r + 1 == warm_up:
        after_warm_up = resident_kib()
at_end = resident_kib()

vt.check(all(c == baseline for c in counts),
         "registered proxies back to %d after every round (%s)" % (baseline, sorted(set(counts))))
# 2 MiB over 35 rounds of 12 tools: one leaked output surface (~30 KiB) per tool and round fails.
vt.check(at_end - after_warm_up <= 2048, "resident memory flat: %d KiB after %d rounds, %d KiB after %d"
         % (after_warm_up, warm_up, at_end, rounds))
vt.finish()
