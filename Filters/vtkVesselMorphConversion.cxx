#include "vtkVesselMorphConversion.h"

#include "vtkVesselMorphModel.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"
#include "vtkSMPTools.h"

#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace vesselmorph
{
namespace
{
void smpFor(std::size_t n, const RangeBody& body)
{
  vtkSMPTools::For(0, static_cast<vtkIdType>(n), [&body](vtkIdType begin, vtkIdType end) {
    body(static_cast<std::size_t>(begin), static_cast<std::size_t>(end));
  });
}

/** Holds a reference to a VTK object for as long as memory borrowed from it is in use. */
std::shared_ptr<const void> keepAlive(vtkObjectBase* object)
{
  object->Register(nullptr);
  return std::shared_ptr<const void>(object, [](vtkObjectBase* kept) { kept->UnRegister(nullptr); });
}
}

HugeVector<Vec3> toVectors(vtkDataArray* array)
{
  const vtkIdType n = array->GetNumberOfTuples();
  HugeVector<Vec3> values(n);
  if (n == 0)
  {
    return values;
  }
  if (auto* doubles = vtkDoubleArray::SafeDownCast(array))
  {
    const double* raw = doubles->GetPointer(0);
    std::copy(raw, raw + 3 * n, values.front().data());
  }
  else if (auto* floats = vtkFloatArray::SafeDownCast(array))
  {
    const float* raw = floats->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i)
    {
      values[i] = Vec3(raw[3 * i], raw[3 * i + 1], raw[3 * i + 2]);
    }
  }
  else
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      array->GetTuple(i, values[i].data());
    }
  }
  return values;
}

void copyVectors(ArrayView<Vec3> values, vtkDataArray* array)
{
  fillVectors(array, [&](vtkIdType i) { return values[i]; });
}

void useVtkSMPTools()
{
  setParallelFor(&smpFor);
}

vtkDataArray* findRadiusArray(vtkDataSet* centerlines, const char* preferred)
{
  vtkPointData* pd = centerlines->GetPointData();
  if (preferred && *preferred && pd->GetArray(preferred))
  {
    return pd->GetArray(preferred);
  }
  for (const char* name : { "MaximumInscribedSphereRadius", "Radius" })
  {
    if (vtkDataArray* array = pd->GetArray(name))
    {
      return array;
    }
  }
  return nullptr;
}

CenterlineInput toCenterlineInput(vtkDataSet* centerlines, vtkDataArray* radius)
{
  CenterlineInput input;
  if (!centerlines || centerlines->GetNumberOfPoints() == 0)
  {
    throw InputError("the centerlines are empty");
  }
  const vtkIdType n = centerlines->GetNumberOfPoints();
  input.points.resize(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    centerlines->GetPoint(i, input.points[i].data());
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < centerlines->GetNumberOfCells(); ++c)
  {
    const int type = centerlines->GetCellType(c);
    if (type != VTK_LINE && type != VTK_POLY_LINE)
    {
      continue;
    }
    centerlines->GetCellPoints(c, ids);
    std::vector<std::int64_t> line(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfIds());
    if (line.size() >= 2)
    {
      input.lines.push_back(std::move(line));
    }
  }
  if (input.lines.empty())
  {
    throw InputError("the centerlines have no line or polyline cells");
  }
  // SimVascular's lines need not start at the inlet: there, BranchId 0 starts at Path 0.
  vtkDataArray* branchId = centerlines->GetPointData()->GetArray("BranchId");
  vtkDataArray* path = centerlines->GetPointData()->GetArray("Path");
  if (branchId && path && branchId->GetNumberOfComponents() == 1 && path->GetNumberOfComponents() == 1)
  {
    double lowest = std::numeric_limits<double>::infinity();
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (branchId->GetComponent(i, 0) == 0 && path->GetComponent(i, 0) < lowest)
      {
        lowest = path->GetComponent(i, 0);
        input.inlet = i;
      }
    }
  }
  if (radius)
  {
    if (radius->GetNumberOfTuples() != n || radius->GetNumberOfComponents() != 1)
    {
      throw InputError(std::string("centerline radius array '") + (radius->GetName() ? radius->GetName() : "") +
        "' must have one component per point");
    }
    input.radius.resize(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      input.radius[i] = radius->GetComponent(i, 0);
    }
  }
  return input;
}

SurfaceMesh toSurfaceMesh(vtkPolyData* surface, vtkDataArray* faceIds)
{
  if (!surface || surface->GetNumberOfPoints() == 0 || surface->GetNumberOfPolys() == 0)
  {
    throw InputError("the surface is empty (no points or no polygons)");
  }
  if (surface->GetNumberOfVerts() + surface->GetNumberOfLines() + surface->GetNumberOfStrips() > 0)
  {
    throw InputError("the surface has vertex, line or strip cells: only polygons are supported "
                     "(apply Extract Surface and Triangulate first)");
  }
  SurfaceMesh mesh;
  const vtkIdType n = surface->GetNumberOfPoints();
  // Double points and int face ids are read in place (the model keeps them).
  vtkDataArray* points = surface->GetPoints()->GetData();
  auto* doublePoints = vtkDoubleArray::SafeDownCast(points);
  if (doublePoints && doublePoints->GetNumberOfComponents() == 3)
  {
    mesh.points = SharedArray<Vec3>::borrow(
      reinterpret_cast<const Vec3*>(doublePoints->GetPointer(0)), static_cast<size_t>(n), keepAlive(doublePoints));
  }
  else
  {
    mesh.points = toVectors(points);
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (!mesh.points[i].allFinite())
    {
      throw InputError("surface point " + std::to_string(i) + " is not finite (NaN or Inf)");
    }
  }
  if (!faceIds)
  {
    vtkCellData* cd = surface->GetCellData();
    faceIds = cd->GetArray("ModelFaceID") ? cd->GetArray("ModelFaceID") : cd->GetArray("CellEntityIds");
  }
  // Only polygons here, so cell c is polygon c; reading the cell array directly spares building
  // the surface's cell links.
  vtkCellArray* polys = surface->GetPolys();
  const vtkIdType cells = polys->GetNumberOfCells();
  const vtkIdType triangles = polys->GetNumberOfConnectivityIds() - 2 * cells;
  auto* intFaceIds = vtkIntArray::SafeDownCast(faceIds);
  auto allTriangles = [&](const auto* offsets) {
    for (vtkIdType c = 0; c < cells; ++c)
    {
      if (offsets[c + 1] - offsets[c] != 3)
      {
        return false;
      }
    }
    return true;
  };
  const bool onlyTriangles = polys->IsStorage64Bit() ? allTriangles(polys->GetOffsetsArray64()->GetPointer(0))
                                                     : allTriangles(polys->GetOffsetsArray32()->GetPointer(0));
  if (static_cast<std::uint64_t>(n) >= (std::uint64_t(1) << 32))
  {
    throw InputError("the surface has " + std::to_string(n) + " points: at most 2^32 - 1 are supported");
  }
  // Triangles as 32-bit vertex ids (half the bytes of VTK's 64-bit ids: the morphs' passes over
  // the triangles read them every update), fan-triangulated from the polygons.
  HugeVector<Triangle> fan;
  fan.reserve(static_cast<size_t>(triangles));
  auto fanTriangulate = [&](const auto* offsets, const auto* connectivity) {
    for (vtkIdType c = 0; c < cells; ++c)
    {
      const auto* ids = connectivity + offsets[c];
      for (vtkIdType k = 0; k < offsets[c + 1] - offsets[c]; ++k)
      {
        if (ids[k] < 0 || ids[k] >= n)
        {
          throw InputError("polygon " + std::to_string(c) + " refers to point " + std::to_string(ids[k]) + " of " +
            std::to_string(n));
        }
      }
      for (vtkIdType k = 1; k + 1 < offsets[c + 1] - offsets[c]; ++k)
      {
        fan.push_back({ static_cast<std::uint32_t>(ids[0]), static_cast<std::uint32_t>(ids[k]),
          static_cast<std::uint32_t>(ids[k + 1]) });
      }
    }
  };
  if (polys->IsStorage64Bit())
  {
    fanTriangulate(polys->GetOffsetsArray64()->GetPointer(0), polys->GetConnectivityArray64()->GetPointer(0));
  }
  else
  {
    fanTriangulate(polys->GetOffsetsArray32()->GetPointer(0), polys->GetConnectivityArray32()->GetPointer(0));
  }
  mesh.triangles = std::move(fan);
  if (!faceIds)
  {
    return mesh;
  }
  if (faceIds->GetNumberOfTuples() != cells)
  {
    throw InputError(std::string("the face id array '") + (faceIds->GetName() ? faceIds->GetName() : "") + "' has " +
      std::to_string(faceIds->GetNumberOfTuples()) + " values for " + std::to_string(cells) + " polygons");
  }
  if (onlyTriangles && intFaceIds && intFaceIds->GetNumberOfComponents() == 1 && intFaceIds->GetNumberOfTuples() == cells)
  {
    mesh.faceIds = SharedArray<int>::borrow(intFaceIds->GetPointer(0), static_cast<size_t>(cells), keepAlive(intFaceIds));
    return mesh;
  }
  // One face id per triangle of the fans.
  std::vector<int> ids;
  ids.reserve(triangles);
  auto appendFaceIds = [&](const auto* offsets) {
    for (vtkIdType c = 0; c < cells; ++c)
    {
      const int faceId = static_cast<int>(faceIds->GetComponent(c, 0));
      ids.insert(ids.end(), std::max<vtkIdType>(0, offsets[c + 1] - offsets[c] - 2), faceId);
    }
  };
  if (polys->IsStorage64Bit())
  {
    appendFaceIds(polys->GetOffsetsArray64()->GetPointer(0));
  }
  else
  {
    appendFaceIds(polys->GetOffsetsArray32()->GetPointer(0));
  }
  mesh.faceIds = std::move(ids);
  return mesh;
}

VesselTree buildVesselTree(vtkDataSet* centerlines, vtkDataArray* radius, const SurfaceMesh* surface,
  const TreeOptions& options)
{
  VesselTree tree = VesselTree::fromCenterlines(toCenterlineInput(centerlines, radius), options);
  if (!tree.hasRadius() && surface)
  {
    const auto measured = SurfaceBinding::bind(tree, *surface, false).measureRadius(tree);
    for (size_t b = 0; b < measured.size(); ++b)
    {
      tree.setBranchRadius(static_cast<int>(b), measured[b]);
    }
    if (!tree.hasRadius())
    {
      throw InputError("the centerlines carry no radius and the surface does not surround them");
    }
    tree.buildControlPoints(options);
  }
  return tree;
}
vtkMTimeType contentTime(vtkPointSet* data)
{
  vtkMTimeType time = data->GetPoints() ? data->GetPoints()->GetMTime() : 0;
  if (auto* poly = vtkPolyData::SafeDownCast(data))
  {
    for (vtkCellArray* cells : { poly->GetVerts(), poly->GetLines(), poly->GetPolys(), poly->GetStrips() })
    {
      time = std::max(time, cells ? cells->GetMTime() : 0);
    }
  }
  else if (auto* grid = vtkUnstructuredGrid::SafeDownCast(data))
  {
    time = std::max(time, grid->GetCells() ? grid->GetCells()->GetMTime() : 0);
  }
  for (vtkFieldData* fields : std::initializer_list<vtkFieldData*>{ data->GetPointData(), data->GetCellData() })
  {
    for (int a = 0; a < fields->GetNumberOfArrays(); ++a)
    {
      if (vtkAbstractArray* array = fields->GetAbstractArray(a))
      {
        time = std::max(time, array->GetMTime());
      }
    }
  }
  return time;
}

std::unique_ptr<vtkVesselMorphModel> buildMorphModel(vtkPolyData* surface, vtkPointSet* centerlines,
  vtkDataArray* radius, const TreeOptions& options, bool piece)
{
  auto model = std::make_unique<vtkVesselMorphModel>();
  if (piece && !radius)
  {
    // A radius measured on one piece of the wall would differ from piece to piece.
    throw InputError("the centerlines need a radius array (MaximumInscribedSphereRadius or Radius) when the "
                     "surface is split across processes");
  }
  if (!piece || surface->GetNumberOfPoints() > 0)
  {
    model->Mesh = toSurfaceMesh(surface);
  }
  model->Tree = buildVesselTree(centerlines, radius, &model->Mesh, options);
  model->Binding = SurfaceBinding::bind(model->Tree, model->Mesh);
  const auto& vertices = model->Binding.vertices();
  if (!piece || std::any_of(vertices.begin(), vertices.end(), [](const auto& v) { return v.cap < 0 && v.branch >= 0; }))
  {
    model->Binding.checkFit(model->Tree);
  }
  model->Pieces = std::make_unique<Pieces>();
  model->CenterlinePoints.resize(centerlines->GetNumberOfPoints());
  for (vtkIdType i = 0; i < centerlines->GetNumberOfPoints(); ++i)
  {
    centerlines->GetPoint(i, model->CenterlinePoints[i].data());
  }
  model->SurfaceTime = contentTime(surface);
  model->CenterlinesTime = contentTime(centerlines);
  model->RadiusArray = radius && radius->GetName() ? radius->GetName() : "";
  model->ControlPointSpacing = options.controlPointSpacing;
  static unsigned long generation = 0;
  model->Generation = ++generation;
  return model;
}

TreeLocation locateNearVessel(const VesselTree& tree, const Vec3& point, const char* property)
{
  if (!point.allFinite())
  {
    throw InputError(std::string(property) + " is not finite");
  }
  const auto where = tree.closestPoint(point);
  const double radius = tree.radius(where.branch, where.s);
  if (where.distance > 3.0 * radius)
  {
    std::ostringstream msg;
    msg << property << " is " << where.distance << " from the nearest centerline point, more than three lumen radii ("
        << radius << "): place it on or inside the vessel";
    throw InputError(msg.str());
  }
  return where;
}
}
