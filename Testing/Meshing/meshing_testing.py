"""Helpers of the meshing tests: surfaces as numpy arrays, hand-made inputs, captured VTK errors."""
import numpy as np
from paraview import servermanager as sm
from paraview.simple import PVTrivialProducer
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkPoints, vtkStringOutputWindow
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData


def field(data, name):
    """The single value of a field-data array of a fetched data object."""
    array = data.GetFieldData().GetArray(name)
    if array is None:
        raise KeyError("no field data array " + name)
    return array.GetTuple1(0)


def polydata(points, triangles, cell_arrays=None):
    """A vtkPolyData of triangles from numpy arrays."""
    poly = vtkPolyData()
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=float), deep=True))
    poly.SetPoints(pts)
    tris = np.ascontiguousarray(triangles, dtype=np.int64)
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(np.arange(0, 3 * len(tris) + 1, 3, dtype=np.int64), deep=True),
                  numpy_to_vtkIdTypeArray(tris.ravel(), deep=True))
    poly.SetPolys(cells)
    for name, values in (cell_arrays or {}).items():
        array = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
        array.SetName(name)
        poly.GetCellData().AddArray(array)
    return poly


def source(data):
    """A pipeline source producing the given data object (built-in session)."""
    producer = PVTrivialProducer()
    producer.GetClientSideObject().SetOutput(data)
    return producer


def tetrahedra(grid):
    """The (n, 4) connectivity of an all-tetrahedron vtkUnstructuredGrid."""
    cells = grid.VTKObject.GetCells() if hasattr(grid, "VTKObject") else grid.GetCells()
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    if not np.all(np.diff(offsets) == 4):
        raise ValueError("mesh has cells that are not tetrahedra")
    return vtk_to_numpy(cells.GetConnectivityArray()).reshape(-1, 4)


def tet_volumes(points, tets):
    a, b, c, d = (points[tets[:, k]] for k in range(4))
    return np.einsum("ij,ij->i", np.cross(b - a, c - a), d - a) / 6.0


def boundary_faces(tets):
    """Faces used by one tetrahedron, as sorted (n, 3) rows, and the tetrahedron of each."""
    faces = np.concatenate([tets[:, [0, 1, 2]], tets[:, [0, 1, 3]], tets[:, [0, 2, 3]], tets[:, [1, 2, 3]]])
    owner = np.tile(np.arange(len(tets)), 4)
    faces = np.sort(faces, axis=1)
    _, index, counts = np.unique(faces, axis=0, return_index=True, return_counts=True)
    keep = index[counts == 1]
    return faces[keep], owner[keep]


class CapturedErrors:
    """Collects VTK error and warning text while active (the filters report failures there)."""

    def __enter__(self):
        self.window = vtkStringOutputWindow()
        self.previous = vtkOutputWindow.GetInstance()
        vtkOutputWindow.SetInstance(self.window)
        return self

    def __exit__(self, *exc):
        vtkOutputWindow.SetInstance(self.previous)
        self.text = self.window.GetOutput()
        return False


def fetch(proxy, port=0):
    return dsa.WrapDataObject(sm.Fetch(proxy, idx=port))
