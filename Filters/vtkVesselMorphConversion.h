/**
 * @file vtkVesselMorphConversion.h
 * @brief Moves data between VTK objects and the plain C++ vessel model (module-internal).
 */
#ifndef vtkVesselMorphConversion_h
#define vtkVesselMorphConversion_h

#include "SurfaceBinding.h"
#include "VesselTree.h"

#include <string>

#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkSMPTools.h"
#include "vtkType.h"

#include <memory>
#include <vector>

class vtkDataSet;
class vtkPointSet;
class vtkPolyData;
struct vtkVesselMorphModel;

namespace vesselmorph
{
/** Makes the core's loops over points run through vtkSMPTools (its backend and thread count). */
void useVtkSMPTools();

/** The tuples of a 3-component array as vectors (fast for double and float arrays). */
HugeVector<Vec3> toVectors(vtkDataArray* array);

/**
 * Writes value(i) into tuple i of a 3-component array, for every tuple, in parallel (directly
 * into double and float arrays).
 */
template <class Value>
void fillVectors(vtkDataArray* array, Value&& value)
{
  const vtkIdType n = array->GetNumberOfTuples();
  if (n == 0)
  {
    return;
  }
  auto* doubles = vtkDoubleArray::SafeDownCast(array);
  auto* floats = vtkFloatArray::SafeDownCast(array);
  double* doubleTuples = doubles ? doubles->GetPointer(0) : nullptr;
  float* floatTuples = floats ? floats->GetPointer(0) : nullptr;
  vtkSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    if (doubleTuples)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        Eigen::Map<Vec3>(doubleTuples + 3 * i) = value(i);
      }
    }
    else if (floatTuples)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        Eigen::Map<Eigen::Vector3f>(floatTuples + 3 * i) = value(i).template cast<float>();
      }
    }
    else
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        const Vec3 v = value(i);
        array->SetTuple(i, v.data());
      }
    }
  });
}

/** Writes the vectors into a 3-component array of as many tuples. */
void copyVectors(ArrayView<Vec3> values, vtkDataArray* array);

/**
 * The radius array of a centerline: `preferred` when given and present, else the first of
 * MaximumInscribedSphereRadius (SimVascular, VMTK), Radius (3D Slicer), or nullptr.
 */
vtkDataArray* findRadiusArray(vtkDataSet* centerlines, const char* preferred);

/**
 * Points, line/polyline cells (of a vtkPolyData or vtkUnstructuredGrid), radii, and the inlet of
 * SimVascular-style centerlines (the point of BranchId 0 with the smallest Path). Throws InputError.
 */
CenterlineInput toCenterlineInput(vtkDataSet* centerlines, vtkDataArray* radius);

/**
 * The surface's points and polygons, fan-triangulated, with face ids from `faceIds`
 * (one per input cell) or, when null, from ModelFaceID or CellEntityIds if present.
 * Throws InputError for empty data, non-finite points, or cells that are not polygons.
 */
SurfaceMesh toSurfaceMesh(vtkPolyData* surface, vtkDataArray* faceIds = nullptr);

/**
 * The vessel tree of a centerline; when it carries no radius and a surface is given, the
 * lumen radius is measured from the surface.
 */
VesselTree buildVesselTree(vtkDataSet* centerlines, vtkDataArray* radius, const SurfaceMesh* surface,
  const TreeOptions& options);

/**
 * When the content of a point set last changed: its points, cells and arrays. (The data object's
 * own MTime also moves when the pipeline merely hands it on, which would defeat caching.)
 */
vtkMTimeType contentTime(vtkPointSet* data);

/**
 * The whole vessel model of a surface and its centerlines: tree, binding (checked to fit the
 * surface: units, centerline inside), with what it was built from. A `piece`
 * of a surface split across processes may be empty, and its centerlines (the whole tree) must
 * then carry their radius.
 */
std::unique_ptr<vtkVesselMorphModel> buildMorphModel(vtkPolyData* surface, vtkPointSet* centerlines,
  vtkDataArray* radius, const TreeOptions& options, bool piece = false);

/**
 * The centerline place nearest to a point that a property (named in the message) gives; throws
 * InputError when it is more than three lumen radii from the vessel.
 */
TreeLocation locateNearVessel(const VesselTree& tree, const Vec3& point, const char* property);
}

#endif
