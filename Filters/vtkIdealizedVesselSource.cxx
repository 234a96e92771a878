#include "vtkIdealizedVesselSource.h"

#include "IdealizedVessel.h"
#include "MeshTopology.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStaticCellLocator.h"
#include "vtkSmartPointer.h"

#include <cmath>

vtkStandardNewMacro(vtkIdealizedVesselSource);

namespace
{
using vesselmorph::SurfaceMesh;
using vesselmorph::Vec3;

/**
 * The bifurcation's surface: the zero level set (flying edges) of the lumen's signed distance
 * intersected with the half-spaces behind the three end planes, so the ends come out flat; the
 * triangles lying on an end plane become its cap, snapped onto the plane exactly.
 */
SurfaceMesh bifurcationSurface(const vesselmorph::VesselParameters& p)
{
  const auto ends = vesselmorph::bifurcationEnds(p);
  const double daughterRadius = p.radius * p.daughterRadiusRatio;
  const double h = 2.0 * 3.14159265358979323846 * daughterRadius / p.resolution;
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const auto& end : ends)
  {
    lo = lo.cwiseMin(end.point);
    hi = hi.cwiseMax(end.point);
  }
  lo -= Vec3::Constant(2.0 * p.radius);
  hi += Vec3::Constant(2.0 * p.radius);
  int dims[3];
  for (int k = 0; k < 3; ++k)
  {
    dims[k] = static_cast<int>(std::ceil((hi[k] - lo[k]) / h)) + 1;
  }
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(dims);
  grid->SetOrigin(lo.data());
  grid->SetSpacing(h, h, h);
  vtkNew<vtkDoubleArray> distance;
  distance->SetName("Distance");
  distance->SetNumberOfTuples(grid->GetNumberOfPoints());
  vtkSMPTools::For(0, grid->GetNumberOfPoints(), [&](vtkIdType begin, vtkIdType end) {
    double x[3];
    for (vtkIdType i = begin; i < end; ++i)
    {
      grid->GetPoint(i, x);
      const Vec3 point(x[0], x[1], x[2]);
      double d = vesselmorph::bifurcationDistance(p, point);
      for (const auto& cut : ends)
      {
        d = std::max(d, (point - cut.point).dot(cut.normal));
      }
      // Values near zero put contour points onto grid nodes and make zero-area triangles: keep
      // every node at least a fifth of a cell off the surface (moves the wall by at most h/5).
      distance->SetValue(i, std::abs(d) < 0.2 * h ? std::copysign(0.2 * h, d) : d);
    }
  });
  grid->GetPointData()->SetScalars(distance);

  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(grid);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkPolyData* surface = contour->GetOutput();

  std::vector<Vec3> points(surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    surface->GetPoint(i, points[i].data());
  }
  std::vector<vesselmorph::Triangle> triangles;
  vtkNew<vtkIdList> ids;
  surface->GetPolys()->InitTraversal();
  while (surface->GetPolys()->GetNextCell(ids))
  {
    triangles.push_back({ static_cast<std::uint32_t>(ids->GetId(0)), static_cast<std::uint32_t>(ids->GetId(1)),
      static_cast<std::uint32_t>(ids->GetId(2)) });
  }
  if (vesselmorph::signedVolume(points, triangles) < 0)
  {
    for (auto& tri : triangles)
    {
      std::swap(tri[1], tri[2]);
    }
  }
  // Caps: triangles on an end plane, facing out of it. Their points then go onto the plane.
  std::vector<int> faceIds(triangles.size(), 1);
  std::vector<int> capOf(points.size(), -1);
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    const auto& tri = triangles[t];
    const Vec3 n = (points[tri[1]] - points[tri[0]]).cross(points[tri[2]] - points[tri[0]]);
    for (size_t e = 0; e < ends.size(); ++e)
    {
      bool onPlane = n.normalized().dot(ends[e].normal) > 0.9;
      for (auto id : tri)
      {
        onPlane = onPlane && std::abs((points[id] - ends[e].point).dot(ends[e].normal)) < 0.3 * h;
      }
      if (onPlane)
      {
        faceIds[t] = 2 + static_cast<int>(e);
        for (auto id : tri)
        {
          capOf[id] = static_cast<int>(e);
        }
      }
    }
  }
  for (size_t i = 0; i < points.size(); ++i)
  {
    if (capOf[i] >= 0)
    {
      const auto& plane = ends[capOf[i]];
      points[i] -= (points[i] - plane.point).dot(plane.normal) * plane.normal;
    }
  }
  SurfaceMesh mesh;
  mesh.points = std::move(points);
  mesh.triangles = std::move(triangles);
  mesh.faceIds = std::move(faceIds);
  return mesh;
}

void fillSurface(const SurfaceMesh& mesh, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (size_t i = 0; i < mesh.points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), mesh.points[i].data());
  }
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(mesh.triangles.size()), 3 * mesh.triangles.size());
  vtkNew<vtkIntArray> faceIds;
  faceIds->SetName("ModelFaceID");
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    const vtkIdType tri[3] = { mesh.triangles[t][0], mesh.triangles[t][1], mesh.triangles[t][2] };
    polys->InsertNextCell(3, tri);
    faceIds->InsertNextValue(mesh.faceIds[t]);
  }
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetCellData()->AddArray(faceIds);
}

/**
 * Inside the junction the blended lumen has no closed-form radius: measure the distance from
 * each junction point to the nearest wall triangle.
 */
void measureJunctionRadius(vtkPolyData* surface, vesselmorph::IdealizedCenterline& c)
{
  vtkNew<vtkPolyData> wall;
  wall->SetPoints(surface->GetPoints());
  vtkNew<vtkCellArray> polys;
  auto* faces = vtkIntArray::SafeDownCast(surface->GetCellData()->GetArray("ModelFaceID"));
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < surface->GetNumberOfCells(); ++cell)
  {
    if (faces->GetValue(cell) == 1)
    {
      surface->GetCellPoints(cell, ids);
      polys->InsertNextCell(ids);
    }
  }
  wall->SetPolys(polys);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(wall);
  locator->BuildLocator();
  for (size_t i = 0; i < c.points.size(); ++i)
  {
    if (c.branchId[i] >= 0)
    {
      continue;
    }
    double closest[3], distance2;
    vtkIdType cell;
    int subId;
    locator->FindClosestPoint(c.points[i].data(), closest, cell, subId, distance2);
    c.radius[i] = std::sqrt(distance2);
  }
}

void fillCenterline(const vesselmorph::IdealizedCenterline& c, vtkPolyData* output)
{
  const auto n = static_cast<vtkIdType>(c.points.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  auto intArray = [n](const char* name, int components) {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(components);
    a->SetNumberOfTuples(n);
    return vtkSmartPointer<vtkIntArray>(a);
  };
  auto doubleArray = [n](const char* name) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfTuples(n);
    return vtkSmartPointer<vtkDoubleArray>(a);
  };
  auto branch = intArray("BranchId", 1), bifurcation = intArray("BifurcationId", 1);
  auto paths = intArray("CenterlineId", 2), node = intArray("GlobalNodeId", 1);
  auto path = doubleArray("Path"), radius = doubleArray("MaximumInscribedSphereRadius");
  auto area = doubleArray("CenterlineSectionArea");
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->SetPoint(i, c.points[i].data());
    branch->SetValue(i, c.branchId[i]);
    bifurcation->SetValue(i, c.bifurcationId[i]);
    paths->SetTypedComponent(i, 0, c.centerlineId[i][0]);
    paths->SetTypedComponent(i, 1, c.centerlineId[i][1]);
    node->SetValue(i, static_cast<int>(i));
    path->SetValue(i, c.path[i]);
    radius->SetValue(i, c.radius[i]);
    area->SetValue(i, 3.14159265358979323846 * c.radius[i] * c.radius[i]);
  }
  vtkNew<vtkCellArray> lines;
  for (const auto& line : c.lines)
  {
    const vtkIdType ids[2] = { line[0], line[1] };
    lines->InsertNextCell(2, ids);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  for (vtkDataArray* a : std::initializer_list<vtkDataArray*>{ branch, bifurcation, paths, node, path, radius, area })
  {
    output->GetPointData()->AddArray(a);
  }
}
}

vtkIdealizedVesselSource::vtkIdealizedVesselSource()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

int vtkIdealizedVesselSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* centerline = vtkPolyData::GetData(outputVector, 1);
  vesselmorph::VesselParameters p;
  p.shape = static_cast<vesselmorph::VesselShape>(this->Shape);
  p.radius = this->Radius;
  p.length = this->Length;
  p.bendAngle = this->BendAngle;
  p.daughterLength = this->DaughterLength;
  p.bifurcationAngle = this->BifurcationAngle;
  p.daughterRadiusRatio = this->DaughterRadiusRatio;
  p.resolution = this->Resolution;
  try
  {
    auto c = vesselmorph::idealizedCenterline(p);
    this->UpdateProgress(0.2);
    const SurfaceMesh mesh = p.shape == vesselmorph::VesselShape::Bifurcation
      ? bifurcationSurface(p)
      : vesselmorph::sweptTube(c, p.resolution);
    fillSurface(mesh, surface);
    if (p.shape == vesselmorph::VesselShape::Bifurcation)
    {
      measureJunctionRadius(surface, c);
    }
    fillCenterline(c, centerline);
  }
  catch (const vesselmorph::InputError& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

void vtkIdealizedVesselSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Shape: " << this->Shape << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "Length: " << this->Length << "\n";
  os << indent << "BendAngle: " << this->BendAngle << "\n";
  os << indent << "DaughterLength: " << this->DaughterLength << "\n";
  os << indent << "BifurcationAngle: " << this->BifurcationAngle << "\n";
  os << indent << "DaughterRadiusRatio: " << this->DaughterRadiusRatio << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
}
