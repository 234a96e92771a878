"""Shared helpers of the VesselMorph pvpython tests: plugin loading, shared data, mesh checks."""
import os
import sys

import numpy as np
from paraview import servermanager as sm
from paraview.simple import *  # noqa: F401,F403  (tests use the simple API through this module)
from vtkmodules.numpy_interface import dataset_adapter as dsa
from vtkmodules.util.numpy_support import vtk_to_numpy

SKIP = 125  # CTest's SKIP_RETURN_CODE for these tests

_failures = []


def require_plugin():
    """The plugin is loaded from PV_PLUGIN_PATH at start-up; fail clearly if it is not."""
    if not hasattr(sys.modules["paraview.simple"], "IdealizedVessel"):
        print("FAIL: the VesselMorph plugin is not loaded (set PV_PLUGIN_PATH to its folder)")
        sys.exit(1)


def shared_data(relative):
    """Path of a file in ../shared/data, or exit with SKIP when the shared data is absent."""
    root = os.environ.get("VESSELMORPH_SHARED_DATA", "")
    path = os.path.join(root, relative)
    if not root or not os.path.exists(path):
        print("SKIP: shared data not found:", path)
        sys.exit(SKIP)
    return path


def output_dir():
    path = os.environ.get("VESSELMORPH_TEST_OUTPUT", os.path.abspath("Testing/Temporary"))
    os.makedirs(path, exist_ok=True)
    return path


def check(condition, message):
    """Records a failed assertion (the test goes on, and fails at the end)."""
    print(("ok   " if condition else "FAIL ") + message)
    if not condition:
        _failures.append(message)


def check_close(value, expected, tolerance, message):
    check(abs(value - expected) <= tolerance,
          "%s: %.6g vs %.6g (tolerance %.3g)" % (message, value, expected, tolerance))


def finish(exit_on_success=True):
    """Exits 1 when a check failed, else 0; under mpiexec pvbatch, pass exit_on_success=False:
    the script must end normally for the other processes to shut down."""
    # Views hold OpenGL contexts: release them before the interpreter tears down (under Xvfb a
    # late release fails with GLXBadContext and a non-zero exit).
    import paraview.simple as simple
    if sm.ActiveConnection is not None:
        for view in simple.GetViews():
            simple.Delete(view)
    if _failures:
        print("%d check(s) failed" % len(_failures))
        sys.exit(1)
    print("all checks passed")
    if exit_on_success:
        sys.exit(0)


def fetch(proxy, port=0):
    return dsa.WrapDataObject(sm.Fetch(proxy, idx=port))


def triangles(poly):
    """The (n, 3) array of a triangle-only vtkPolyData's polygons."""
    polys = poly.VTKObject.GetPolys() if hasattr(poly, "VTKObject") else poly.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray())
    if not np.all(np.diff(offsets) == 3):
        raise ValueError("surface has non-triangle polygons")
    return vtk_to_numpy(polys.GetConnectivityArray()).reshape(-1, 3)


def edge_report(tris):
    """(boundary edges, non-manifold edges, edges traversed twice in the same direction)."""
    directed = np.concatenate([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    undirected = np.sort(directed, axis=1)
    _, inverse, counts = np.unique(undirected, axis=0, return_inverse=True, return_counts=True)
    forward = (directed[:, 0] < directed[:, 1]).astype(int)
    forward_count = np.bincount(inverse.ravel(), weights=forward, minlength=len(counts))
    inconsistent = np.sum((counts == 2) & (forward_count != 1))
    return int(np.sum(counts == 1)), int(np.sum(counts > 2)), int(inconsistent)


def signed_volume(points, tris):
    a, b, c = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
    return float(np.sum(np.einsum("ij,ij->i", a, np.cross(b, c))) / 6.0)


def surface_area(points, tris):
    a, b, c = points[tris[:, 0]], points[tris[:, 1]], points[tris[:, 2]]
    return float(0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum())


def compare_image(png, baseline_name, threshold=0.005):
    """Compares a screenshot with Testing/Data/Baseline/<name>: mean per-pixel difference."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    baseline = os.path.join(os.environ.get("VESSELMORPH_BASELINES", ""), baseline_name)
    if not os.path.exists(baseline):
        check(False, "baseline image %s exists (candidate written to %s)" % (baseline, png))
        return

    def read(path):
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        image = reader.GetOutput()
        dims = image.GetDimensions()
        pixels = vtk_to_numpy(image.GetPointData().GetScalars()).astype(float)
        return dims, pixels

    dims, pixels = read(png)
    bdims, bpixels = read(baseline)
    check(dims == bdims, "image size %s matches the baseline %s" % (dims, bdims))
    if dims == bdims:
        difference = np.abs(pixels[:, :3] - bpixels[:, :3]).mean() / 255.0
        check(difference <= threshold,
              "image %s differs from its baseline by %.4f (threshold %.3f)" % (png, difference, threshold))


def section_area(poly, origin, normal):
    """Area of the cross-section of a surface by the plane (origin, normal): the loop nearest origin."""
    from vtkmodules.vtkCommonDataModel import vtkPlane
    from vtkmodules.vtkFiltersCore import vtkCutter, vtkStripper
    plane = vtkPlane()
    plane.SetOrigin(*origin)
    plane.SetNormal(*normal)
    cutter = vtkCutter()
    cutter.SetCutFunction(plane)
    cutter.SetInputData(poly.VTKObject if hasattr(poly, "VTKObject") else poly)
    stripper = vtkStripper()
    stripper.SetInputConnection(cutter.GetOutputPort())
    stripper.JoinContiguousSegmentsOn()
    stripper.Update()
    loops = stripper.GetOutput()
    points = vtk_to_numpy(loops.GetPoints().GetData())
    best, best_distance = 0.0, np.inf
    lines = loops.GetLines()
    lines.InitTraversal()
    from vtkmodules.vtkCommonCore import vtkIdList
    ids = vtkIdList()
    while lines.GetNextCell(ids):
        loop = points[[ids.GetId(k) for k in range(ids.GetNumberOfIds())]]
        centre = loop.mean(axis=0)
        distance = np.linalg.norm(centre - np.asarray(origin))
        if distance < best_distance:
            rolled = np.roll(loop, -1, axis=0)
            best = 0.5 * abs(np.dot(np.cross(loop, rolled).sum(axis=0), np.asarray(normal) / np.linalg.norm(normal)))
            best_distance = distance
    return best


def has_array(data, association, name):
    """Whether a fetched data set has the named point ("POINTS") or cell ("CELLS") array.

    (dataset_adapter's PointData[name] never returns None, so it cannot serve as a check.)
    """
    obj = data.VTKObject if hasattr(data, "VTKObject") else data
    fields = obj.GetPointData() if association == "POINTS" else obj.GetCellData()
    return fields.GetAbstractArray(name) is not None
