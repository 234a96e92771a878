/**
 * @file vtkMeshingConversion.h
 * @brief Moves surfaces between vtkPolyData and the meshing core's TriangleSoup (module-internal).
 */
#ifndef vtkMeshingConversion_h
#define vtkMeshingConversion_h

#include "MeshingTypes.h"

#include "vtkType.h"

#include <vector>

class vtkDataArray;
class vtkPolyData;

namespace vesselmorph
{
namespace meshing
{
/** @brief A surface as triangles, and the input polygon each triangle came from. */
struct ConvertedSurface
{
  TriangleSoup soup;
  std::vector<vtkIdType> sourceCell; // one per triangle
};

/**
 * The points and polygons of a surface, polygons fan-triangulated, with face ids from
 * `faceIds` (one tuple per cell) when given. Throws MeshingError when the surface has no
 * polygons, non-finite points, or vertices, lines or strips (cells that bound nothing).
 */
ConvertedSurface toTriangleSoup(vtkPolyData* surface, vtkDataArray* faceIds);

/** ModelFaceID (SimVascular) or CellEntityIds (VMTK) of a surface's cells, or nullptr. */
vtkDataArray* findFaceIds(vtkPolyData* surface);
}
}

#endif
