"""Under `mpiexec -np 2 pvbatch --mpi`: the tools on a surface split into two pieces (one per
process, read from a .pvtp) give the same points and centerline arrays as on the whole surface.
The centerlines come from one process (the source's piece 0); the tools gather them."""
import os

import numpy as np

import vesselmorph_testing as vt
from paraview import servermanager as sm
from paraview.simple import Aneurysm, IdealizedVessel, OutputPort, Stenosis, Tortuosity, XMLPartitionedPolydataReader
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.vtkCommonCore import vtkIdTypeArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from vtkmodules.util.numpy_support import numpy_to_vtk

vt.require_plugin()
processes = sm.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
if processes != 2:
    print("FAIL: run under mpiexec -np 2 pvbatch --mpi (%d processes)" % processes)
    raise SystemExit(1)  # (before any pipeline runs: the other process is not waiting yet)

vessel = IdealizedVessel(Shape=2, Radius=1.0, Length=6.0, DaughterLength=5.0, Resolution=24)
whole = vt.fetch(vessel, 0)
points = np.asarray(whole.Points)
tris = vt.triangles(whole)
faces = np.asarray(whole.CellData["ModelFaceID"])

# Two pieces: the triangles below and above the middle of the model (a cut across the trunk).
folder = os.path.join(vt.output_dir(), "ParallelMorphs")
os.makedirs(folder, exist_ok=True)
z = points[tris].mean(axis=1)[:, 2]
cut = 0.5 * (points[:, 2].min() + points[:, 2].max())
names = []
for k, keep in enumerate((z < cut, z >= cut)):
    ids = np.unique(tris[keep])
    local = np.full(len(points), -1)
    local[ids] = np.arange(len(ids))
    piece = vtkPolyData()
    piece_points = vtkPoints()
    piece_points.SetData(numpy_to_vtk(points[ids].copy(), deep=True))
    piece.SetPoints(piece_points)
    cells = vtkCellArray()
    offsets = numpy_to_vtk(np.arange(0, 3 * keep.sum() + 1, 3, dtype=np.int64), deep=True, array_type=12)
    connectivity = numpy_to_vtk(local[tris[keep]].ravel().astype(np.int64), deep=True, array_type=12)
    cells.SetData(offsets, connectivity)
    piece.SetPolys(cells)
    serial_id = numpy_to_vtk(ids.astype(np.int64), deep=True, array_type=12)
    serial_id.SetName("SerialPointId")
    piece.GetPointData().AddArray(serial_id)
    face = numpy_to_vtk(faces[keep].astype(np.int32), deep=True)
    face.SetName("ModelFaceID")
    piece.GetCellData().AddArray(face)
    names.append("piece_%d.vtp" % k)
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(piece)
    writer.SetDataModeToBinary()  # inline: no appended section (see README on Debian's expat)
    writer.SetFileName(os.path.join(folder, names[-1]))
    writer.Write()
pvtp = os.path.join(folder, "surface.pvtp")
with open(pvtp, "w") as f:
    f.write('<?xml version="1.0"?>\n<VTKFile type="PPolyData" version="1.0" byte_order="LittleEndian" '
            'header_type="UInt64">\n<PPolyData GhostLevel="0">\n'
            '<PPointData><PDataArray type="Int64" Name="SerialPointId"/></PPointData>\n'
            '<PCellData><PDataArray type="Int32" Name="ModelFaceID"/></PCellData>\n'
            '<PPoints><PDataArray type="Float64" NumberOfComponents="3"/></PPoints>\n'
            + "".join('<Piece Source="%s"/>\n' % n for n in names) + '</PPolyData>\n</VTKFile>\n')
pieces = XMLPartitionedPolydataReader(FileName=[pvtp])
pieces.UpdatePipeline()
vt.check(pieces.GetDataInformation().GetNumberOfPoints() > len(points),
         "the surface is split: %d points in the pieces (shared ones twice), %d in the whole"
         % (pieces.GetDataInformation().GetNumberOfPoints(), len(points)))

scale = np.ptp(points, axis=0).max()


def compare(label, serial, parallel):
    s = vt.fetch(serial, 0)
    p = vt.fetch(parallel, 0)
    ids = np.asarray(p.PointData["SerialPointId"])
    moved = np.abs(np.asarray(s.Points) - points).max()
    difference = np.abs(np.asarray(p.Points) - np.asarray(s.Points)[ids]).max()
    vt.check(moved > 1e-2 * scale and len(ids) > len(points) and difference <= 1e-9 * scale,
             "%s: every point of the pieces where the whole surface puts it (max difference %.1e of %.3g moved)"
             % (label, difference, moved))
    sl, pl = vt.fetch(serial, 1), vt.fetch(parallel, 1)
    vt.check(pl.GetNumberOfPoints() == sl.GetNumberOfPoints(), "%s: the centerlines once (%d points)"
             % (label, pl.GetNumberOfPoints()))
    for name in ("MaximumInscribedSphereRadius", "CenterlineSectionArea"):
        a, b = np.asarray(sl.PointData[name]), np.asarray(pl.PointData[name])
        vt.check(a.shape == b.shape and np.abs(a - b).max() <= 1e-9 * np.abs(a).max(),
                 "%s: %s as on the whole surface (max difference %.1e)" % (label, name, np.abs(a - b).max()))
    vt.check(np.abs(np.asarray(pl.Points) - np.asarray(sl.Points)).max() <= 1e-9 * scale,
             "%s: centerline points as on the whole surface" % label)


def tools(surface, centerlines):
    # The stenosis and the aneurysm sit on the cut between the pieces.
    s = Stenosis(Input=surface, Centerlines=centerlines, Center=[0, 0, cut], AreaReduction=60, Width=0.6)
    a = Aneurysm(Input=OutputPort(s, 0), Centerlines=OutputPort(s, 1), Center=[0.9, 0, cut + 0.3], Radius=1.5,
                 Height=0.4, SnapToCenterline=0)
    t = Tortuosity(Input=OutputPort(a, 0), Centerlines=OutputPort(a, 1), HandlePosition=[0, 0, 3],
                   TargetPosition=[0.8, 0.3, 3])
    return s, a, t


serial = tools(OutputPort(vessel, 0), OutputPort(vessel, 1))
parallel = tools(pieces, OutputPort(vessel, 1))
for label, s, p in zip(("Stenosis", "Aneurysm on it", "Tortuosity on that"), serial, parallel):
    compare(label, s, p)
vt.finish(exit_on_success=False)
