// vesselmorph-bench: times the shape tools against vtkWarpVector moving the same surface by a
// precomputed displacement (one pass over the points), in one run, and prints Markdown tables of
// medians and ratios: the tools per size on straight tubes and on the real models of the shared
// data subdivided, 2 threads against 1 (STDThread backend), and the peak resident memory of a
// Tortuosity update, measured in a fresh process.
// Usage: vesselmorph-bench [repetitions] [largest size in vertices]
#include "vtkAlgorithmOutput.h"
#include "vtkAneurysmFilter.h"
#include "vtkIdealizedVesselSource.h"
#include "vtkReparseSafeXMLPolyDataReader.h"
#include "vtkStenosisFilter.h"
#include "vtkTortuosityFilter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkLinearSubdivisionFilter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSTLReader.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkWarpVector.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace
{
double seconds(const std::function<void()>& work)
{
  const auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

/** A field of /proc/self/status in KiB (VmRSS, VmHWM). */
long statusKiB(const char* field)
{
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key)
  {
    if (key == field)
    {
      long kib = -1;
      status >> kib;
      return kib;
    }
    status.ignore(1 << 12, '\n');
  }
  return -1;
}

/**
 * A straight tube of radius 1 and length 20: its surface with about `target` vertices
 * (m^2 * 20 / (2 pi)), its centerline as a 32-around tube's (a point every 0.2 radii), since real
 * centerlines keep their spacing whatever the resolution of the surface meshed around them.
 */
struct Vessel
{
  explicit Vessel(double target)
  {
    for (vtkIdealizedVesselSource* source : { Surface.Get(), Centerline.Get() })
    {
      source->SetLength(20.0);
    }
    Surface->SetResolution(static_cast<int>(std::lround(std::sqrt(target * 2.0 * 3.14159265358979 / 20.0))));
    Centerline->SetResolution(32);
    Surface->Update();
    Centerline->Update();
  }
  vtkAlgorithmOutput* surfacePort() { return Surface->GetOutputPort(0); }
  vtkAlgorithmOutput* centerlinePort() { return Centerline->GetOutputPort(1); }
  vtkPolyData* surface() { return Surface->GetOutput(0); }
  vtkDataSet* centerline() { return vtkDataSet::SafeDownCast(Centerline->GetOutputDataObject(1)); }

  vtkNew<vtkIdealizedVesselSource> Surface;
  vtkNew<vtkIdealizedVesselSource> Centerline;
};

/** Where the tools act on a vessel, in its own units. */
struct Placement
{
  std::array<double, 3> center{ 0, 0, 10 }; // of the stenosis and the aneurysm, on the centerline
  double radius = 1.0;                       // the lumen radius there
  std::array<double, 3> handle{ 0, 0, 10 }; // a control point the Tortuosity may drag
  std::array<double, 3> side{ 1, 0, 0 };    // a unit direction across the vessel at the handle
};

/** The three tools on one vessel, run once (model built), and the warp baseline. */
struct Tools
{
  Tools(vtkAlgorithmOutput* surfacePort, vtkAlgorithmOutput* centerlinePort, const Placement& where)
    : Where(where)
  {
    for (vtkVesselMorphFilter* tool : { static_cast<vtkVesselMorphFilter*>(Stenosis),
           static_cast<vtkVesselMorphFilter*>(Aneurysm), static_cast<vtkVesselMorphFilter*>(Tortuosity) })
    {
      tool->SetInputConnection(0, surfacePort);
      tool->SetInputConnection(1, centerlinePort);
    }
    Stenosis->SetCenter(where.center.data());
    Stenosis->SetWidth(2.0 * where.radius);
    Stenosis->Update();
    Aneurysm->SetCenter(where.center.data());
    Aneurysm->SetRadius(3.0 * where.radius);
    Aneurysm->Update();
    Tortuosity->SetHandlePosition(where.handle.data());
    Tortuosity->SetNumberOfSteps(100);
    tortuosity(0);

    // The baseline: the stenosis's displacement, precomputed, applied by vtkWarpVector.
    vtkPolyData* surface = vtkPolyData::SafeDownCast(surfacePort->GetProducer()->GetOutputDataObject(0));
    const vtkIdType n = surface->GetNumberOfPoints();
    vtkNew<vtkPolyData> displaced;
    displaced->ShallowCopy(surface);
    vtkNew<vtkDoubleArray> displacement;
    displacement->SetName("Displacement");
    displacement->SetNumberOfComponents(3);
    displacement->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double a[3], b[3];
      surface->GetPoint(i, a);
      Stenosis->GetOutput(0)->GetPoint(i, b);
      displacement->SetTuple3(i, b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    }
    displaced->GetPointData()->SetVectors(displacement);
    Warp->SetInputData(displaced);
    Warp->Update();
  }

  // Each changes one parameter (to a new value for each r >= 1) and updates.
  void warp(int r) { Warp->SetScaleFactor(1.0 + 1e-6 * r), Warp->Update(); }
  void stenosis(int r) { Stenosis->SetAreaReduction(40.0 + 0.1 * r), Stenosis->Update(); }
  void aneurysm(int r) { Aneurysm->SetHeight((0.5 + 0.01 * r) * Where.radius), Aneurysm->Update(); }
  void tortuosity(int r)
  {
    // One and a half radii across the vessel, and a little along for each r.
    const auto& h = Where.handle;
    const auto& d = Where.side;
    const double across = 1.5 * Where.radius, along = 0.01 * r * Where.radius;
    Tortuosity->SetTargetPosition(h[0] + across * d[0], h[1] + across * d[1] + along, h[2] + across * d[2]);
    Tortuosity->Update();
  }
  /** A new Stenosis filter's first update: tree, binding and morph. */
  void firstRun()
  {
    Fresh = vtkSmartPointer<vtkStenosisFilter>::New();
    Fresh->SetInputConnection(0, Stenosis->GetInputConnection(0, 0));
    Fresh->SetInputConnection(1, Stenosis->GetInputConnection(1, 0));
    Fresh->SetCenter(Where.center.data());
    Fresh->SetWidth(2.0 * Where.radius);
    Fresh->Update();
  }

  Placement Where;
  vtkNew<vtkStenosisFilter> Stenosis;
  vtkNew<vtkAneurysmFilter> Aneurysm;
  vtkNew<vtkTortuosityFilter> Tortuosity;
  vtkSmartPointer<vtkStenosisFilter> Fresh; // the last first run's
  vtkNew<vtkWarpVector> Warp;
};

/** One row's median times (seconds), by column. */
struct RowTimes
{
  double vertices;
  std::array<double, 5> seconds; // warp, stenosis, aneurysm, tortuosity, first run
};

/** Medians of each update and their ratios to the warp's, as a Markdown table row after `label`. */
RowTimes timeRow(const std::string& label, vtkIdType vertices, Tools& tools, int repetitions)
{
  std::vector<double> tWarp, tStenosis, tAneurysm, tTortuosity, tFirst;
  for (int r = 1; r <= repetitions; ++r)
  {
    tWarp.push_back(seconds([&] { tools.warp(r); }));
    tStenosis.push_back(seconds([&] { tools.stenosis(r); }));
    tAneurysm.push_back(seconds([&] { tools.aneurysm(r); }));
    tTortuosity.push_back(seconds([&] { tools.tortuosity(r); }));
    tools.Fresh = nullptr; // (freeing the previous model is not part of a first run)
    tFirst.push_back(seconds([&] { tools.firstRun(); }));
  }
  const double base = median(tWarp);
  std::printf("| %s%lld | %.1f | %.1f ms (%.1fx) | %.1f ms (%.1fx) | %.1f ms (%.1fx) | %.1f ms (%.1fx) |\n",
    label.c_str(), static_cast<long long>(vertices), 1e3 * base, 1e3 * median(tStenosis), median(tStenosis) / base,
    1e3 * median(tAneurysm), median(tAneurysm) / base, 1e3 * median(tTortuosity), median(tTortuosity) / base,
    1e3 * median(tFirst), median(tFirst) / base);
  std::fflush(stdout);
  return { static_cast<double>(vertices),
    { base, median(tStenosis), median(tAneurysm), median(tTortuosity), median(tFirst) } };
}

/**
 * How each column's time grows with the vertex count over one series of sizes: the slope of
 * the least-squares line through log time against log vertices (1: linear).
 */
void printSlopes(const std::string& label, const std::vector<RowTimes>& rows)
{
  if (rows.size() < 2)
  {
    return;
  }
  std::printf("%s, %.0fk to %.0fk vertices, log-log slope:", label.c_str(), rows.front().vertices / 1e3,
    rows.back().vertices / 1e3);
  const char* const names[] = { "warp", "stenosis", "aneurysm", "tortuosity", "first run" };
  for (size_t column = 0; column < 5; ++column)
  {
    double meanX = 0.0, meanY = 0.0;
    for (const auto& row : rows)
    {
      meanX += std::log(row.vertices) / rows.size();
      meanY += std::log(row.seconds[column]) / rows.size();
    }
    double xy = 0.0, xx = 0.0;
    for (const auto& row : rows)
    {
      const double x = std::log(row.vertices) - meanX;
      xy += x * (std::log(row.seconds[column]) - meanY);
      xx += x * x;
    }
    std::printf("%s %s %.2f", column > 0 ? "," : "", names[column], xy / xx);
  }
  std::printf("\n");
  std::fflush(stdout);
}

const char* const ToolColumns = "warp baseline (ms) | stenosis | aneurysm | tortuosity (100 steps) | first run (binding) |";

void toolsBySize(int repetitions, double largest)
{
  std::printf("SMP backend %s, %d threads; median of %d runs\n\n", vtkSMPTools::GetBackend(),
    vtkSMPTools::GetEstimatedNumberOfThreads(), repetitions);
  std::printf("| vertices | %s\n|---:|---:|---:|---:|---:|---:|\n", ToolColumns);
  std::vector<RowTimes> rows;
  for (double target : { 1.0e5, 5.0e5, 1.0e6, 2.0e6 })
  {
    if (target > largest)
    {
      break;
    }
    Vessel vessel(target);
    const vtkIdType n = vessel.surface()->GetNumberOfPoints();
    Tools tools(vessel.surfacePort(), vessel.centerlinePort(), Placement());
    rows.push_back(timeRow("", n, tools, repetitions));
  }
  std::printf("\n");
  printSlopes("Tubes", rows);
}

/** A surface or centerline file of the shared data, by its extension. */
vtkSmartPointer<vtkAlgorithm> reader(const std::filesystem::path& path)
{
  const std::string extension = path.extension().string();
  if (extension == ".vtp")
  {
    auto xml = vtkSmartPointer<vtkReparseSafeXMLPolyDataReader>::New();
    xml->SetFileName(path.c_str());
    return xml;
  }
  if (extension == ".stl")
  {
    auto stl = vtkSmartPointer<vtkSTLReader>::New();
    stl->SetFileName(path.c_str());
    return stl;
  }
  auto legacy = vtkSmartPointer<vtkGenericDataObjectReader>::New(); // (any data set type)
  legacy->SetFileName(path.c_str());
  return legacy;
}

/**
 * Where the tools act on a real model: a third of the way through its centerline points, the
 * radius the Stenosis reports there, and the free Tortuosity control point nearest to the first
 * centerline point from a third to three quarters of the way that the Tortuosity accepts.
 */
bool place(vtkAlgorithmOutput* surfacePort, vtkAlgorithmOutput* centerlinePort, Placement& where)
{
  vtkPointSet* lines = vtkPointSet::SafeDownCast(centerlinePort->GetProducer()->GetOutputDataObject(0));
  const vtkIdType n = lines ? lines->GetNumberOfPoints() : 0;
  if (n < 3)
  {
    return false;
  }
  lines->GetPoint(n / 3, where.center.data());
  vtkNew<vtkStenosisFilter> probe;
  probe->SetInputConnection(0, surfacePort);
  probe->SetInputConnection(1, centerlinePort);
  probe->SetCenter(where.center.data());
  probe->Update();
  // (the output's radius array keeps the input's name: Radius for 3D Slicer's centerlines)
  vtkPointData* values = probe->GetCenterlinesOutput() ? probe->GetCenterlinesOutput()->GetPointData() : nullptr;
  vtkDataArray* radius = !values ? nullptr
    : values->GetArray("MaximumInscribedSphereRadius") ? values->GetArray("MaximumInscribedSphereRadius")
                                                       : values->GetArray("Radius");
  if (!radius)
  {
    return false;
  }
  where.radius = radius->GetComponent(n / 3, 0);
  vtkNew<vtkTortuosityFilter> tortuosity;
  tortuosity->SetInputConnection(0, surfacePort);
  tortuosity->SetInputConnection(1, centerlinePort);
  vtkDoubleArray* info = tortuosity->GetControlPointInformation();
  for (int k = 0; k < 15 && info->GetNumberOfTuples() == 0; ++k)
  {
    double handle[3];
    lines->GetPoint(static_cast<vtkIdType>((1.0 / 3.0 + k * (0.75 - 1.0 / 3.0) / 14.0) * (n - 1)), handle);
    tortuosity->SetHandlePosition(handle);
    tortuosity->SetTargetPosition(handle);
    tortuosity->Update(); // refused (silently here) while the handle is on a pinned point
  }
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d handle(tortuosity->GetHandlePosition()), along = Eigen::Vector3d::UnitZ();
  for (vtkIdType i = 0; i < info->GetNumberOfTuples(); ++i)
  {
    double tuple[8];
    info->GetTuple(i, tuple);
    const Eigen::Vector3d rest(tuple[0], tuple[1], tuple[2]);
    if (tuple[6] != 1 /* pinned */ && tuple[7] >= 0 && (rest - handle).norm() < best)
    {
      best = (rest - handle).norm();
      std::copy(tuple, tuple + 3, where.handle.begin());
      double parent[8];
      info->GetTuple(static_cast<vtkIdType>(tuple[7]), parent);
      along = rest - Eigen::Vector3d(parent[0], parent[1], parent[2]);
    }
  }
  const Eigen::Vector3d side =
    along.cross(std::abs(along.normalized().z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX()).normalized();
  std::copy(side.data(), side.data() + 3, where.side.begin());
  return std::isfinite(best);
}

/**
 * The real models of the shared data (VESSELMORPH_SHARED_DATA, else ../shared/data), each
 * subdivided (vtkLinearSubdivisionFilter: the same shape, 4 triangles for 1 per level) to the
 * levels between 50k and `largest` vertices.
 */
void realModels(int repetitions, double largest)
{
  const char* root = std::getenv("VESSELMORPH_SHARED_DATA");
  const std::filesystem::path models = std::filesystem::path(root ? root : "../shared/data") / "models";
  const std::vector<std::array<const char*, 3>> cases = {
    { "SimVascular aorto-iliac demo", "sv_demo_aortoiliac/model_surface.vtp", "sv_demo_aortoiliac/centerlines.vtp" },
    { "VMR 0003 aortic arch", "vmr0003_aortic_arch/svprojects_0003_H_AO_SVD_Models_0065_1001.vtp",
      "vmr0003_aortic_arch/svprojects_0003_H_AO_SVD_Models_0065_1001_slicer.vtp" },
    { "VMTK aorta", "vmtk_aorta/aorta-surface.vtp", "vmtk_aorta/aorta-centerline.vtp" },
    { "coronary phantom", "coronary_phantom/coronary-phantom-surface.stl",
      "coronary_phantom/coronary-phantom-centerlines.vtk" },
  };
  std::printf("\nReal models (%s), subdivided; same columns, median of %d runs\n\n", models.c_str(), repetitions);
  std::printf("| model | vertices | %s\n|---|---:|---:|---:|---:|---:|---:|\n", ToolColumns);
  std::vector<std::pair<std::string, std::vector<RowTimes>>> series;
  for (const auto& [name, surfaceFile, centerlineFile] : cases)
  {
    if (!std::filesystem::exists(models / surfaceFile) || !std::filesystem::exists(models / centerlineFile))
    {
      std::printf("| %s | (not found) | | | | | |\n", name);
      continue;
    }
    auto surface = reader(models / surfaceFile);
    auto centerlines = reader(models / centerlineFile);
    surface->Update();
    centerlines->Update();
    const vtkIdType original = vtkDataSet::SafeDownCast(surface->GetOutputDataObject(0))->GetNumberOfPoints();
    Placement where;
    if (!place(surface->GetOutputPort(), centerlines->GetOutputPort(), where))
    {
      std::printf("| %s | (no placement for the tools) | | | | | |\n", name);
      continue;
    }
    series.push_back({ name, {} });
    for (int level = 1; level <= 6; ++level)
    {
      const double estimate = original * std::pow(4.0, level);
      if (estimate < 5.0e4)
      {
        continue;
      }
      if (estimate > 1.25 * largest)
      {
        break;
      }
      vtkNew<vtkLinearSubdivisionFilter> subdivide;
      subdivide->SetInputConnection(surface->GetOutputPort());
      subdivide->SetNumberOfSubdivisions(level);
      subdivide->Update();
      Tools tools(subdivide->GetOutputPort(), centerlines->GetOutputPort(), where);
      series.back().second.push_back(
        timeRow(std::string(name) + " | ", subdivide->GetOutput()->GetNumberOfPoints(), tools, repetitions));
    }
  }
  std::printf("\n");
  for (const auto& [name, rows] : series)
  {
    printSlopes(name, rows);
  }
}

/** Updates with the STDThread backend on 1 and on 2 threads, alternating, on one vessel. */
void threadSpeedup(int repetitions, double size)
{
  if (!vtkSMPTools::SetBackend("STDThread"))
  {
    std::printf("\n(no STDThread backend in this VTK: thread speedup not measured)\n");
    return;
  }
  Vessel vessel(size);
  Tools tools(vessel.surfacePort(), vessel.centerlinePort(), Placement());
  const std::vector<std::pair<const char*, std::function<void(int)>>> cases = {
    { "warp baseline", [&](int r) { tools.warp(r); } },
    { "stenosis", [&](int r) { tools.stenosis(r); } },
    { "aneurysm", [&](int r) { tools.aneurysm(r); } },
    { "tortuosity (100 steps)", [&](int r) { tools.tortuosity(r); } },
    { "first run (binding)", [&](int) { tools.firstRun(); } },
  };
  std::printf("\nSTDThread backend, %lld vertices; median of %d runs\n\n",
    static_cast<long long>(vessel.surface()->GetNumberOfPoints()), repetitions);
  std::printf("| update | 1 thread (ms) | 2 threads (ms) | speedup |\n|---|---:|---:|---:|\n");
  for (const auto& [name, update] : cases)
  {
    std::vector<double> one, two;
    for (int r = 0; r < repetitions; ++r)
    {
      for (int threads : { 1, 2 })
      {
        vtkSMPTools::Initialize(threads);
        tools.Fresh = nullptr; // (freeing the last first run's model is not part of the next)
        (threads == 1 ? one : two).push_back(seconds([&] { update(2 * r + threads); }));
      }
    }
    std::printf("| %s | %.1f | %.1f | %.2fx |\n", name, 1e3 * median(one), 1e3 * median(two), median(one) / median(two));
    std::fflush(stdout);
  }
}

/** Bytes of the distinct arrays (points, cells, point and cell data) of the data sets. */
double distinctBytes(std::initializer_list<vtkDataSet*> datasets)
{
  std::set<vtkObject*> seen;
  double kib = 0.0;
  auto add = [&](vtkObject* object, unsigned long size) {
    if (object && seen.insert(object).second)
    {
      kib += size;
    }
  };
  for (vtkDataSet* data : datasets)
  {
    if (auto* points = vtkPointSet::SafeDownCast(data); points && points->GetPoints())
    {
      add(points->GetPoints()->GetData(), points->GetPoints()->GetData()->GetActualMemorySize());
    }
    if (auto* poly = vtkPolyData::SafeDownCast(data))
    {
      for (vtkCellArray* cells : { poly->GetVerts(), poly->GetLines(), poly->GetPolys(), poly->GetStrips() })
      {
        add(cells, cells ? cells->GetActualMemorySize() : 0);
      }
    }
    for (vtkFieldData* fields : { static_cast<vtkFieldData*>(data->GetPointData()),
           static_cast<vtkFieldData*>(data->GetCellData()) })
    {
      for (int a = 0; a < fields->GetNumberOfArrays(); ++a)
      {
        vtkAbstractArray* array = fields->GetAbstractArray(a);
        add(array, array->GetActualMemorySize());
      }
    }
  }
  return 1024.0 * kib;
}

/**
 * In this (fresh) process: builds the input, resets the peak, runs a Tortuosity filter's first
 * update (model and binding) and a drag change, and prints
 * "resident-before-input-KiB peak-KiB input-bytes output-bytes".
 */
int peakMemoryChild(double size)
{
  const long before = statusKiB("VmRSS:");
  Vessel vessel(size);
  {
    std::ofstream clear("/proc/self/clear_refs");
    clear << "5"; // resets VmHWM to the current resident size
  }
  vtkNew<vtkTortuosityFilter> tortuosity;
  tortuosity->SetInputConnection(0, vessel.surfacePort());
  tortuosity->SetInputConnection(1, vessel.centerlinePort());
  tortuosity->SetHandlePosition(0, 0, 10);
  tortuosity->SetNumberOfSteps(100);
  tortuosity->SetTargetPosition(3, 0, 10);
  tortuosity->Update();
  tortuosity->SetTargetPosition(3, 0.5, 10);
  tortuosity->Update();
  const long peak = statusKiB("VmHWM:");
  const double input = distinctBytes({ vessel.surface(), vessel.centerline() });
  const double all = distinctBytes({ vessel.surface(), vessel.centerline(), tortuosity->GetOutput(0),
    tortuosity->GetCenterlinesOutput() });
  std::printf("%ld %ld %.0f %.0f\n", before, peak, input, all - input);
  return 0;
}

/** The peak resident memory of a Tortuosity update, in a fresh process of this program. */
void peakMemory(const std::string& self, double size)
{
  const std::string command = "\"" + self + "\" --peak-memory " + std::to_string(size);
  FILE* child = popen(command.c_str(), "r");
  long before = 0, peak = 0;
  double input = 0, output = 0;
  const bool read = child && std::fscanf(child, "%ld %ld %lf %lf", &before, &peak, &input, &output) == 4;
  if (child)
  {
    pclose(child);
  }
  if (!read)
  {
    std::printf("\n(peak memory not measured: the child process failed)\n");
    return;
  }
  const double used = 1024.0 * (peak - before), data = input + output;
  std::printf("\nPeak resident memory of a Tortuosity first run + drag update, %.0fk vertices (fresh process):\n"
              "%.0f MiB above the process before the input (%.0f MiB input + %.0f MiB new output arrays): "
              "%.2fx the bytes of input plus output\n",
    size / 1e3, used / 1048576.0, input / 1048576.0, output / 1048576.0, used / data);
}
}

int main(int argc, char* argv[])
{
  if (argc == 3 && std::strcmp(argv[1], "--peak-memory") == 0)
  {
    return peakMemoryChild(std::atof(argv[2]));
  }
  // The tools still check every output (folded triangles, quality) but print nothing while timed.
  vtkObject::GlobalWarningDisplayOff();
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const double largest = argc > 2 ? std::atof(argv[2]) : 2.0e6;
  toolsBySize(repetitions, largest);
  realModels(repetitions, largest);
  threadSpeedup(repetitions, std::min(largest, 1.0e6));
  peakMemory(std::filesystem::read_symlink("/proc/self/exe").string(), std::min(largest, 2.0e6));
  return 0;
}
