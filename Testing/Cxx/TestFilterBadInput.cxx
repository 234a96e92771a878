// Bad input to the VTK filters: each case fails the request with a clear message, leaves the
// outputs empty and the inputs untouched.
#include "vtkAneurysmFilter.h"
#include "vtkIdealizedVesselSource.h"
#include "vtkStenosisFilter.h"
#include "vtkTortuosityFilter.h"
#include "vtkVesselModelFilter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

namespace
{
/** Collects the error and warning messages an algorithm reports. */
class MessageCatcher : public vtkCommand
{
public:
  static MessageCatcher* New() { return new MessageCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    Messages += static_cast<const char*>(data);
    Messages += "\n";
  }
  std::string Messages;
};

/** FNV-1a over the points and every point/cell array of a data set. */
std::uint64_t fingerprint(vtkPolyData* data)
{
  std::uint64_t hash = 1469598103934665603ull;
  auto mix = [&](const void* bytes, size_t count) {
    const auto* p = static_cast<const unsigned char*>(bytes);
    for (size_t i = 0; i < count; ++i)
    {
      hash = (hash ^ p[i]) * 1099511628211ull;
    }
  };
  auto mixArray = [&](vtkDataArray* a) {
    if (a)
    {
      mix(a->GetVoidPointer(0), static_cast<size_t>(a->GetDataSize()) * a->GetDataTypeSize());
    }
  };
  if (data->GetPoints())
  {
    mixArray(data->GetPoints()->GetData());
  }
  for (int i = 0; i < data->GetPointData()->GetNumberOfArrays(); ++i)
  {
    mixArray(data->GetPointData()->GetArray(i));
  }
  for (int i = 0; i < data->GetCellData()->GetNumberOfArrays(); ++i)
  {
    mixArray(data->GetCellData()->GetArray(i));
  }
  return hash;
}

struct Vessel
{
  vtkSmartPointer<vtkPolyData> surface = vtkSmartPointer<vtkPolyData>::New();
  vtkSmartPointer<vtkPolyData> centerlines = vtkSmartPointer<vtkPolyData>::New();
};

Vessel straightVessel()
{
  vtkNew<vtkIdealizedVesselSource> source;
  source->SetLength(12.0);
  source->SetResolution(24);
  source->Update();
  Vessel v;
  v.surface->DeepCopy(source->GetOutput(0));
  v.centerlines->DeepCopy(source->GetOutputDataObject(1));
  return v;
}

/**
 * Runs the filter on (surface, centerlines): expects failure, a message containing `expected`,
 * empty outputs and untouched inputs.
 */
void expectRefusal(vtkPolyDataAlgorithm* filter, vtkPolyData* surface, vtkPolyData* centerlines,
  const std::string& expected)
{
  vtkNew<MessageCatcher> catcher;
  filter->AddObserver(vtkCommand::ErrorEvent, catcher);
  const auto before = std::make_pair(fingerprint(surface), fingerprint(centerlines));
  filter->SetInputData(0, surface);
  filter->SetInputData(1, centerlines);
  filter->Update();
  EXPECT_NE(catcher->Messages.find(expected), std::string::npos)
    << "expected a message with \"" << expected << "\", got: " << catcher->Messages;
  EXPECT_EQ(filter->GetOutput(0)->GetNumberOfPoints(), 0);
  EXPECT_EQ(std::make_pair(fingerprint(surface), fingerprint(centerlines)), before) << "an input was modified";
}

vtkSmartPointer<vtkStenosisFilter> stenosis()
{
  auto f = vtkSmartPointer<vtkStenosisFilter>::New();
  f->SetCenter(0, 0, 6);
  return f;
}
}

TEST(BadInput, EmptySurface)
{
  auto v = straightVessel();
  vtkNew<vtkPolyData> empty;
  expectRefusal(stenosis(), empty, v.centerlines, "surface is empty");
}

TEST(BadInput, LinesWhereASurfaceIsExpected)
{
  auto v = straightVessel();
  expectRefusal(stenosis(), v.centerlines, v.centerlines, "no points or no polygons");
}

TEST(BadInput, NaNSurfacePoint)
{
  auto v = straightVessel();
  v.surface->GetPoints()->SetPoint(5, std::nan(""), 0.0, 0.0);
  expectRefusal(stenosis(), v.surface, v.centerlines, "surface point 5 is not finite");
}

TEST(BadInput, PolygonWithAPointIdOutOfRange)
{
  auto v = straightVessel();
  vtkIdType cell[3] = { 0, 1, v.surface->GetNumberOfPoints() + 7 };
  v.surface->GetPolys()->ReplaceCellAtId(3, 3, cell);
  expectRefusal(stenosis(), v.surface, v.centerlines,
    "polygon 3 refers to point " + std::to_string(v.surface->GetNumberOfPoints() + 7));
}

TEST(BadInput, CenterlineWithOnePoint)
{
  auto v = straightVessel();
  vtkNew<vtkPolyData> single;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 6);
  single->SetPoints(points);
  vtkNew<vtkCellArray> verts;
  verts->InsertNextCell(1);
  verts->InsertCellPoint(0);
  single->SetVerts(verts);
  expectRefusal(stenosis(), v.surface, single, "no line or polyline cells");
}

TEST(BadInput, DisconnectedCenterlinePieces)
{
  auto v = straightVessel();
  // A second, far-away piece of centerline.
  vtkNew<vtkPolyData> two;
  two->DeepCopy(v.centerlines);
  const vtkIdType n = two->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    two->GetPoint(i, x);
    two->GetPoints()->InsertNextPoint(x[0] + 50.0, x[1], x[2]);
  }
  for (int a = 0; a < two->GetPointData()->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = two->GetPointData()->GetArray(a);
    for (vtkIdType i = 0; i < n; ++i)
    {
      array->InsertNextTuple(array->GetTuple(i));
    }
  }
  for (vtkIdType i = 1; i < n; ++i)
  {
    const vtkIdType line[2] = { n + i - 1, n + i };
    two->GetLines()->InsertNextCell(2, line);
  }
  expectRefusal(stenosis(), v.surface, two, "not connected");
}

TEST(BadInput, NegativeRadius)
{
  auto v = straightVessel();
  v.centerlines->GetPointData()->GetArray("MaximumInscribedSphereRadius")->SetComponent(3, 0, -0.5);
  expectRefusal(stenosis(), v.surface, v.centerlines, "radius at point 3 is -0.5");
}

TEST(BadInput, MillimetresVersusCentimetres)
{
  auto v = straightVessel();
  vtkDataArray* radius = v.centerlines->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  for (vtkIdType i = 0; i < radius->GetNumberOfTuples(); ++i)
  {
    radius->SetComponent(i, 0, 0.1 * radius->GetComponent(i, 0)); // radius in cm, surface in mm
  }
  expectRefusal(stenosis(), v.surface, v.centerlines, "mm versus cm");
}

TEST(BadInput, CenterlineOutsideTheSurface)
{
  auto v = straightVessel();
  for (vtkIdType i = 0; i < v.centerlines->GetNumberOfPoints(); ++i)
  {
    double x[3];
    v.centerlines->GetPoint(i, x);
    v.centerlines->GetPoints()->SetPoint(i, x[0] + 6.0, x[1], x[2]);
  }
  auto f = stenosis();
  f->SetCenter(6, 0, 6);
  expectRefusal(f, v.surface, v.centerlines, "do not lie inside this surface");
}

TEST(BadInput, StenosisParameters)
{
  auto v = straightVessel();
  auto full = stenosis();
  full->SetAreaReduction(100.0);
  expectRefusal(full, v.surface, v.centerlines, "AreaReduction must be in [0, 100)");
  auto narrow = stenosis();
  narrow->SetWidth(-1.0);
  expectRefusal(narrow, v.surface, v.centerlines, "Width (sigma) must be positive");
  auto far = stenosis();
  far->SetCenter(40, 0, 6);
  expectRefusal(far, v.surface, v.centerlines, "more than three lumen radii");
}

TEST(BadInput, AneurysmParameters)
{
  auto v = straightVessel();
  vtkNew<vtkAneurysmFilter> zero;
  zero->SetCenter(0, 0, 6);
  zero->SetRadius(0.0);
  expectRefusal(zero, v.surface, v.centerlines, "Radius (of the sphere of influence) must be positive");
  vtkNew<vtkAneurysmFilter> inside;
  inside->SetCenter(0, 0, 6);
  inside->SetRadius(0.5);
  expectRefusal(inside, v.surface, v.centerlines, "no wall vertex lies within Radius");
}

TEST(BadInput, TortuosityParameters)
{
  auto v = straightVessel();
  vtkNew<vtkTortuosityFilter> stiff;
  stiff->SetHandlePosition(0, 0, 6);
  stiff->SetStiffness(2.0);
  expectRefusal(stiff, v.surface, v.centerlines, "Stiffness must be in (0, 1]");
  vtkNew<vtkTortuosityFilter> steps;
  steps->SetHandlePosition(0, 0, 6);
  steps->SetNumberOfSteps(0);
  expectRefusal(steps, v.surface, v.centerlines, "NumberOfSteps must be at least 1");
  vtkNew<vtkTortuosityFilter> nan;
  nan->SetHandlePosition(0, 0, 6);
  nan->SetTargetPosition(std::nan(""), 0, 6);
  expectRefusal(nan, v.surface, v.centerlines, "non-finite position");
  vtkNew<vtkTortuosityFilter> far;
  far->SetHandlePosition(30, 0, 6);
  expectRefusal(far, v.surface, v.centerlines, "grab the vessel on or near its centerline");
  vtkNew<vtkTortuosityFilter> pinned;
  pinned->SetHandlePosition(0, 0, 0);
  expectRefusal(pinned, v.surface, v.centerlines, "is on pinned control point");
  vtkNew<vtkTortuosityFilter> everything;
  everything->SetHandlePosition(0, 0, 6);
  for (int id = 0; id < 40; ++id)
  {
    everything->AddPinnedPointId(id);
  }
  expectRefusal(everything, v.surface, v.centerlines, "does not exist");
}

TEST(BadInput, RadiusMeasuredWhenTheArrayIsMissing)
{
  // Not an error: without a radius array the radius comes from the surface.
  auto v = straightVessel();
  v.centerlines->GetPointData()->RemoveArray("MaximumInscribedSphereRadius");
  const auto before = fingerprint(v.surface);
  auto f = stenosis();
  f->SetInputData(0, v.surface);
  f->SetInputData(1, v.centerlines);
  f->SetAreaReduction(75.0);
  f->Update();
  ASSERT_EQ(f->GetOutput(0)->GetNumberOfPoints(), v.surface->GetNumberOfPoints());
  vtkDataArray* radius = f->GetCenterlinesOutput()->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  ASSERT_NE(radius, nullptr);
  // At the centre the measured radius (the inscribed 24-gon's, about 0.99) is halved.
  double smallest = 1e9;
  for (vtkIdType i = 0; i < radius->GetNumberOfTuples(); ++i)
  {
    smallest = std::min(smallest, radius->GetComponent(i, 0));
  }
  EXPECT_NEAR(smallest, 0.5 * std::cos(3.14159265358979 / 24), 0.02);
  EXPECT_EQ(fingerprint(v.surface), before);
}
