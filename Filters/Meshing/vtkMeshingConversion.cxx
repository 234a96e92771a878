#include "vtkMeshingConversion.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>

namespace vesselmorph
{
namespace meshing
{
ConvertedSurface toTriangleSoup(vtkPolyData* surface, vtkDataArray* faceIds)
{
  if (!surface || !surface->GetPoints() || surface->GetNumberOfPolys() == 0)
  {
    throw MeshingError("the surface has no polygons");
  }
  if (surface->GetNumberOfVerts() + surface->GetNumberOfLines() + surface->GetNumberOfStrips() > 0)
  {
    throw MeshingError("the surface has vertices, lines or triangle strips: keep only polygons (Triangulate, Extract Surface)");
  }
  ConvertedSurface out;
  const vtkIdType npts = surface->GetNumberOfPoints();
  out.soup.points.resize(npts);
  for (vtkIdType i = 0; i < npts; ++i)
  {
    surface->GetPoint(i, out.soup.points[i].data());
    for (const double x : out.soup.points[i])
    {
      if (!std::isfinite(x))
      {
        throw MeshingError("point " + std::to_string(i) + " is not finite");
      }
    }
  }
  // Polys are the only cells, so the poly index is the cell id.
  vtkCellArray* polys = surface->GetPolys();
  vtkNew<vtkIdList> ids;
  const vtkIdType ncells = polys->GetNumberOfCells();
  for (vtkIdType c = 0; c < ncells; ++c)
  {
    polys->GetCellAtId(c, ids);
    const vtkIdType n = ids->GetNumberOfIds();
    if (n < 3)
    {
      throw MeshingError("polygon " + std::to_string(c) + " has fewer than three points");
    }
    const int faceId = faceIds ? static_cast<int>(std::lround(faceIds->GetComponent(c, 0))) : 0;
    for (vtkIdType k = 1; k + 1 < n; ++k)
    {
      out.soup.triangles.push_back({ ids->GetId(0), ids->GetId(k), ids->GetId(k + 1) });
      out.soup.faceIds.push_back(faceId);
      out.sourceCell.push_back(c);
    }
  }
  return out;
}

vtkDataArray* findFaceIds(vtkPolyData* surface)
{
  for (const char* name : { "ModelFaceID", "CellEntityIds" })
  {
    if (vtkDataArray* a = surface->GetCellData()->GetArray(name))
    {
      if (a->GetNumberOfTuples() == surface->GetNumberOfCells())
      {
        return a;
      }
    }
  }
  return nullptr;
}
}
}
