#include "vtkVesselQualityFilter.h"

#include "SurfaceQuality.h"
#include "vtkMeshingConversion.h"

#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

vtkStandardNewMacro(vtkVesselQualityFilter);

namespace
{
template <class ArrayT, class ValueT>
void addFigure(vtkFieldData* fd, const char* name, ValueT value)
{
  vtkNew<ArrayT> array;
  array->SetName(name);
  array->InsertNextValue(value);
  fd->AddArray(array);
}
}

int vtkVesselQualityFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  using namespace vesselmorph::meshing;
  try
  {
    const ConvertedSurface surface = toTriangleSoup(input, nullptr);
    const SurfaceQuality q = measureSurface(surface.soup.points, surface.soup.triangles);

    output->ShallowCopy(input);
    vtkNew<vtkUnsignedCharArray> marks;
    marks->SetName("SelfIntersecting");
    marks->SetNumberOfTuples(input->GetNumberOfCells());
    marks->FillValue(0);
    for (std::size_t t = 0; t < q.selfIntersecting.size(); ++t)
    {
      if (q.selfIntersecting[t])
      {
        marks->SetValue(surface.sourceCell[t], 1);
      }
    }
    output->GetCellData()->AddArray(marks);

    vtkNew<vtkFieldData> fd;
    fd->ShallowCopy(input->GetFieldData());
    addFigure<vtkIntArray>(fd, "BoundaryEdges", static_cast<int>(q.boundaryEdges));
    addFigure<vtkIntArray>(fd, "NonManifoldEdges", static_cast<int>(q.nonManifoldEdges));
    addFigure<vtkIntArray>(fd, "InconsistentEdges", static_cast<int>(q.inconsistentEdges));
    addFigure<vtkIntArray>(fd, "DegenerateTriangles", static_cast<int>(q.degenerateTriangles));
    addFigure<vtkIntArray>(fd, "SelfIntersections", static_cast<int>(q.selfIntersections));
    addFigure<vtkIntArray>(fd, "SelfIntersectingTriangles", static_cast<int>(q.selfIntersectingTriangles));
    addFigure<vtkDoubleArray>(fd, "MinimumAngle", q.minimumAngle);
    addFigure<vtkDoubleArray>(fd, "MaximumAspectRatio", q.maximumAspectRatio);
    addFigure<vtkDoubleArray>(fd, "Volume", q.volume);
    addFigure<vtkIntArray>(fd, "ConsistentlyOriented", q.consistentlyOriented ? 1 : 0);
    addFigure<vtkIntArray>(fd, "ReadyForVolumeMeshing", q.readyForVolumeMeshing() ? 1 : 0);
    output->SetFieldData(fd);
    if (!q.readyForVolumeMeshing())
    {
      vtkWarningMacro("Surface not ready for volume meshing: " << describeProblems(q));
    }
  }
  catch (const MeshingError& e)
  {
    vtkErrorMacro("VesselQuality: " << e.what());
    return 0;
  }
  return 1;
}

void vtkVesselQualityFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  // No settings: the filter only measures.
  this->Superclass::PrintSelf(os, indent);
}
