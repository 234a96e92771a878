#include "vtkRemeshRegionFilter.h"

#include "RegionRemesher.h"
#include "vtkMeshingConversion.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"

#include <cmath>
#include <string>

vtkStandardNewMacro(vtkRemeshRegionFilter);

vtkRemeshRegionFilter::vtkRemeshRegionFilter()
{
  this->SetNumberOfInputPorts(2);
}

int vtkRemeshRegionFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkRemeshRegionFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* reference = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !reference)
  {
    vtkErrorMacro("Both inputs are required: the morphed surface (Input) and the surface before the morph (Reference).");
    return 0;
  }
  namespace mesh = vesselmorph::meshing;
  try
  {
    vtkDataArray* faceIds = mesh::findFaceIds(input);
    const auto converted = mesh::toTriangleSoup(input, faceIds);
    const auto before = mesh::toTriangleSoup(reference, nullptr);
    if (before.soup.points.size() != converted.soup.points.size() ||
      before.soup.triangles != converted.soup.triangles)
    {
      throw mesh::MeshingError("the Reference is not the Input before the morph: it must have the same points and cells");
    }
    // The region: triangles with a vertex that moved; its mean edge length before the morph.
    const auto& soup = converted.soup;
    std::vector<std::uint8_t> region(soup.triangles.size(), 0);
    double edgeSum = 0.0;
    std::size_t edges = 0;
    for (std::size_t t = 0; t < soup.triangles.size(); ++t)
    {
      const auto& tri = soup.triangles[t];
      for (int k = 0; k < 3; ++k)
      {
        region[t] = region[t] || soup.points[tri[k]] != before.soup.points[tri[k]];
      }
      if (region[t])
      {
        for (int k = 0; k < 3; ++k)
        {
          const auto& a = before.soup.points[tri[k]];
          const auto& b = before.soup.points[tri[(k + 1) % 3]];
          edgeSum += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
          ++edges;
        }
      }
    }
    if (edges == 0)
    {
      vtkWarningMacro("No point moved between Reference and Input: nothing to remesh.");
      output->ShallowCopy(input);
      return 1;
    }
    const double target = this->TargetEdgeLength > 0.0 ? this->TargetEdgeLength : edgeSum / edges;
    this->UpdateProgress(0.1);
    const auto remeshed = mesh::remeshRegion(soup, region, target, this->Iterations);
    this->UpdateProgress(0.9);

    const auto& result = remeshed.surface;
    const auto nPoints = static_cast<vtkIdType>(result.points.size());
    const auto nCells = static_cast<vtkIdType>(result.triangles.size());
    vtkNew<vtkPoints> points;
    points->SetDataType(input->GetPoints()->GetDataType());
    points->SetNumberOfPoints(nPoints);
    for (vtkIdType i = 0; i < nPoints; ++i)
    {
      points->SetPoint(i, result.points[i].data());
    }
    vtkNew<vtkCellArray> polys;
    for (const auto& tri : result.triangles)
    {
      const vtkIdType ids[3] = { tri[0], tri[1], tri[2] };
      polys->InsertNextCell(3, ids);
    }
    output->SetPoints(points);
    output->SetPolys(polys);

    // Point and cell arrays from the point or cell itself where it remains, else from the nearest
    // input point (and a cell of the same face there).
    vtkNew<vtkStaticPointLocator> locator;
    locator->SetDataSet(input);
    locator->BuildLocator();
    std::vector<vtkIdType> pointSource(nPoints);
    for (vtkIdType i = 0; i < nPoints; ++i)
    {
      pointSource[i] = remeshed.sourcePoint[i] >= 0 ? remeshed.sourcePoint[i]
                                                    : locator->FindClosestPoint(result.points[i].data());
    }
    vtkNew<vtkPolyData> links; // the input's cells around each point
    links->SetPoints(input->GetPoints());
    links->SetPolys(input->GetPolys());
    links->BuildLinks();
    vtkNew<vtkIdList> around;
    vtkPointData* pd = output->GetPointData();
    pd->CopyFieldOff("Normals");
    pd->CopyAllocate(input->GetPointData(), nPoints);
    for (vtkIdType i = 0; i < nPoints; ++i)
    {
      pd->CopyData(input->GetPointData(), pointSource[i], i);
    }
    vtkCellData* cd = output->GetCellData();
    cd->CopyFieldOff("Normals");
    cd->CopyAllocate(input->GetCellData(), nCells);
    vtkNew<vtkIntArray> fresh;
    fresh->SetName("Remeshed");
    fresh->SetNumberOfTuples(nCells);
    for (vtkIdType c = 0; c < nCells; ++c)
    {
      vtkIdType source = remeshed.sourceTriangle[c] >= 0 ? converted.sourceCell[remeshed.sourceTriangle[c]] : -1;
      fresh->SetValue(c, source < 0);
      if (source < 0)
      {
        links->GetPointCells(pointSource[result.triangles[c][0]], around);
        source = around->GetId(0);
        for (vtkIdType k = 0; k < around->GetNumberOfIds(); ++k)
        {
          if (!faceIds || std::lround(faceIds->GetComponent(around->GetId(k), 0)) == result.faceIds[c])
          {
            source = around->GetId(k);
            break;
          }
        }
      }
      cd->CopyData(input->GetCellData(), source, c);
    }
    if (faceIds)
    {
      vtkDataArray* ids = cd->GetArray(faceIds->GetName());
      for (vtkIdType c = 0; c < nCells; ++c)
      {
        ids->SetComponent(c, 0, result.faceIds[c]);
      }
    }
    cd->AddArray(fresh);
    output->GetFieldData()->PassData(input->GetFieldData());
  }
  catch (const mesh::MeshingError& e)
  {
    vtkErrorMacro("RemeshRegion: " << e.what());
    output->Initialize();
    return 0;
  }
  return 1;
}

void vtkRemeshRegionFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "Iterations: " << this->Iterations << "\n";
}
