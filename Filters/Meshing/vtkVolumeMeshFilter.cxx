#include "vtkVolumeMeshFilter.h"

#include "SurfaceQuality.h"
#include "TetMesher.h"
#include "vtkMeshingConversion.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <cmath>

vtkStandardNewMacro(vtkVolumeMeshFilter);

namespace
{
vtkNew<vtkIntArray> makeIntArray(const char* name, vtkIdType n)
{
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}
}

vtkVolumeMeshFilter::vtkVolumeMeshFilter()
{
  this->SetNumberOfOutputPorts(2);
}

int vtkVolumeMeshFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkVolumeMeshFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkPolyData");
  return 1;
}

int vtkVolumeMeshFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkUnstructuredGrid* volume = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkPolyData* boundary = vtkPolyData::GetData(outputVector, 1);
  using namespace vesselmorph::meshing;

  if (!(this->MaximumEdgeSize >= 0.0) || !std::isfinite(this->MaximumEdgeSize))
  {
    vtkErrorMacro("MaximumEdgeSize must be finite and >= 0 (0: no size bound), not " << this->MaximumEdgeSize);
    return 0;
  }
  if (!(this->RadiusEdgeRatio == 0.0 || this->RadiusEdgeRatio >= 1.0) || !std::isfinite(this->RadiusEdgeRatio))
  {
    vtkErrorMacro("RadiusEdgeRatio must be 0 (no refinement) or >= 1, not " << this->RadiusEdgeRatio);
    return 0;
  }
  try
  {
    vtkDataArray* faceIds = findFaceIds(input);
    ConvertedSurface surface = toTriangleSoup(input, faceIds);
    if (!faceIds)
    {
      surface.soup.faceIds.assign(surface.soup.triangles.size(), 1);
    }
    // TetGen's own checks end in a bare error code; say what is wrong first.
    const SurfaceQuality quality = measureSurface(surface.soup.points, surface.soup.triangles);
    if (!quality.readyForVolumeMeshing())
    {
      vtkErrorMacro("VolumeMesh needs a closed, manifold, non-self-intersecting surface: " << describeProblems(quality));
      return 0;
    }
    TetMeshOptions options;
    options.radiusEdgeRatio = this->RadiusEdgeRatio;
    options.maximumVolume = this->MaximumEdgeSize > 0.0 ? regularTetrahedronVolume(this->MaximumEdgeSize) : 0.0;
    const auto start = std::chrono::steady_clock::now();
    const TetMesh mesh = tetrahedralize(surface.soup, options);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    vtkDebugMacro("TetGen " << mesh.switches << ": " << mesh.tetrahedra.size() << " tetrahedra in " << seconds << " s");

    const auto npts = static_cast<vtkIdType>(mesh.points.size());
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(npts);
    for (vtkIdType i = 0; i < npts; ++i)
    {
      points->SetPoint(i, mesh.points[i].data());
    }
    const auto ntets = static_cast<vtkIdType>(mesh.tetrahedra.size());
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->SetNumberOfTuples(ntets + 1);
    connectivity->SetNumberOfTuples(4 * ntets);
    for (vtkIdType e = 0; e < ntets; ++e)
    {
      offsets->SetValue(e, 4 * e);
      for (int k = 0; k < 4; ++k)
      {
        connectivity->SetValue(4 * e + k, mesh.tetrahedra[e][k]);
      }
    }
    offsets->SetValue(ntets, 4 * ntets);
    vtkNew<vtkCellArray> tets;
    tets->SetData(offsets, connectivity);
    volume->SetPoints(points);
    volume->SetCells(VTK_TETRA, tets);

    auto nodeIds = makeIntArray("GlobalNodeID", npts);
    for (vtkIdType i = 0; i < npts; ++i)
    {
      nodeIds->SetValue(i, static_cast<int>(i + 1));
    }
    volume->GetPointData()->AddArray(nodeIds);
    auto elementIds = makeIntArray("GlobalElementID", ntets);
    auto regionIds = makeIntArray("ModelRegionID", ntets);
    for (vtkIdType e = 0; e < ntets; ++e)
    {
      elementIds->SetValue(e, static_cast<int>(e + 1));
      regionIds->SetValue(e, 1);
    }
    volume->GetCellData()->AddArray(elementIds);
    volume->GetCellData()->AddArray(regionIds);
    // The boundary faces on the tetrahedra themselves: component k = ModelFaceID of the face
    // opposite vertex k, -1 inside.
    vtkNew<vtkIntArray> boundaryFaceIds;
    boundaryFaceIds->SetName("BoundaryFaceID");
    boundaryFaceIds->SetNumberOfComponents(4);
    boundaryFaceIds->SetNumberOfTuples(ntets);
    boundaryFaceIds->FillValue(-1);
    for (std::size_t f = 0; f < mesh.boundaryFaces.size(); ++f)
    {
      const auto e = mesh.boundaryTetrahedron[f];
      const auto& tet = mesh.tetrahedra[e];
      const auto& tri = mesh.boundaryFaces[f];
      for (int k = 0; k < 4; ++k)
      {
        if (std::find(tri.begin(), tri.end(), tet[k]) == tri.end())
        {
          boundaryFaceIds->SetTypedComponent(e, k, mesh.boundaryFaceIds[f]);
        }
      }
    }
    volume->GetCellData()->AddArray(boundaryFaceIds);

    // The boundary: the input points are the mesh's first points, so their ids carry over.
    const auto nsurf = static_cast<vtkIdType>(surface.soup.points.size());
    const auto nfaces = static_cast<vtkIdType>(mesh.boundaryFaces.size());
    vtkNew<vtkCellArray> triangles;
    triangles->AllocateExact(nfaces, 3 * nfaces);
    auto faceIdArray = makeIntArray("ModelFaceID", nfaces);
    auto faceElements = makeIntArray("GlobalElementID", nfaces);
    for (vtkIdType f = 0; f < nfaces; ++f)
    {
      const vtkIdType tri[3] = { mesh.boundaryFaces[f][0], mesh.boundaryFaces[f][1], mesh.boundaryFaces[f][2] };
      triangles->InsertNextCell(3, tri);
      faceIdArray->SetValue(f, mesh.boundaryFaceIds[f]);
      faceElements->SetValue(f, static_cast<int>(mesh.boundaryTetrahedron[f] + 1));
    }
    boundary->SetPoints(input->GetPoints());
    boundary->SetPolys(triangles);
    boundary->GetPointData()->PassData(input->GetPointData());
    auto boundaryNodeIds = makeIntArray("GlobalNodeID", nsurf);
    for (vtkIdType i = 0; i < nsurf; ++i)
    {
      boundaryNodeIds->SetValue(i, static_cast<int>(i + 1));
    }
    boundary->GetPointData()->AddArray(boundaryNodeIds);
    boundary->GetCellData()->AddArray(faceIdArray);
    boundary->GetCellData()->AddArray(faceElements);
  }
  catch (const MeshingError& e)
  {
    vtkErrorMacro("VolumeMesh: " << e.what());
    return 0;
  }
  return 1;
}

void vtkVolumeMeshFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumEdgeSize: " << this->MaximumEdgeSize << "\n";
  os << indent << "RadiusEdgeRatio: " << this->RadiusEdgeRatio << "\n";
}
