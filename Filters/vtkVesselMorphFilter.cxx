#include "vtkVesselMorphFilter.h"

#include "HugePages.h"
#include "LumenMorphs.h"
#include "vtkVesselMorphConversion.h"
#include "vtkVesselMorphModel.h"
#include "vtkVesselMorphPieces.h"

#include "vtkAppendFilter.h"
#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnstructuredGrid.h"

#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <queue>

namespace
{
/** A fresh array like `like` (name, type, components) of n 3-vectors, value(i) each. */
template <class Value>
vtkSmartPointer<vtkDataArray> vectorArrayLike(vtkDataArray* like, vtkIdType n, Value&& value)
{
  vtkSmartPointer<vtkDataArray> array = vtkSmartPointer<vtkDataArray>::Take(like->NewInstance());
  array->SetName(like->GetName());
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(n);
  vesselmorph::adviseHugePages(array->GetVoidPointer(0), static_cast<size_t>(array->GetDataSize()) * array->GetDataTypeSize());
  vesselmorph::fillVectors(array, std::forward<Value>(value));
  return array;
}

/** A surface's cell normals: its active ones, else an array named Normals, of 3 components; or nullptr. */
vtkDataArray* cellNormalsArray(vtkPolyData* surface)
{
  vtkDataArray* normals = surface->GetCellData()->GetNormals();
  if (!normals)
  {
    normals = surface->GetCellData()->GetArray("Normals");
  }
  return normals && normals->GetNumberOfComponents() == 3 ? normals : nullptr;
}

vtkDataArray* pointNormalsArray(vtkPolyData* surface)
{
  vtkDataArray* normals = surface->GetPointData()->GetNormals();
  if (!normals)
  {
    normals = surface->GetPointData()->GetArray("Normals");
  }
  return normals && normals->GetNumberOfComponents() == 3 ? normals : nullptr;
}

/**
 * Replaces point and cell normal arrays, when the input has them, by ones of the new shape:
 * those of the rest shape (`model`'s) but around the triangles `moved`. Cells that are the
 * triangles take the moved ones' normals from the turned-triangle check (`model`'s
 * TriangleNormals); the point normals of a whole surface come from that check too
 * (`movedNormals`), those of a piece are found afresh.
 */
void recomputeNormals(vtkPolyData* output, vtkVesselMorphModel& model, vesselmorph::ArrayView<Eigen::Vector3d> points,
  vesselmorph::ArrayView<char> moved, const vesselmorph::MovedVertexNormals* movedNormals)
{
  const vesselmorph::SurfaceMesh& mesh = model.Mesh;
  if (vtkDataArray* pointNormals = pointNormalsArray(output))
  {
    const bool active = pointNormals == output->GetPointData()->GetNormals();
    auto arrayOf = [&](const auto& normals) {
      return vectorArrayLike(
        pointNormals, static_cast<vtkIdType>(normals.size()), [&](vtkIdType i) { return Eigen::Vector3d(normals[i]); });
    };
    auto array = movedNormals ? arrayOf(*movedNormals)
                              : arrayOf(vesselmorph::vertexNormals(points, mesh.triangles, 0, *model.Pieces));
    output->GetPointData()->AddArray(array); // same name: replaces the input's array
    if (active)
    {
      output->GetPointData()->SetNormals(array);
    }
  }
  if (vtkDataArray* cellNormals = cellNormalsArray(output))
  {
    const vtkIdType cells = output->GetNumberOfCells();
    vtkSmartPointer<vtkDataArray> array;
    if (static_cast<vtkIdType>(mesh.triangles.size()) == cells)
    {
      // Only triangles: cell c is triangle c.
      array = vectorArrayLike(cellNormals, cells,
        [&](vtkIdType c) { return moved[c] ? model.TriangleNormals[c] : model.Binding.triangleNormals()[c]; });
    }
    else
    {
      std::vector<Eigen::Vector3d> normals(cells, Eigen::Vector3d::Zero());
      vtkNew<vtkIdList> ids;
      for (vtkIdType c = 0; c < cells; ++c)
      {
        output->GetCellPoints(c, ids);
        // Newell's method: correct for any planar polygon.
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        {
          const auto& a = points[ids->GetId(k)];
          const auto& b = points[ids->GetId((k + 1) % ids->GetNumberOfIds())];
          normals[c] += a.cross(b);
        }
        normals[c].normalize();
      }
      array = vectorArrayLike(cellNormals, cells, [&](vtkIdType c) { return normals[c]; });
    }
    const bool active = cellNormals == output->GetCellData()->GetNormals();
    output->GetCellData()->AddArray(array);
    if (active)
    {
      output->GetCellData()->SetNormals(array);
    }
  }
}

/** The pieces of a point set on every process, appended (the whole data set on each). */
vtkSmartPointer<vtkPointSet> gatherPieces(vtkMultiProcessController* controller, vtkPointSet* piece)
{
  std::vector<vtkSmartPointer<vtkDataObject>> gathered;
  controller->AllGather(piece, gathered);
  std::vector<vtkPointSet*> parts;
  for (const auto& object : gathered)
  {
    auto* part = vtkPointSet::SafeDownCast(object);
    if (part && part->GetNumberOfPoints() > 0)
    {
      parts.push_back(part);
    }
  }
  if (parts.size() == 1)
  {
    return parts.front();
  }
  if (parts.empty())
  {
    return piece;
  }
  vtkSmartPointer<vtkAlgorithm> append;
  if (vtkPolyData::SafeDownCast(piece))
  {
    append = vtkSmartPointer<vtkAppendPolyData>::New();
  }
  else
  {
    append = vtkSmartPointer<vtkAppendFilter>::New();
  }
  for (vtkPointSet* part : parts)
  {
    append->AddInputDataObject(part);
  }
  append->Update();
  return vtkPointSet::SafeDownCast(append->GetOutputDataObject(0));
}

/** Turns every 3-component point array named like a direction (normals, tangents, binormals). */
void rotateDirectionArrays(vtkPointData* pd, const std::vector<Eigen::Matrix3d>& rotations)
{
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    const std::string name = array && array->GetName() ? array->GetName() : "";
    if (!array || array->GetNumberOfComponents() != 3 ||
      (name.find("Normal") == std::string::npos && name.find("Tangent") == std::string::npos &&
        name.find("Binormal") == std::string::npos))
    {
      continue;
    }
    std::vector<Eigen::Vector3d> turned(array->GetNumberOfTuples());
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    {
      Eigen::Vector3d v;
      array->GetTuple(i, v.data());
      turned[i] = rotations[i] * v;
    }
    const bool active = array == pd->GetNormals();
    auto copy = vectorArrayLike(array, array->GetNumberOfTuples(), [&](vtkIdType i) { return turned[i]; });
    pd->AddArray(copy);
    if (active)
    {
      pd->SetNormals(copy);
    }
  }
}

std::vector<vesselmorph::meshing::Point> plainPoints(vesselmorph::ArrayView<Eigen::Vector3d> points)
{
  std::vector<vesselmorph::meshing::Point> plain(points.size());
  for (size_t i = 0; i < points.size(); ++i)
  {
    plain[i] = { points[i].x(), points[i].y(), points[i].z() };
  }
  return plain;
}

/** The smallest angle (degrees) of the triangles `moved` (from movedTriangles), before and after. */
std::pair<double, double> movedTrianglesAngle(const vesselmorph::SurfaceMesh& mesh,
  vesselmorph::ArrayView<Eigen::Vector3d> after, vesselmorph::ArrayView<char> moved)
{
  double before = 180.0, now = 180.0;
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    if (!moved[t])
    {
      continue;
    }
    const auto& tri = mesh.triangles[t];
    auto smallest = [&](vesselmorph::ArrayView<Eigen::Vector3d> p) {
      const auto& a = p[tri[0]];
      const auto& b = p[tri[1]];
      const auto& c = p[tri[2]];
      return vesselmorph::meshing::smallestAngle({ a.x(), a.y(), a.z() }, { b.x(), b.y(), b.z() }, { c.x(), c.y(), c.z() });
    };
    before = std::min(before, smallest(mesh.points));
    now = std::min(now, smallest(after)); // NaN (a collapsed edge) leaves it; degenerate triangles are counted
  }
  return { before, now };
}

/** A copy of `like` (or a new double array named `name`) with value(i) per point. */
template <class Value>
vtkSmartPointer<vtkDataArray> scalarArray(vtkDataArray* like, const char* name, vtkIdType n, Value value)
{
  vtkSmartPointer<vtkDataArray> array =
    like ? vtkSmartPointer<vtkDataArray>::Take(like->NewInstance()) : vtkSmartPointer<vtkDataArray>(vtkSmartPointer<vtkDoubleArray>::New());
  array->SetName(like ? like->GetName() : name);
  array->SetNumberOfComponents(1);
  array->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    array->SetComponent(i, 0, value(i));
  }
  return array;
}

/** For every control point the neighbour one step nearer the first end (the inlet), -1 at the root. */
std::vector<int> upstreamNeighbours(const std::vector<vesselmorph::ControlPoint>& controls)
{
  std::vector<int> parent(controls.size(), -2);
  auto root = std::find_if(controls.begin(), controls.end(), [](const auto& c) { return c.endpoint; });
  std::queue<int> todo;
  for (size_t start = 0; start < controls.size(); ++start)
  {
    // Start at the inlet; a disconnected rest (not expected) gets its own root.
    const int first = start == 0 && root != controls.end() ? static_cast<int>(root - controls.begin()) : static_cast<int>(start);
    if (parent[first] != -2)
    {
      continue;
    }
    parent[first] = -1;
    todo.push(first);
    while (!todo.empty())
    {
      const int i = todo.front();
      todo.pop();
      for (int j : controls[i].neighbours)
      {
        if (parent[j] == -2)
        {
          parent[j] = i;
          todo.push(j);
        }
      }
    }
  }
  return parent;
}

/** The colour of each control-point role in the GUI: white free, red pinned, green handle, orange region. */
const unsigned char RoleColours[4][3] = { { 235, 235, 235 }, { 220, 40, 40 }, { 40, 200, 60 }, { 255, 150, 20 } };
}

vtkVesselMorphFilter::vtkVesselMorphFilter()
{
  vesselmorph::useVtkSMPTools();
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  this->ControlPointInformation->SetNumberOfComponents(8);
  this->SetInputArrayToProcess(
    0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MaximumInscribedSphereRadius");
}

vtkVesselMorphFilter::~vtkVesselMorphFilter() = default;

vtkDataSet* vtkVesselMorphFilter::GetCenterlinesOutput()
{
  return vtkDataSet::SafeDownCast(this->GetOutputDataObject(1));
}

vtkPolyData* vtkVesselMorphFilter::GetControlPointsOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(2));
}

int vtkVesselMorphFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPolyData" : "vtkPointSet");
  if (port == 1)
  {
    // Checked in RequestData, with a message saying what to connect.
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkVesselMorphFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkPointSet" : "vtkPolyData");
  return 1;
}

vtkTypeBool vtkVesselMorphFilter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkVesselMorphFilter::RequestDataObject(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  for (int port : { 0, 2 })
  {
    vtkInformation* info = outputVector->GetInformationObject(port);
    if (!vtkPolyData::SafeDownCast(info->Get(vtkDataObject::DATA_OBJECT())))
    {
      vtkNew<vtkPolyData> polyData;
      info->Set(vtkDataObject::DATA_OBJECT(), polyData);
    }
  }
  vtkDataObject* centerlines = vtkDataObject::GetData(inputVector[1], 0);
  vtkInformation* centerlinesInfo = outputVector->GetInformationObject(1);
  vtkDataObject* current = centerlinesInfo->Get(vtkDataObject::DATA_OBJECT());
  if (centerlines && (!current || !current->IsA(centerlines->GetClassName())))
  {
    vtkSmartPointer<vtkDataObject> output = vtkSmartPointer<vtkDataObject>::Take(centerlines->NewInstance());
    centerlinesInfo->Set(vtkDataObject::DATA_OBJECT(), output);
  }
  else if (!centerlines && !current)
  {
    vtkNew<vtkPolyData> empty;
    centerlinesInfo->Set(vtkDataObject::DATA_OBJECT(), empty);
  }
  return 1;
}

vtkMultiProcessController* vtkVesselMorphFilter::PiecesController(vtkInformationVector* outputVector)
{
  vtkInformation* info = outputVector->GetInformationObject(0);
  const int pieces = info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    ? info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES())
    : 1;
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1 && pieces == controller->GetNumberOfProcesses()
    ? controller
    : nullptr;
}

int vtkVesselMorphFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[0], 0);
  vtkPointSet* centerlines = vtkPointSet::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPointSet* centerlinesOutput = vtkPointSet::GetData(outputVector, 1);
  vtkPolyData* controlPointsOutput = vtkPolyData::GetData(outputVector, 2);
  this->ControlPointInformation->SetNumberOfTuples(0);
  if (!surface || !centerlines)
  {
    vtkErrorMacro("Both inputs are required: the surface (Input) and its centerlines (Centerlines; in "
                  "ParaView, Edit > Change Input).");
    return 0;
  }
  // With the surface split across processes, every process works on the whole tree, and
  // their pieces agree on every step (each one below is collective).
  vtkMultiProcessController* controller = this->PiecesController(outputVector);
  vtkSmartPointer<vtkPointSet> tree =
    controller ? gatherPieces(controller, centerlines) : vtkSmartPointer<vtkPointSet>(centerlines);
  vtkDataArray* radius = nullptr;
  std::string failure;
  bool rebuilt = false;
  try
  {
    vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector);
    radius = vesselmorph::findRadiusArray(tree, selected ? selected->GetName() : nullptr);
    const std::string radiusName = radius && radius->GetName() ? radius->GetName() : "";
    rebuilt = !this->Model || this->Model->SurfaceTime != vesselmorph::contentTime(surface) ||
      this->Model->CenterlinesTime != vesselmorph::contentTime(centerlines) || this->Model->RadiusArray != radiusName ||
      this->Model->ControlPointSpacing != this->ControlPointSpacing;
    if (controller)
    {
      rebuilt = vtkVesselMorphPieces::any(controller, rebuilt);
    }
    if (rebuilt)
    {
      this->Model.reset();
      vesselmorph::TreeOptions options;
      options.controlPointSpacing = this->ControlPointSpacing;
      this->Model = vesselmorph::buildMorphModel(surface, tree, radius, options, controller != nullptr);
      this->Model->CenterlinesTime = vesselmorph::contentTime(centerlines);
    }
  }
  catch (const vesselmorph::InputError& e)
  {
    failure = e.what();
  }
  if (controller && vtkVesselMorphPieces::any(controller, !failure.empty()) && failure.empty())
  {
    failure = "the piece of the surface on another process was refused (see its message)";
  }
  if (!failure.empty())
  {
    this->Model.reset();
    vtkErrorMacro(<< failure);
    output->Initialize();
    centerlinesOutput->Initialize();
    controlPointsOutput->Initialize();
    return 0;
  }
  if (controller && rebuilt)
  {
    this->Model->Pieces = std::make_unique<vtkVesselMorphPieces>(controller, this->Model->Mesh);
  }
  try
  {
    this->UpdateProgress(0.3);
    const vtkVesselMorphModel& model = *this->Model;
    vtkVesselMorphResult result;
    result.Points = std::move(this->Model->PointStorage); // the last update's memory, already resident
    this->MorphSurface(model, result);
    const vesselmorph::HugeVector<Eigen::Vector3d>& points = result.Points;
    this->UpdateProgress(0.7);
    if (this->CheckAbort())
    {
      return 1;
    }
    // Cell normals of a surface of triangles come out of the pass that looks for turned triangles.
    const bool withCellNormals = cellNormalsArray(surface) &&
      static_cast<vtkIdType>(model.Mesh.triangles.size()) == surface->GetNumberOfCells();
    // A whole surface's point normals are summed again around the moved triangles in the pass
    // that looks for turned ones.
    const bool sumPointNormals = pointNormalsArray(surface) && !model.Pieces->split();
    if (sumPointNormals && model.RestVertexNormals.empty())
    {
      this->Model->RestVertexNormals = vesselmorph::vertexNormals(model.Mesh.points, model.Mesh.triangles);
    }
    // A slider moves the same vertices at each update: their triangles are the last update's.
    if (auto movedNow = vesselmorph::movedVertices(model.Mesh, points); movedNow != model.MovedVertices)
    {
      this->Model->MovedTriangles = vesselmorph::movedTriangles(model.Mesh.triangles, movedNow);
      this->Model->MovedVertices = std::move(movedNow);
      this->Model->MovedCorners.clear();
    }
    if (sumPointNormals && model.MovedCorners.empty())
    {
      this->Model->MovedCorners =
        vesselmorph::movedCorners(model.Mesh.triangles, model.MovedTriangles, model.Mesh.points.size());
    }
    const auto& movedPoints = model.MovedVertices;
    const auto& moved = model.MovedTriangles;
    auto* triangleNormals = withCellNormals ? &this->Model->TriangleNormals : nullptr;
    std::optional<vesselmorph::MovedVertexNormals> movedNormals;
    if (sumPointNormals)
    {
      movedNormals.emplace(points, model.Mesh.triangles, moved, model.MovedCorners, model.RestVertexNormals,
        model.Binding.triangleNormals(), triangleNormals);
    }
    const int folded = movedNormals
      ? movedNormals->turned()
      : vesselmorph::turnedTriangles(
          model.Mesh.triangles, points, moved, model.Binding.triangleNormals(), triangleNormals);
    if (folded > 0)
    {
      vtkWarningMacro(<< folded << " triangles turn inside out with these parameters: "
                      << this->FoldingAdvice() << ".");
    }
    if (this->CheckQuality)
    {
      std::vector<vesselmorph::meshing::Triangle> triangles(model.Mesh.triangles.size());
      std::transform(model.Mesh.triangles.begin(), model.Mesh.triangles.end(), triangles.begin(),
        [](const vesselmorph::Triangle& t) { return vesselmorph::meshing::Triangle{ t[0], t[1], t[2] }; });
      if (!this->Model->InputQuality)
      {
        this->Model->InputQuality = vesselmorph::meshing::measureSurface(plainPoints(model.Mesh.points), triangles);
      }
      const auto [angleBefore, angleAfter] = movedTrianglesAngle(model.Mesh, points, moved);
      const std::string worse = vesselmorph::meshing::describeDegradation(*this->Model->InputQuality,
        vesselmorph::meshing::measureSurface(plainPoints(points), triangles), angleBefore, angleAfter);
      if (!worse.empty())
      {
        vtkWarningMacro(<< "Quality check: " << worse << ": " << this->FoldingAdvice() << ".");
      }
    }

    output->ShallowCopy(surface);
    if (surface->GetPoints()) // (an empty piece may have none)
    {
      vtkNew<vtkPoints> morphed;
      morphed->SetDataType(surface->GetPoints()->GetDataType());
      morphed->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
      vesselmorph::adviseHugePages(morphed->GetVoidPointer(0), points.size() * 3 * morphed->GetData()->GetDataTypeSize());
      vesselmorph::copyVectors(points, morphed->GetData());
      output->SetPoints(morphed);
    }
    recomputeNormals(output, *this->Model, points, moved, movedNormals ? &*movedNormals : nullptr);

    centerlinesOutput->ShallowCopy(tree);
    const auto& where = model.Tree.inputLocations();
    const vtkIdType n = tree->GetNumberOfPoints();
    std::vector<vesselmorph::SectionChange> changes(n);
    if (result.CenterlinePoints.empty())
    {
      if (!model.Sections)
      {
        this->Model->Sections =
          std::make_unique<vesselmorph::SectionMonitor>(model.Tree, model.Binding, model.Mesh, where);
      }
      changes = this->Model->Sections->changes(points, movedPoints, *model.Pieces);
    }
    else
    {
      // The skeleton itself moved, and its sections with it, rigidly: move the points and turn
      // the direction arrays; radii and areas stay.
      vtkNew<vtkPoints> skeleton;
      skeleton->SetDataType(tree->GetPoints()->GetDataType());
      skeleton->SetNumberOfPoints(n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        skeleton->SetPoint(i, result.CenterlinePoints[i].data());
      }
      centerlinesOutput->SetPoints(skeleton);
      rotateDirectionArrays(centerlinesOutput->GetPointData(), result.CenterlineRotations);
    }
    vtkDataArray* area = tree->GetPointData()->GetArray("CenterlineSectionArea");
    auto oldRadius = [&](vtkIdType i) {
      return radius ? radius->GetComponent(i, 0) : model.Tree.radius(where[i].branch, where[i].s);
    };
    auto newRadius = scalarArray(radius, "MaximumInscribedSphereRadius", n,
      [&](vtkIdType i) { return oldRadius(i) * changes[i].radiusScale; });
    auto newArea = scalarArray(area, "CenterlineSectionArea", n, [&](vtkIdType i) {
      const double before = area ? area->GetComponent(i, 0) : 3.14159265358979323846 * std::pow(oldRadius(i), 2);
      return before * changes[i].areaScale;
    });
    centerlinesOutput->GetPointData()->AddArray(newRadius);
    centerlinesOutput->GetPointData()->AddArray(newArea);
    this->FillControlPoints(model, result, controlPointsOutput);
    if (controller && outputVector->GetInformationObject(0)->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) != 0)
    {
      // The whole tree and its control points are output once, with piece 0.
      centerlinesOutput->Initialize();
      controlPointsOutput->Initialize();
    }
    this->Model->PointStorage = std::move(result.Points);
  }
  catch (const vesselmorph::InputError& e)
  {
    vtkErrorMacro(<< e.what());
    output->Initialize();
    centerlinesOutput->Initialize();
    controlPointsOutput->Initialize();
    this->ControlPointInformation->SetNumberOfTuples(0);
    return 0;
  }
  return 1;
}

void vtkVesselMorphFilter::FillControlPoints(
  const vtkVesselMorphModel& model, const vtkVesselMorphResult& result, vtkPolyData* output)
{
  const auto& controls = model.Tree.controlPoints();
  const vtkIdType n = static_cast<vtkIdType>(controls.size());
  const std::vector<int> parent = upstreamNeighbours(controls);
  vtkNew<vtkPoints> points;
  points->SetDataType(VTK_DOUBLE);
  points->SetNumberOfPoints(n);
  vtkNew<vtkIntArray> ids;
  ids->SetName("ControlPointId");
  ids->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> roles;
  roles->SetName("Role");
  roles->SetNumberOfTuples(n);
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("RoleColor");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(n);
  vtkNew<vtkDoubleArray> rest;
  rest->SetName("RestPosition");
  rest->SetNumberOfComponents(3);
  rest->SetNumberOfTuples(n);
  vtkDoubleArray* info = this->ControlPointInformation;
  info->SetNumberOfTuples(n);
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkCellArray> lines;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const auto& restPosition = controls[i].position;
    const auto& position = result.ControlPoints.empty() ? restPosition : result.ControlPoints[i];
    const unsigned char role = result.ControlPointRoles.empty() ? vtkVesselMorphResult::FREE : result.ControlPointRoles[i];
    points->SetPoint(i, position.data());
    ids->SetValue(i, static_cast<int>(i));
    roles->SetValue(i, role);
    colours->SetTypedTuple(i, RoleColours[role]);
    rest->SetTuple(i, restPosition.data());
    const double tuple[8] = { restPosition.x(), restPosition.y(), restPosition.z(), position.x(), position.y(),
      position.z(), static_cast<double>(role), static_cast<double>(parent[i]) };
    info->SetTuple(i, tuple);
    verts->InsertNextCell(1, &i);
    if (parent[i] >= 0)
    {
      const vtkIdType segment[2] = { parent[i], i };
      lines->InsertNextCell(2, segment);
    }
  }
  output->SetPoints(points);
  output->SetVerts(verts);
  output->SetLines(lines);
  output->GetPointData()->AddArray(ids);
  output->GetPointData()->AddArray(rest);
  output->GetPointData()->AddArray(colours);
  output->GetPointData()->SetScalars(roles);
  info->Modified();
}

void vtkVesselMorphFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ControlPointSpacing: " << this->ControlPointSpacing << "\n";
  os << indent << "CheckQuality: " << this->CheckQuality << "\n";
  os << indent << "Model: " << (this->Model ? "built" : "none") << "\n";
  os << indent << "ControlPointInformation: " << this->ControlPointInformation->GetNumberOfTuples()
     << " control points\n";
}
