"""A design sweep: morphed variants of an idealized Y bifurcation (stenosis severity x stenosis
location x aneurysm size), each with its 0D blood-flow result, spread over MPI ranks.

    mpiexec -np 2 pvbatch --no-mpi Examples/design_sweep.py [--severities K] [--output FOLDER]

(with the plugin on PV_PLUGIN_PATH; plain `pvbatch Examples/design_sweep.py` runs every variant
on one process). Each rank is a serial ParaView that takes variants rank, rank + size, ...;
ranks and the summary come from mpi4py (python3-mpi4py), so pvbatch itself skips MPI
(--no-mpi): each variant's pipeline is whole on its rank, not split across ranks. Writes
FOLDER/variant_NNN/ (surface.vtp, centerlines.vtp with the 0D pressures, model.json in
svZeroDSolver's format, flow-pressure.csv) and FOLDER/summary.csv, and prints the throughput.
"""
import argparse
import csv
import os
import time

from paraview.simple import (Aneurysm, Delete, IdealizedVessel, OutputPort, SaveData, Stenosis, ZeroDSimulation)
from paraview import servermanager as sm

try:
    from mpi4py import MPI
    comm = MPI.COMM_WORLD
except ImportError:
    comm = None
rank, size = (comm.Get_rank(), comm.Get_size()) if comm else (0, 1)

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--severities", type=int, default=3, help="stenosis severities from 20 to 70 %% area")
parser.add_argument("--output", default=os.path.abspath("design-sweep"))
args = parser.parse_args()

# The grid: severity (percent area) x location along the trunk x aneurysm radius (0: none), on
# a trunk of radius 0.2 cm (a coronary artery's, cgs units) carrying 1 mL/s.
radius, trunk, daughters = 0.2, 1.6, 1.2
severities = [20.0 + 50.0 * k / max(1, args.severities - 1) for k in range(args.severities)]
locations = [0.35 * trunk, 0.65 * trunk]
aneurysm_radii = [0.0, 1.5 * radius]
variants = [(s, z, r) for s in severities for z in locations for r in aneurysm_radii]

vessel = IdealizedVessel(Shape=2, Radius=radius, Length=trunk, DaughterLength=daughters, BifurcationAngle=60.0,
                         Resolution=32)


def mean_column(table, name):
    column = table.GetColumnByName(name)
    return sum(column.GetValue(i) for i in range(column.GetNumberOfTuples())) / column.GetNumberOfTuples()


def run(number, severity, location, aneurysm_radius):
    folder = os.path.join(args.output, "variant_%03d" % number)
    os.makedirs(folder, exist_ok=True)
    made = [Stenosis(Input=OutputPort(vessel, 0), Centerlines=OutputPort(vessel, 1), Center=[0, 0, location],
                     AreaReduction=severity, Width=0.5 * radius)]
    if aneurysm_radius > 0.0:
        # A saccular bulge on the side of the trunk, downstream of the stenosis.
        made.append(Aneurysm(Input=OutputPort(made[-1], 0), Centerlines=OutputPort(made[-1], 1),
                             Center=[radius, 0, location + 1.5 * radius], Radius=aneurysm_radius,
                             Height=0.5 * aneurysm_radius,
                             SnapToCenterline=0))
    zerod = ZeroDSimulation(Input=OutputPort(made[-1], 1), Inflow=1.0, TotalResistance=10000.0,
                            ModelFileName=os.path.join(folder, "model.json"))
    SaveData(os.path.join(folder, "surface.vtp"), proxy=OutputPort(made[-1], 0))
    SaveData(os.path.join(folder, "centerlines.vtp"), proxy=OutputPort(zerod, 1))
    SaveData(os.path.join(folder, "flow-pressure.csv"), proxy=OutputPort(zerod, 0))
    table = sm.Fetch(zerod)
    columns = [table.GetColumnName(i) for i in range(table.GetNumberOfColumns())]
    outlets = sorted(c[len("Flow "):] for c in columns if c.startswith("Flow OUTLET"))
    inlet = mean_column(table, "Pressure (mmHg) INFLOW")
    row = {"variant": number, "stenosis_area_reduction_percent": round(severity, 6), "stenosis_z": round(location, 6),
           "aneurysm_radius": round(aneurysm_radius, 6), "inlet_pressure_mmHg": inlet}
    for k, outlet in enumerate(outlets):
        row["outlet%d_flow" % k] = mean_column(table, "Flow " + outlet)
        row["outlet%d_pressure_drop_mmHg" % k] = inlet - mean_column(table, "Pressure (mmHg) " + outlet)
    for proxy in [zerod] + made[::-1]:
        Delete(proxy)
    return row


def wait_for_every_rank():
    """A barrier that sleeps instead of spinning (MPI's busy wait takes a core from the others)."""
    if comm:
        request = comm.Ibarrier()
        while not request.Test():
            time.sleep(0.01)


wait_for_every_rank()
start = time.perf_counter()
mine = [run(n, *variants[n]) for n in range(rank, len(variants), size)]
wait_for_every_rank()
rows = comm.gather(mine, root=0) if comm else [mine]
elapsed = time.perf_counter() - start
if rank == 0:
    rows = sorted((r for part in rows for r in part), key=lambda r: r["variant"])
    with open(os.path.join(args.output, "summary.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    print("%d variants on %d rank(s) in %.1f s: %.1f variants per minute; summary in %s"
          % (len(rows), size, elapsed, 60.0 * len(rows) / elapsed, os.path.join(args.output, "summary.csv")))
