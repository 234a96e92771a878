"""With the plugin loaded, ParaView's own .vtp/.vtu readers read appended data on Debian's libexpat."""
import os

import numpy as np
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

import vesselmorph_testing as vt
from paraview.simple import (AppendDatasets, Delete, IdealizedVessel, OpenDataFile, OutputPort, SaveData)

vt.require_plugin()
out = vt.output_dir()

source = IdealizedVessel(Shape=2)
reference = vt.fetch(source, 0)
ref_points = np.asarray(reference.Points)
ref_faces = np.asarray(reference.CellData["ModelFaceID"])

for compressor in ("None", "ZLib", "LZ4"):
    vtp = os.path.join(out, "reparse_%s.vtp" % compressor)
    SaveData(vtp, proxy=OutputPort(source, 0), DataMode="Appended", EncodeAppendedData=0,
             CompressorType=compressor)
    reader = OpenDataFile(vtp)
    vt.check(reader.GetXMLName() == "XMLPolyDataReader", "ParaView's own .vtp reader proxy opens %s" % vtp)
    data = vt.fetch(reader)
    vt.check(data.GetNumberOfPoints() == len(ref_points) and data.GetNumberOfCells() == len(ref_faces),
             "%s: %d points, %d cells read back" % (compressor, data.GetNumberOfPoints(), data.GetNumberOfCells()))
    if data.GetNumberOfPoints() == len(ref_points):
        vt.check(np.array_equal(np.asarray(data.Points), ref_points), "%s: points identical" % compressor)
        vt.check(np.array_equal(np.asarray(data.CellData["ModelFaceID"]), ref_faces),
                 "%s: ModelFaceID identical" % compressor)
    Delete(reader)

# An unstructured grid (.vtu) with appended data.
grid = AppendDatasets(Input=OutputPort(source, 0))
vtu = os.path.join(out, "reparse.vtu")
SaveData(vtu, proxy=grid, DataMode="Appended", CompressorType="ZLib")
data = vt.fetch(OpenDataFile(vtu))
vt.check(data.GetClassName() == "vtkUnstructuredGrid" and data.GetNumberOfPoints() == len(ref_points),
         ".vtu with appended data read back (%s, %d points)" % (data.GetClassName(), data.GetNumberOfPoints()))

# VTK's plain reader, for the record: on Debian bookworm's libexpat it reads nothing.
plain = vtkXMLPolyDataReader()
plain.SetFileName(os.path.join(out, "reparse_ZLib.vtp"))
plain.GlobalWarningDisplayOff()  # its parse errors are expected here
plain.Update()
plain.GlobalWarningDisplayOn()
print("note: VTK's unpatched reader read %d points (0 where libexpat defers reparsing)"
      % plain.GetOutput().GetNumberOfPoints())

# A real SimVascular model (appended, raw-encoded): counts from its SOURCES.md entry.
model = os.environ.get("VESSELMORPH_SHARED_DATA", "")
path = os.path.join(model, "models/sv_demo_aortoiliac/model_surface.vtp")
if os.path.exists(path):
    data = vt.fetch(OpenDataFile(path))
    vt.check(data.GetNumberOfPoints() == 9294 and data.GetNumberOfCells() == 18584,
             "SimVascular demo surface: %d points, %d cells" % (data.GetNumberOfPoints(), data.GetNumberOfCells()))
    faces = sorted(set(np.asarray(data.CellData["ModelFaceID"]).tolist()))
    vt.check(faces == [1, 2, 3, 4, 5], "SimVascular demo surface: ModelFaceID %s" % faces)
else:
    print("note: shared data absent, real-model read skipped")

vt.finish()
