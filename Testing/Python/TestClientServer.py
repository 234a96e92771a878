"""Every tool on data that lives on a pvserver started on localhost, fetched back to the client."""
import os
import socket
import subprocess
import sys
import tempfile
import time

import numpy as np

import vesselmorph_testing as vt
from paraview.simple import (Aneurysm, Connect, Disconnect, IdealizedVessel, OutputPort, Stenosis, Tortuosity,
                             VesselModel)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


port = free_port()
pvserver = os.path.join(os.path.dirname(sys.executable), "pvserver")
if not os.path.exists(pvserver):
    pvserver = "pvserver"
# The server's output goes to a file: an unread pipe would block it once full.
log = tempfile.TemporaryFile()
server = subprocess.Popen([pvserver, "--server-port=%d" % port, "--force-offscreen-rendering"],
                          stdout=log, stderr=subprocess.STDOUT, env=os.environ.copy())
try:
    # Connect once the server says it listens (Connect itself waits up to its timeout).
    def server_output():
        log.seek(0)
        return log.read().decode(errors="replace")

    for attempt in range(240):
        if server.poll() is not None or "Accepting connection" in server_output():
            break
        time.sleep(0.25)
    connection = Connect("localhost", port, timeout=60) if server.poll() is None else None
    if connection is None:
        print(server_output())
    vt.check(connection is not None, "connected to pvserver on port %d" % port)
    vt.require_plugin()

    vessel = IdealizedVessel(Shape=0, Radius=1.0, Length=20.0, Resolution=48)
    before = vt.fetch(vessel, 0)
    area_before = vt.section_area(before, (0, 0, 10), (0, 0, 1))

    stenosis = Stenosis(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), Center=[0, 0, 10],
                        AreaReduction=50, Width=1.5)
    ratio = vt.section_area(vt.fetch(stenosis, 0), (0, 0, 10), (0, 0, 1)) / area_before
    vt.check_close(ratio, 0.5, 0.01, "server-side Stenosis: area ratio")

    aneurysm = Aneurysm(Input=OutputPort(stenosis, 0), Centerlines=OutputPort(stenosis, 1), Center=[0, 0, 4],
                        Radius=2.5, Height=0.7)
    moved = np.linalg.norm(np.asarray(vt.fetch(aneurysm, 0).Points) - np.asarray(vt.fetch(stenosis, 0).Points), axis=1)
    vt.check_close(moved.max(), 0.7, 1e-9, "server-side Aneurysm: peak displacement")

    bend = Tortuosity(Input=OutputPort(aneurysm, 0), Centerlines=OutputPort(aneurysm, 1), HandlePosition=[0, 0, 14],
                      TargetPosition=[2, 0, 14])
    cl = np.asarray(vt.fetch(bend, 1).Points)
    a, b = cl[:-1], cl[1:]
    t = np.clip(np.einsum("ij,ij->i", [2, 0, 14] - a, b - a) / np.einsum("ij,ij->i", b - a, b - a), 0, 1)
    gap = np.linalg.norm(a + t[:, None] * (b - a) - [2, 0, 14], axis=1).min()
    vt.check(gap < 0.01, "server-side Tortuosity: the centerline passes through the target (%.2e)" % gap)

    model = VesselModel(Input=OutputPort(bend, 0), Centerlines=OutputPort(bend, 1))
    controls = vt.fetch(model, 2)
    vt.check(int(controls.FieldData["NumberOfBranches"][0]) == 1, "server-side VesselModel: one branch")
    Disconnect()
finally:
    server.terminate()
    try:
        server.wait(timeout=20)
    except subprocess.TimeoutExpired:
        server.kill()

vt.finish()
