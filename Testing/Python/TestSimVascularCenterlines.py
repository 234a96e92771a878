"""SimVascularCenterlines on real VMTK, 3D Slicer and SimVascular centerlines: layout, round trip
through the vessel model, section areas against an independent cut, SimVascular's own centerlines of
its demo, and the tools (Stenosis, Aneurysm, 0D) on the result."""
import collections
import math

import numpy as np

import vesselmorph_testing as vt
from paraview import servermanager as sm
from paraview.simple import (Aneurysm, OpenDataFile, OutputPort, SimVascularCenterlines, Stenosis, VesselModel,
                             ZeroDSimulation)

vt.require_plugin()

aorta_surface = OpenDataFile(vt.shared_data("models/vmtk_aorta/aorta-surface.vtp"))
aorta_paths = OpenDataFile(vt.shared_data("models/vmtk_aorta/aorta-centerline.vtp"))
aorta_tracts = OpenDataFile(vt.shared_data("models/vmtk_aorta/aorta-centerline-branches.vtp"))
vmr_surface = OpenDataFile(vt.shared_data("models/vmr0003_aortic_arch/svprojects_0003_H_AO_SVD_Models_0065_1001.vtp"))
vmr_slicer = OpenDataFile(vt.shared_data(
    "models/vmr0003_aortic_arch/svprojects_0003_H_AO_SVD_Models_0065_1001_slicer.vtp"))
sv_surface = OpenDataFile(vt.shared_data("models/sv_demo_aortoiliac/model_surface.vtp"))
sv_own = OpenDataFile(vt.shared_data("models/sv_demo_aortoiliac/centerlines.vtp"))
sv_vmtk = OpenDataFile(vt.shared_data("models/sv_demo_aortoiliac/demo-centerlines.vtp"))


def graph(data):
    """Points and adjacency of the lines (two-point or polylines) of a dataset."""
    poly = data.VTKObject
    points = np.asarray(data.Points)
    adjacency = collections.defaultdict(list)
    for c in range(poly.GetNumberOfCells()):
        cell = poly.GetCell(c)
        ids = [cell.GetPointId(k) for k in range(cell.GetNumberOfPoints())]
        for a, b in zip(ids[:-1], ids[1:]):
            adjacency[a].append(b)
            adjacency[b].append(a)
    return points, adjacency


def distances_from(points, adjacency, start):
    distance = {start: 0.0}
    stack = [start]
    while stack:
        a = stack.pop()
        for b in adjacency[a]:
            if b not in distance:
                distance[b] = distance[a] + np.linalg.norm(points[a] - points[b])
                stack.append(b)
    return distance


def tree_counts(surface, centerlines):
    model = VesselModel(Input=surface, Centerlines=centerlines)
    fields = sm.Fetch(model, idx=2).GetFieldData()
    return tuple(fields.GetArray(k).GetValue(0) for k in ("NumberOfBranches", "NumberOfJunctions", "NumberOfEnds"))


def check_layout(name, out, surface, source):
    """SimVascular's layout: regions, Path, CenterlineId, GlobalNodeId; the same tree as the input's."""
    points, adjacency = graph(out)
    n = len(points)
    branch = np.asarray(out.PointData["BranchId"])
    junction = np.asarray(out.PointData["BifurcationId"])
    path = np.asarray(out.PointData["Path"])
    ids = np.asarray(out.PointData["CenterlineId"]).reshape(n, -1)
    vt.check(out.VTKObject.GetNumberOfCells() == n - 1 and all(out.VTKObject.GetCell(c).GetNumberOfPoints() == 2
             for c in range(n - 1)), "%s: %d points joined by %d two-point lines" % (name, n, n - 1))
    vt.check(len(distances_from(points, adjacency, 0)) == n, "%s: one connected tree" % name)
    vt.check(np.array_equal(np.asarray(out.PointData["GlobalNodeId"]), np.arange(n)), "%s: GlobalNodeId" % name)
    vt.check(np.all((branch >= 0) != (junction >= 0)), "%s: every point in exactly one branch or junction" % name)
    counts = tree_counts(surface, source)
    vt.check(tree_counts(surface, OutputPort(converted_proxy[name], 0)) == counts,
             "%s: the output is the same tree (branches, junctions, ends %s)" % (name, counts))
    vt.check(sorted(set(branch[branch >= 0])) == list(range(counts[0])) and
             sorted(set(junction[junction >= 0])) == list(range(counts[1])),
             "%s: BranchId 0..%d, BifurcationId 0..%d" % (name, counts[0] - 1, counts[1] - 1))
    # Path: 0 at the inlet, grows by each segment's length inside a region, restarts at 0 where a
    # branch begins; a branch ends at its own length.
    inlet = int(np.flatnonzero((branch == 0) & (path == 0.0))[0])
    from_inlet = distances_from(points, adjacency, inlet)
    bad_steps, bad_joins = 0, 0
    for a in range(n):
        for b in adjacency[a]:
            if from_inlet[b] <= from_inlet[a]:
                continue  # each line once, from upstream a to downstream b
            step = np.linalg.norm(points[b] - points[a])
            if branch[a] == branch[b] and junction[a] == junction[b]:
                bad_steps += abs(path[b] - path[a] - step) > 1e-9 * max(1.0, path[b])
            elif branch[b] >= 0:
                bad_joins += not (junction[a] >= 0 and path[b] == 0.0)
            else:
                bad_joins += not (branch[a] >= 0)
    vt.check(bad_steps == 0, "%s: Path grows by the segment length along every region (%d bad)" % (name, bad_steps))
    vt.check(bad_joins == 0, "%s: regions meet only branch-to-junction, branches start at Path 0 (%d bad)"
             % (name, bad_joins))
    for b in range(counts[0]):
        members = np.flatnonzero(branch == b)
        length = max(from_inlet[i] for i in members) - min(from_inlet[i] for i in members)
        vt.check(abs(path[members].max() - length) <= 1e-9 * length,
                 "%s: branch %d's Path ends at its length %.4g" % (name, b, length))
    # CenterlineId k: one path from the inlet to one outlet.
    ends = [i for i in range(n) if len(adjacency[i]) == 1 and i != inlet]
    vt.check(ids.shape[1] == len(ends), "%s: %d CenterlineId components, one per outlet" % (name, ids.shape[1]))
    for k in range(ids.shape[1]):
        on = set(np.flatnonzero(ids[:, k] == 1))
        tips = [i for i in on if sum(j in on for j in adjacency[i]) == 1]
        vt.check(inlet in on and len(tips) == 2 and len(on) == len(distances_within(points, adjacency, inlet, on)),
                 "%s: CenterlineId %d is one inlet-to-outlet path" % (name, k))
    return points, branch, junction, path, ids, from_inlet


def distances_within(points, adjacency, start, allowed):
    sub = {a: [b for b in adjacency[a] if b in allowed] for a in allowed}
    return distances_from(points, sub, start)


def path_lengths(points, ids, from_inlet):
    """Length of each CenterlineId path, inlet to outlet."""
    return [max(from_inlet[i] for i in np.flatnonzero(ids[:, k] == 1)) for k in range(ids.shape[1])]


def input_path_lengths(source):
    poly = sm.Fetch(source)
    lengths = []
    for c in range(poly.GetNumberOfCells()):
        cell = poly.GetCell(c)
        p = np.array([poly.GetPoint(cell.GetPointId(k)) for k in range(cell.GetNumberOfPoints())])
        lengths.append(np.linalg.norm(np.diff(p, axis=0), axis=1).sum())
    return lengths


def pristine(source):
    data = sm.Fetch(source)
    return (vt.vtk_to_numpy(data.GetPoints().GetData()).copy(), data.GetPointData().GetNumberOfArrays(),
            data.GetCellData().GetNumberOfArrays())


cases = {"VMTK aorta paths": (aorta_paths, aorta_surface), "VMTK aorta tracts": (aorta_tracts, aorta_surface),
         "Slicer VMR 0003": (vmr_slicer, vmr_surface), "SimVascular demo (SV)": (sv_own, sv_surface),
         "SimVascular demo (VMTK)": (sv_vmtk, sv_surface)}
converted_proxy = {name: SimVascularCenterlines(Input=c, Surface=s) for name, (c, s) in cases.items()}
results = {}
for name, (source, surface) in cases.items():
    before = pristine(source)
    out = vt.fetch(converted_proxy[name])
    results[name] = (out,) + check_layout(name, out, surface, source)
    after = pristine(source)
    vt.check(np.array_equal(before[0], after[0]) and before[1:] == after[1:], "%s: input untouched" % name)
    # The radius is the input's wherever an output point is an input point.
    src = vt.fetch(source)
    radius_name = "Radius" if "Radius" in src.PointData.keys() else "MaximumInscribedSphereRadius"
    src_points, src_radius = np.asarray(src.Points), np.asarray(src.PointData[radius_name])
    # (Branch-split tracts repeat their end points; positions with two radii are left out.)
    radii = collections.defaultdict(set)
    for p, r in zip(src_points, src_radius):
        radii[tuple(p)].add(r)
    lookup = {p: r.pop() for p, r in radii.items() if len(r) == 1}
    points, radius = np.asarray(out.Points), np.asarray(out.PointData["MaximumInscribedSphereRadius"])
    same = [(r, lookup[tuple(p)]) for p, r in zip(points, radius) if tuple(p) in lookup]
    vt.check(len(same) > 0.8 * len(points) and max(abs(a - b) for a, b in same) < 1e-12,
             "%s: radius of the %d output points that are input points is the input's" % (name, len(same)))
    # Input point arrays other than the computed ones are kept.
    kept = [a for a in src.PointData.keys() if a not in out.PointData.keys()]
    vt.check(not kept, "%s: input point arrays kept (missing: %s)" % (name, kept))

# VMTK's overlapping paths: each CenterlineId path is as long as the input path it stands for (the
# merge shortens only where the paths part, by well under a percent).
out, points, branch, junction, path, ids, from_inlet = results["VMTK aorta paths"]
ours, theirs = path_lengths(points, ids, from_inlet), input_path_lengths(aorta_paths)
for k in range(2):
    vt.check_close(ours[k], theirs[k], 0.005 * theirs[k], "VMTK aorta: CenterlineId %d length vs input path %d" % (k, k))
# VMTK's tracts end where it split each centerline, and there the second centerline's lies 1.7 mm
# (a quarter radius) off the first's: the merged tree bridges that step, lengthening its path a little.
tracts = results["VMTK aorta tracts"]
for k, length in enumerate(path_lengths(tracts[1], tracts[5], tracts[6])):
    vt.check_close(length, ours[k], 0.03 * ours[k], "VMTK aorta: path %d from the tracts vs from the paths" % k)

# Section areas: against VTK's cutter on the surface, normal to the local centerline direction, at
# branch points more than two radii from any junction region.
for name in ("VMTK aorta paths", "Slicer VMR 0003", "SimVascular demo (VMTK)"):
    out, points, branch, junction, path, ids, from_inlet = results[name]
    surface = vt.fetch(cases[name][1])
    area = np.asarray(out.PointData["CenterlineSectionArea"])
    closed = np.asarray(out.PointData["CenterlineSectionClosed"])
    radius = np.asarray(out.PointData["MaximumInscribedSphereRadius"])
    vt.check(closed[branch >= 0].mean() > 0.75, "%s: sections measured at %.0f %% of the branch points"
             % (name, 100 * closed[branch >= 0].mean()))
    vt.check(np.allclose(area[closed == 0], math.pi * radius[closed == 0] ** 2, rtol=1e-12, atol=0),
             "%s: pi r^2 where the section is not closed" % name)
    _, adjacency = graph(out)
    errors = []
    for b in sorted(set(branch[branch >= 0])):
        members = np.flatnonzero(branch == b)
        length = path[members].max()
        for i in members[::max(1, len(members) // 15)]:
            if path[i] < 2 * radius[i] or path[i] > length - 2 * radius[i] or len(adjacency[i]) != 2 or not closed[i]:
                continue
            a, c = adjacency[i]
            reference = vt.section_area(surface, points[i], points[c] - points[a])
            errors.append(abs(area[i] - reference) / reference)
    vt.check(len(errors) >= 10 and np.median(errors) < 0.02 and max(errors) < 0.08,
             "%s: CenterlineSectionArea vs VTK's cut at %d places: median %.3g, max %.3g relative"
             % (name, len(errors), np.median(errors) if errors else -1, max(errors) if errors else -1))
# Without a surface the area is pi r^2.
bare = vt.fetch(SimVascularCenterlines(Input=aorta_paths))
r = np.asarray(bare.PointData["MaximumInscribedSphereRadius"])
vt.check(np.allclose(np.asarray(bare.PointData["CenterlineSectionArea"]), math.pi * r ** 2, rtol=1e-12, atol=0),
         "without a surface, CenterlineSectionArea = pi r^2")

# SimVascular's own centerlines of its demo: the same paths, branches and areas, whether we convert
# SimVascular's file itself or VMTK's centerlines of the same model.
sv = vt.fetch(sv_own)
sv_points, sv_adjacency = graph(sv)
sv_branch = np.asarray(sv.PointData["BranchId"])
sv_path = np.asarray(sv.PointData["Path"])
sv_ids = np.asarray(sv.PointData["CenterlineId"]).reshape(len(sv_points), -1)
sv_area = np.asarray(sv.PointData["CenterlineSectionArea"])
sv_radius = np.asarray(sv.PointData["MaximumInscribedSphereRadius"])
sv_inlet = int(np.flatnonzero((sv_branch == 0) & (sv_path == 0.0))[0])
sv_from_inlet = distances_from(sv_points, sv_adjacency, sv_inlet)
sv_lengths = path_lengths(sv_points, sv_ids, sv_from_inlet)
junction_radius = sv_radius[[i for i in sv_adjacency if len(sv_adjacency[i]) == 3][0]]
for name in ("SimVascular demo (SV)", "SimVascular demo (VMTK)"):
    out, points, branch, junction, path, ids, from_inlet = results[name]
    for k, (length, reference) in enumerate(zip(path_lengths(points, ids, from_inlet), sv_lengths)):
        vt.check_close(length, reference, 0.003 * reference, "%s: path %d length vs SimVascular's" % (name, k))
    for b in range(3):
        pattern = ids[branch == b][0]
        sv_members = np.flatnonzero((sv_branch >= 0) & np.all(sv_ids == pattern, axis=1))
        vt.check(len(sv_members) > 0 and sv_branch[sv_members[0]] == b,
                 "%s: branch %d is SimVascular's branch on paths %s" % (name, b, pattern))
        vt.check_close(path[branch == b].max(), sv_path[sv_members].max(), junction_radius,
                       "%s: branch %d length vs SimVascular's (within the junction radius)" % (name, b))
    # Areas and radii at the branch points, against SimVascular's at its nearest point.
    radius = np.asarray(out.PointData["MaximumInscribedSphereRadius"])
    area = np.asarray(out.PointData["CenterlineSectionArea"])
    inside = np.flatnonzero(branch >= 0)
    nearest = np.array([np.argmin(np.linalg.norm(sv_points - points[i], axis=1)) for i in inside])
    keep = sv_branch[nearest] >= 0
    area_error = np.abs(area[inside][keep] / sv_area[nearest][keep] - 1)
    radius_error = np.abs(radius[inside][keep] / sv_radius[nearest][keep] - 1)
    vt.check(np.median(area_error) < 0.03, "%s: section area vs SimVascular's: median %.3g relative (%d points)"
             % (name, np.median(area_error), keep.sum()))
    vt.check(np.median(radius_error) < 0.02, "%s: radius vs SimVascular's: median %.3g relative"
             % (name, np.median(radius_error)))

# The tools take the converted centerlines: a 50 % stenosis halves the section there, an aneurysm
# bulges by its height, and the 0D model of the converted VMTK centerlines is SimVascular's.
converted = converted_proxy["SimVascular demo (VMTK)"]
out, points, branch, junction, path, ids, from_inlet = results["SimVascular demo (VMTK)"]
middle = np.flatnonzero(branch == 0)[np.argmin(np.abs(path[branch == 0] - 10.0))]
centre, area_before = points[middle], np.asarray(out.PointData["CenterlineSectionArea"])[middle]
stenosis = Stenosis(Input=sv_surface, Centerlines=converted, Center=list(centre), AreaReduction=50, Width=1.0)
narrowed = vt.fetch(stenosis, 1)
vt.check_close(np.asarray(narrowed.PointData["CenterlineSectionArea"])[middle] / area_before, 0.5, 0.01,
               "Stenosis on the converted centerlines: section area ratio at the centre")
vt.check_close(np.asarray(narrowed.PointData["BranchId"])[middle], 0, 0, "Stenosis keeps BranchId")
surface_before = np.asarray(vt.fetch(sv_surface).Points)
bulge = Aneurysm(Input=sv_surface, Centerlines=converted, Center=list(centre), Radius=1.5, Height=0.4)
moved = np.linalg.norm(np.asarray(vt.fetch(bulge, 0).Points) - surface_before, axis=1)
vt.check_close(moved.max(), 0.4, 1e-6, "Aneurysm on the converted centerlines: largest displacement = Height")


def inlet_pressure(centerlines):
    table = vt.fetch(ZeroDSimulation(Input=centerlines, Inflow=5.0, TotalResistance=1000.0), 0).VTKObject
    return table.GetColumnByName("Pressure INFLOW").GetValue(0)


p_converted, p_sv = inlet_pressure(converted), inlet_pressure(sv_own)
vt.check_close(p_converted, p_sv, 0.02 * p_sv, "0D on the converted VMTK centerlines vs on SimVascular's: inlet pressure")

# Bad input: no radius and no surface to measure one, centerlines in mm around a surface in cm.
from paraview.simple import PVTrivialProducer, Transform  # noqa: E402
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPolyData  # noqa: E402
bare_lines = vtkPolyData()
bare_lines.DeepCopy(sm.Fetch(sv_vmtk))
bare_lines.GetPointData().Initialize()
no_radius = PVTrivialProducer()
no_radius.GetClientSideObject().SetOutput(bare_lines)
in_mm = Transform(Input=sv_vmtk)
in_mm.Transform.Scale = [10, 10, 10]
for label, proxy, expected in (
        ("centerlines without radius or surface", SimVascularCenterlines(Input=no_radius), "no radius array"),
        ("centerlines in mm around a surface in cm", SimVascularCenterlines(Input=in_mm, Surface=sv_surface), "mm")):
    window, previous = vtkStringOutputWindow(), vtkOutputWindow.GetInstance()
    vtkOutputWindow.SetInstance(window)
    out = vt.fetch(proxy)
    vtkOutputWindow.SetInstance(previous)
    vt.check(out.GetNumberOfPoints() == 0 and expected in window.GetOutput(),
             "SimVascularCenterlines refuses %s: %s" % (label, window.GetOutput().strip()[:200]))
vt.finish()
