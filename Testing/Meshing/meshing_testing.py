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


def cell_array(data, name):
    """A cell array of a (wrapped) data set, or None (dsa's CellData[name] is never None)."""
    vtk_object = data.VTKObject if hasattr(data, "VTKObject") else data
    return vtk_object.GetCellData().GetArray(name)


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


def read_xml(path):
    """A .vtu/.vtp read with VTK's own XML readers (not the plugin's: the files must not need them)."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLUnstructuredGridReader
    reader = vtkXMLUnstructuredGridReader() if path.endswith(".vtu") else vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return dsa.WrapDataObject(reader.GetOutput())


def check_mesh_complete(folder, expected_faces, check, label):
    """Reads a mesh-complete folder back and checks what SimVascular relies on.

    expected_faces: {face name: (ModelFaceID, is_wall)}. Returns (volume mesh, exterior).
    """
    import os
    names = sorted(f[:-4] for f in os.listdir(os.path.join(folder, "mesh-surfaces")))
    check(names == sorted(expected_faces), "%s: mesh-surfaces %s" % (label, names))
    leftovers = [f for _, _, files in os.walk(folder) for f in files if f.endswith(".part")]
    check(not leftovers, "%s: no temporary files left (%s)" % (label, leftovers))
    mesh = read_xml(os.path.join(folder, "mesh-complete.mesh.vtu"))
    exterior = read_xml(os.path.join(folder, "mesh-complete.exterior.vtp"))
    walls = read_xml(os.path.join(folder, "walls_combined.vtp"))
    points = np.asarray(mesh.Points)
    tets = tetrahedra(mesh)
    check(len(tets) > 0 and tet_volumes(points, tets).min() > 0, "%s: %d tetrahedra read back, all positive" % (label, len(tets)))
    check(np.array_equal(np.asarray(mesh.PointData["GlobalNodeID"]), np.arange(1, len(points) + 1)) and
          np.array_equal(np.asarray(mesh.CellData["GlobalElementID"]), np.arange(1, len(tets) + 1)),
          "%s: volume GlobalNodeID and GlobalElementID are 1..N, 1..M" % label)

    def global_triangles(surface):
        # Connectivity in volume node numbers: comparable across files.
        nodes = np.asarray(surface.PointData["GlobalNodeID"])
        local = vtk_to_numpy(surface.VTKObject.GetPolys().GetConnectivityArray()).reshape(-1, 3)
        check(np.array_equal(points[nodes - 1], np.asarray(surface.Points)),
              "%s: GlobalNodeID of %d surface points names the volume point at the same place" % (label, len(nodes)))
        return nodes[local]

    ext = global_triangles(exterior)
    faces, owner = boundary_faces(tets)
    check(np.array_equal(np.unique(np.sort(ext, axis=1), axis=0), np.unique(np.sort(faces, axis=1), axis=0) + 1),
          "%s: the exterior is exactly the boundary of the tetrahedra (%d faces)" % (label, len(ext)))
    elements = np.asarray(exterior.CellData["GlobalElementID"]) - 1
    check(all(set(ext[f] - 1) <= set(tets[elements[f]]) for f in range(len(ext))),
          "%s: each exterior face's GlobalElementID is the tetrahedron it bounds" % label)
    directed = np.concatenate([ext[:, [0, 1]], ext[:, [1, 2]], ext[:, [2, 0]]])
    _, counts = np.unique(np.sort(directed, axis=1), axis=0, return_counts=True)
    check(np.all(counts == 2), "%s: exterior watertight (every edge in two faces)" % label)
    a, b, c = (points[ext[:, k] - 1] for k in range(3))
    enclosed = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0
    filled = tet_volumes(points, tets).sum()
    check(abs(enclosed - filled) <= 1e-9 * filled,
          "%s: exterior faces outward (encloses %.6g, tetrahedra %.6g)" % (label, enclosed, filled))
    face_ids = np.asarray(exterior.CellData["ModelFaceID"])
    total = 0
    for name, (face_id, is_wall) in expected_faces.items():
        part = read_xml(os.path.join(folder, "mesh-surfaces", name + ".vtp"))
        ids = np.asarray(part.CellData["ModelFaceID"])
        tris = global_triangles(part)
        check(len(ids) == np.sum(face_ids == face_id) and np.all(ids == face_id),
              "%s: %s.vtp holds the %d faces of ModelFaceID %d" % (label, name, len(ids), face_id))
        elements = cell_array(part, "GlobalElementID")
        check(elements is not None and np.array_equal(
            np.sort(vtk_to_numpy(elements)), np.sort(np.asarray(exterior.CellData["GlobalElementID"])[face_ids == face_id])),
            "%s: %s.vtp has the exterior's GlobalElementID of its faces" % (label, name))
        total += len(tris)
    check(total == len(ext), "%s: the face files partition the exterior (%d of %d)" % (label, total, len(ext)))
    wall_ids = [face_id for face_id, is_wall in expected_faces.values() if is_wall]
    wall_faces = global_triangles(walls)
    check(len(wall_faces) == np.sum(np.isin(face_ids, wall_ids)) and
          np.all(np.isin(np.asarray(walls.CellData["ModelFaceID"]), wall_ids)),
          "%s: walls_combined.vtp holds the %d wall faces" % (label, len(wall_faces)))
    return mesh, exterior
