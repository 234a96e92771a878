// vesselmorph-bench: times the shape tools against vtkWarpVector moving the same surface by a
// precomputed displacement (one pass over the points), in one run, and prints a Markdown table
// of medians and ratios. Usage: vesselmorph-bench [repetitions] [largest size in vertices]
#include "vtkAneurysmFilter.h"
#include "vtkIdealizedVesselSource.h"
#include "vtkStenosisFilter.h"
#include "vtkTortuosityFilter.h"

#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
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
#include <functional>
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

struct Row
{
  std::string name;
  double time;
};
}

int main(int argc, char* argv[])
{
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  const double largest = argc > 2 ? std::atof(argv[2]) : 2.0e6;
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
    // A straight tube of radius 1 and length 20 has about m^2 * 20 / (2 pi) vertices.
    const int m = static_cast<int>(std::lround(std::sqrt(target * 2.0 * 3.14159265358979 / 20.0)));
    vtkNew<vtkIdealizedVesselSource> vessel;
    vessel->SetLength(20.0);
    vessel->SetResolution(m);
    vessel->Update();
    vtkPolyData* surface = vessel->GetOutput(0);
    const vtkIdType n = surface->GetNumberOfPoints();

    vtkNew<vtkStenosisFilter> stenosis;
    stenosis->SetInputConnection(0, vessel->GetOutputPort(0));
    stenosis->SetInputConnection(1, vessel->GetOutputPort(1));
    stenosis->SetCenter(0, 0, 10);
    stenosis->SetWidth(2.0);
    stenosis->Update();

    // The baseline: the same displacement, precomputed, applied by vtkWarpVector.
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
      stenosis->GetOutput(0)->GetPoint(i, b);
      displacement->SetTuple3(i, b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    }
    displaced->GetPointData()->SetVectors(displacement);
    vtkNew<vtkWarpVector> warp;
    warp->SetInputData(displaced);
    warp->Update();

    std::vector<double> tWarp, tStenosis, tAneurysm, tTortuosity, tFirst;
    vtkNew<vtkAneurysmFilter> aneurysm;
    aneurysm->SetInputConnection(0, vessel->GetOutputPort(0));
    aneurysm->SetInputConnection(1, vessel->GetOutputPort(1));
    aneurysm->SetCenter(0, 0, 10);
    aneurysm->SetRadius(3.0);
    aneurysm->Update();
    vtkNew<vtkTortuosityFilter> tortuosity;
    tortuosity->SetInputConnection(0, vessel->GetOutputPort(0));
    tortuosity->SetInputConnection(1, vessel->GetOutputPort(1));
    tortuosity->SetHandlePosition(0, 0, 10);
    tortuosity->SetNumberOfSteps(100);
    tortuosity->SetTargetPosition(3, 0, 10);
    tortuosity->Update();
    for (int r = 0; r < repetitions; ++r)
    {
      tWarp.push_back(seconds([&] {
        warp->SetScaleFactor(1.0 + 1e-6 * r);
        warp->Update();
      }));
      tStenosis.push_back(seconds([&] {
        stenosis->SetAreaReduction(40.0 + r);
        stenosis->Update();
      }));
      tAneurysm.push_back(seconds([&] {
        aneurysm->SetHeight(0.5 + 0.01 * r);
        aneurysm->Update();
      }));
      tTortuosity.push_back(seconds([&] {
        tortuosity->SetTargetPosition(3, 0.01 * r, 10);
        tortuosity->Update();
      }));
      tFirst.push_back(seconds([&] {
        vtkNew<vtkStenosisFilter> fresh;
        fresh->SetInputConnection(0, vessel->GetOutputPort(0));
        fresh->SetInputConnection(1, vessel->GetOutputPort(1));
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
  return 0;
}
