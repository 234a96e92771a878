// A long GUI session: 10,000 successive updates of one Tortuosity filter, the drag changing every
// time, must not grow the resident memory and must keep reaching the handle's target.
#include "vtkIdealizedVesselSource.h"
#include "vtkTortuosityFilter.h"

#include "vtkDataSet.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace
{
/** Resident memory of this process in KiB (VmRSS of /proc/self/status), -1 when unknown. */
long residentKiB()
{
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key)
  {
    if (key == "VmRSS:")
    {
      long kib = -1;
      status >> kib;
      return kib;
    }
    status.ignore(1 << 12, '\n');
  }
  return -1;
}
}

TEST(LongSession, TenThousandDragUpdatesKeepMemoryFlat)
{
  if (residentKiB() < 0)
  {
    GTEST_SKIP() << "no /proc/self/status";
  }
  vtkNew<vtkIdealizedVesselSource> vessel;
  // The control points fall on centerline points here (see TestTortuosity.py), so the input
  // point at the handle is the dragged control point itself.
  vessel->SetLength(20.0);
  vessel->SetRadius(1.0);
  vessel->SetResolution(32);
  vtkNew<vtkTortuosityFilter> tortuosity;
  tortuosity->SetInputConnection(0, vessel->GetOutputPort(0));
  tortuosity->SetInputConnection(1, vessel->GetOutputPort(1));
  const double rest[3] = { 0.0, 0.0, 10.0 };
  tortuosity->SetHandlePosition(rest[0], rest[1], rest[2]);
  vessel->Update();
  vtkDataSet* input = vtkDataSet::SafeDownCast(vessel->GetOutputDataObject(1));
  const vtkIdType handle = input->FindPoint(const_cast<double*>(rest));
  double handleRest[3];
  input->GetPoint(handle, handleRest);

  const int warmUp = 500, updates = 10000, pathSteps = 4;
  long afterWarmUp = 0;
  int missed = 0;
  double worst = 0.0;
  for (int k = 0; k < updates; ++k)
  {
    // The user drags the handle around its rest position, 1 to 3 radii out, a small step
    // per update, the drag replayed from rest as the GUI's live drag does.
    const double angle = 2.0 * 3.14159265358979 * k / 997.0, reach = 1.0 + 0.5 * std::sin(k / 37.0);
    const double target[3] = { handleRest[0] + 2.0 * reach * std::cos(angle),
      handleRest[1] + 2.0 * reach * std::sin(angle), handleRest[2] };
    auto setDrag = [&](vtkTortuosityFilter* filter) {
      filter->RemoveAllDragPathPositions();
      for (int s = 1; s <= pathSteps; ++s)
      {
        const double f = static_cast<double>(s) / pathSteps;
        filter->AddDragPathPosition(handleRest[0] + f * (target[0] - handleRest[0]),
          handleRest[1] + f * (target[1] - handleRest[1]), handleRest[2] + f * (target[2] - handleRest[2]));
      }
    };
    setDrag(tortuosity);
    tortuosity->Update();
    double moved[3];
    tortuosity->GetCenterlinesOutput()->GetPoint(handle, moved);
    const double miss = std::sqrt(std::pow(moved[0] - target[0], 2) + std::pow(moved[1] - target[1], 2) +
      std::pow(moved[2] - target[2], 2));
    worst = std::max(worst, miss);
    missed += miss > 0.01; // 1 % of the radius
    if ((k + 1) % 2500 == 0 || k + 1 == warmUp / 2) // once in the warm-up: the heap grows to hold both
    {
      // After thousands of updates the session's filter gives exactly what a fresh one gives.
      vtkNew<vtkTortuosityFilter> fresh;
      fresh->SetInputConnection(0, vessel->GetOutputPort(0));
      fresh->SetInputConnection(1, vessel->GetOutputPort(1));
      fresh->SetHandlePosition(rest[0], rest[1], rest[2]);
      setDrag(fresh);
      fresh->Update();
      vtkPoints* a = fresh->GetOutput(0)->GetPoints();
      vtkPoints* b = tortuosity->GetOutput(0)->GetPoints();
      double difference = 0.0;
      for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          difference = std::max(difference, std::abs(a->GetPoint(i)[c] - b->GetPoint(i)[c]));
        }
      }
      EXPECT_EQ(difference, 0.0) << "update " << k + 1 << " differs from a fresh filter's";
    }
    if (k + 1 == warmUp)
    {
      afterWarmUp = residentKiB();
    }
  }
  const long atEnd = residentKiB();
  EXPECT_EQ(missed, 0) << "updates whose handle missed its target by more than 1 % of the radius (worst "
                       << worst << ")";
  EXPECT_EQ(tortuosity->GetOutput(0)->GetNumberOfPoints(), vessel->GetOutput(0)->GetNumberOfPoints());
  // 1 MiB over 9,500 updates: a leak of 110 bytes per update fails (an output surface is far more).
  EXPECT_LE(atEnd - afterWarmUp, 1024) << "resident memory after " << warmUp << " updates " << afterWarmUp
                                       << " KiB, after " << updates << " " << atEnd << " KiB";
  std::printf("VmRSS after %d updates %ld KiB, after %d updates %ld KiB; worst handle miss %.2e\n", warmUp,
    afterWarmUp, updates, atEnd, worst);
}
