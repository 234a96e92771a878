#include "vtkVesselMorphPieces.h"

#include "vtkCommunicator.h"
#include "vtkMultiProcessController.h"

#include <algorithm>
#include <array>
#include <map>

vtkVesselMorphPieces::vtkVesselMorphPieces(
  vtkMultiProcessController* controller, const vesselmorph::SurfaceMesh& mesh)
  : Controller(controller)
{
  // Edges used by one triangle of this piece: the cut between pieces (or the surface's own
  // boundary, whose vertices then match no other piece's).
  std::vector<std::pair<std::int64_t, std::int64_t>> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& tri : mesh.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      edges.emplace_back(std::min(tri[k], tri[(k + 1) % 3]), std::max(tri[k], tri[(k + 1) % 3]));
    }
  }
  std::sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();)
  {
    size_t j = i + 1;
    while (j < edges.size() && edges[j] == edges[i])
    {
      ++j;
    }
    if (j - i == 1)
    {
      this->Border.push_back(edges[i].first);
      this->Border.push_back(edges[i].second);
    }
    i = j;
  }
  std::sort(this->Border.begin(), this->Border.end());
  this->Border.erase(std::unique(this->Border.begin(), this->Border.end()), this->Border.end());

  const int processes = controller->GetNumberOfProcesses();
  const vtkIdType mine = 3 * static_cast<vtkIdType>(this->Border.size());
  this->Counts.resize(processes);
  controller->AllGather(&mine, this->Counts.data(), 1);
  this->Offsets.assign(processes, 0);
  for (int p = 1; p < processes; ++p)
  {
    this->Offsets[p] = this->Offsets[p - 1] + this->Counts[p - 1];
  }
  std::vector<double> positions;
  positions.reserve(mine);
  for (const vtkIdType id : this->Border)
  {
    positions.insert(positions.end(), mesh.points[id].data(), mesh.points[id].data() + 3);
  }
  std::vector<double> all(this->Offsets.back() + this->Counts.back());
  controller->AllGatherV(positions.data(), all.data(), mine, this->Counts.data(), this->Offsets.data());
  // Every copy of each position, in process order (the gathered buffer's order).
  std::map<std::array<double, 3>, std::vector<vtkIdType>> copies;
  for (vtkIdType k = 0; k + 2 < static_cast<vtkIdType>(all.size()); k += 3)
  {
    copies[{ all[k], all[k + 1], all[k + 2] }].push_back(k);
  }
  const vtkIdType first = this->Offsets[controller->GetLocalProcessId()];
  this->Copies.resize(this->Border.size());
  for (size_t i = 0; i < this->Border.size(); ++i)
  {
    this->Copies[i] = copies[{ all[first + 3 * i], all[first + 3 * i + 1], all[first + 3 * i + 2] }];
  }
}

void vtkVesselMorphPieces::reduce(std::vector<double>& values, int operation) const
{
  std::vector<double> result(values.size());
  this->Controller->AllReduce(values.data(), result.data(), static_cast<vtkIdType>(values.size()), operation);
  values.swap(result);
}

void vtkVesselMorphPieces::sum(std::vector<double>& values) const
{
  this->reduce(values, vtkCommunicator::SUM_OP);
}

void vtkVesselMorphPieces::min(std::vector<double>& values) const
{
  this->reduce(values, vtkCommunicator::MIN_OP);
}

void vtkVesselMorphPieces::max(std::vector<double>& values) const
{
  this->reduce(values, vtkCommunicator::MAX_OP);
}

void vtkVesselMorphPieces::sumShared(vesselmorph::HugeVector<Eigen::Vector3d>& values) const
{
  std::vector<double> mine;
  mine.reserve(3 * this->Border.size());
  for (const vtkIdType id : this->Border)
  {
    mine.insert(mine.end(), values[id].data(), values[id].data() + 3);
  }
  std::vector<double> all(this->Offsets.back() + this->Counts.back());
  this->Controller->AllGatherV(mine.data(), all.data(), static_cast<vtkIdType>(mine.size()),
    const_cast<vtkIdType*>(this->Counts.data()), const_cast<vtkIdType*>(this->Offsets.data()));
  for (size_t i = 0; i < this->Border.size(); ++i)
  {
    if (this->Copies[i].size() > 1)
    {
      Eigen::Vector3d total = Eigen::Vector3d::Zero();
      for (const vtkIdType k : this->Copies[i])
      {
        total += Eigen::Vector3d(all[k], all[k + 1], all[k + 2]);
      }
      values[this->Border[i]] = total;
    }
  }
}

bool vtkVesselMorphPieces::any(vtkMultiProcessController* controller, bool flag)
{
  int mine = flag ? 1 : 0, result = 0;
  controller->AllReduce(&mine, &result, 1, vtkCommunicator::MAX_OP);
  return result != 0;
}
