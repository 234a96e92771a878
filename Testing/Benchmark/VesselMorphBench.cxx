// vesselmorph-bench: times the shape tools against vtkWarpVector moving the same surface by a
// precomputed displacement (one pass over the points), in one run, and prints Markdown tables of
// medians and ratios: the tools per size, 2 threads against 1 (STDThread backend), and the peak
// resident memory of a Tortuosity update, each measured in a fresh process.
// Usage: vesselmorph-bench [repetitions] [largest size in vertices]
#include "vtkAneurysmFilter.h"
#include "vtkIdealizedVesselSource.h"
#include "vtkStenosisFilter.h"
#include "vtkTortuosityFilter.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkWarpVector.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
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

/** The three tools on one vessel, run once (model built), and the warp baseline. */
struct Tools
{
  explicit Tools(Vessel& vessel)
  {
    for (vtkVesselMorphFilter* tool : { static_cast<vtkVesselMorphFilter*>(Stenosis),
           static_cast<vtkVesselMorphFilter*>(Aneurysm), static_cast<vtkVesselMorphFilter*>(Tortuosity) })
    {
      tool->SetInputConnection(0, vessel.surfacePort());
      tool->SetInputConnection(1, vessel.centerlinePort());
    }
    Stenosis->SetCenter(0, 0, 10);
    Stenosis->SetWidth(2.0);
    Stenosis->Update();
    Aneurysm->SetCenter(0, 0, 10);
    Aneurysm->SetRadius(3.0);
    Aneurysm->Update();
    Tortuosity->SetHandlePosition(0, 0, 10);
    Tortuosity->SetNumberOfSteps(100);
    Tortuosity->SetTargetPosition(3, 0, 10);
    Tortuosity->Update();

    // The baseline: the stenosis's displacement, precomputed, applied by vtkWarpVector.
    vtkPolyData* surface = vessel.surface();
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
  void aneurysm(int r) { Aneurysm->SetHeight(0.5 + 0.01 * r), Aneurysm->Update(); }
  void tortuosity(int r) { Tortuosity->SetTargetPosition(3, 0.01 * r, 10), Tortuosity->Update(); }

  vtkNew<vtkStenosisFilter> Stenosis;
  vtkNew<vtkAneurysmFilter> Aneurysm;
  vtkNew<vtkTortuosityFilter> Tortuosity;
  vtkNew<vtkWarpVector> Warp;
};

void toolsBySize(int repetitions, double largest)
{
  std::printf("SMP backend %s, %d threads; median of %d runs\n\n", vtkSMPTools::GetBackend(),
    vtkSMPTools::GetEstimatedNumberOfThreads(), repetitions);
  std::printf("| vertices | warp baseline (ms) | stenosis | aneurysm | tortuosity (100 steps) | first run (binding) |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|\n");
  std::vector<std::pair<double, double>> sizeTime;
  for (double target : { 1.0e5, 5.0e5, 1.0e6, 2.0e6 })
  {
    if (target > largest)
    {
      break;
    }
    Vessel vessel(target);
    const vtkIdType n = vessel.surface()->GetNumberOfPoints();
    Tools tools(vessel);
    std::vector<double> tWarp, tStenosis, tAneurysm, tTortuosity, tFirst;
    for (int r = 1; r <= repetitions; ++r)
    {
      tWarp.push_back(seconds([&] { tools.warp(r); }));
      tStenosis.push_back(seconds([&] { tools.stenosis(r); }));
      tAneurysm.push_back(seconds([&] { tools.aneurysm(r); }));
      tTortuosity.push_back(seconds([&] { tools.tortuosity(r); }));
      tFirst.push_back(seconds([&] {
        vtkNew<vtkStenosisFilter> fresh;
        fresh->SetInputConnection(0, vessel.surfacePort());
        fresh->SetInputConnection(1, vessel.centerlinePort());
        fresh->SetCenter(0, 0, 10);
        fresh->Update();
      }));
    }
    const double base = median(tWarp);
    std::printf("| %lld | %.1f | %.1f ms (%.1fx) | %.1f ms (%.1fx) | %.1f ms (%.1fx) | %.1f ms (%.1fx) |\n",
      static_cast<long long>(n), 1e3 * base, 1e3 * median(tStenosis), median(tStenosis) / base,
      1e3 * median(tAneurysm), median(tAneurysm) / base, 1e3 * median(tTortuosity), median(tTortuosity) / base,
      1e3 * median(tFirst), median(tFirst) / base);
    std::fflush(stdout);
    sizeTime.push_back({ static_cast<double>(n), median(tStenosis) });
  }
  if (sizeTime.size() >= 2)
  {
    const double slope = std::log(sizeTime.back().second / sizeTime.front().second) /
      std::log(sizeTime.back().first / sizeTime.front().first);
    std::printf("\nstenosis update cost grows as vertices^%.2f (log-log slope)\n", slope);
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
  Tools tools(vessel);
  const std::vector<std::pair<const char*, std::function<void(int)>>> cases = {
    { "warp baseline", [&](int r) { tools.warp(r); } },
    { "stenosis", [&](int r) { tools.stenosis(r); } },
    { "aneurysm", [&](int r) { tools.aneurysm(r); } },
    { "tortuosity (100 steps)", [&](int r) { tools.tortuosity(r); } },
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
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const double largest = argc > 2 ? std::atof(argv[2]) : 2.0e6;
  toolsBySize(repetitions, largest);
  threadSpeedup(repetitions, std::min(largest, 1.0e6));
  peakMemory(std::filesystem::read_symlink("/proc/self/exe").string(), std::min(largest, 2.0e6));
  return 0;
}
