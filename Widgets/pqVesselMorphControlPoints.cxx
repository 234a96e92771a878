#include "pqVesselMorphControlPoints.h"

#include "pqApplicationCore.h"
#include "pqPipelineSource.h"
#include "pqProxy.h"
#include "pqUndoStack.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"

#include <algorithm>
#include <cmath>
#include <limits>

void pqVesselMorphControlPoints::update(vtkSMProxy* tool, vtkSMProperty* information)
{
  this->Points.clear();
  if (!tool || !information)
  {
    return;
  }
  tool->UpdatePropertyInformation(information);
  const std::vector<double> values = vtkSMPropertyHelper(information).GetDoubleArray();
  for (size_t k = 0; k + 8 <= values.size(); k += 8)
  {
    this->Points.push_back({ { values[k], values[k + 1], values[k + 2] },
      { values[k + 3], values[k + 4], values[k + 5] }, static_cast<int>(values[k + 6]),
      static_cast<int>(values[k + 7]) });
  }
}

double pqVesselMorphControlPoints::distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
}

std::array<double, 3> pqVesselMorphControlPoints::onCenterline(const std::array<double, 3>& p) const
{
  std::array<double, 3> best = p;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (const Point& point : this->Points)
  {
    const std::array<double, 3>& a = point.rest;
    const std::array<double, 3>& b = point.upstream >= 0 ? this->Points[point.upstream].rest : a;
    double length2 = 0.0, along = 0.0;
    for (int i = 0; i < 3; ++i)
    {
      length2 += (b[i] - a[i]) * (b[i] - a[i]);
      along += (b[i] - a[i]) * (p[i] - a[i]);
    }
    const double t = length2 > 0.0 ? std::clamp(along / length2, 0.0, 1.0) : 0.0;
    const std::array<double, 3> q = { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) };
    const double d = distance(p, q);
    if (d < bestDistance)
    {
      bestDistance = d;
      best = q;
    }
  }
  return best;
}

int pqVesselMorphControlPoints::nearestUnpinned(const std::array<double, 3>& p) const
{
  int nearest = -1;
  double nearestDistance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < this->Points.size(); ++i)
  {
    const double d = distance(p, this->Points[i].current);
    if (this->Points[i].role != PINNED && d < nearestDistance)
    {
      nearest = i;
      nearestDistance = d;
    }
  }
  return nearest;
}

void pqVesselMorphControlPoints::keepOnCenterline(pqPipelineSource* tool, vtkSMProperty* point) const
{
  if (this->empty() || !tool || !point || tool->modifiedState() != pqProxy::UNMODIFIED)
  {
    return;
  }
  std::array<double, 3> position;
  vtkSMPropertyHelper(point).Get(position.data(), 3);
  const std::array<double, 3> snapped = this->onCenterline(position);
  if (distance(position, snapped) < 1e-9)
  {
    return;
  }
  SCOPED_UNDO_EXCLUDE();
  vtkSMPropertyHelper(point).Set(snapped.data(), 3);
  tool->getProxy()->UpdateVTKObjects();
  tool->updatePipeline();
  tool->setModifiedState(pqProxy::UNMODIFIED);
  pqApplicationCore::instance()->render();
}
