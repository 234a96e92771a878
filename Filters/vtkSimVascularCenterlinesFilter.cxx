#include "vtkSimVascularCenterlinesFilter.h"

#include "LumenMorphs.h"
#include "SimVascularCenterlines.h"
#include "vtkVesselMorphConversion.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSimVascularCenterlinesFilter);

namespace
{
constexpr const char* Computed[] = { "BranchId", "BifurcationId", "Path", "CenterlineId", "GlobalNodeId",
  "MaximumInscribedSphereRadius", "CenterlineSectionArea", "CenterlineSectionClosed" };

template <class ArrayT>
ArrayT* addArray(vtkPolyData* data, const char* name, vtkIdType tuples, int components = 1)
{
  vtkNew<ArrayT> array;
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  data->GetPointData()->AddArray(array);
  return array;
}

/** The end points of the input's lines, keyed by VMTK's CenterlineIds when present, else by cell. */
std::vector<std::pair<vesselmorph::Vec3, int>> keyedLineEnds(vtkPointSet* centerlines)
{
  vtkDataArray* ids = centerlines->GetCellData()->GetArray("CenterlineIds");
  std::vector<std::pair<vesselmorph::Vec3, int>> ends;
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < centerlines->GetNumberOfCells(); ++c)
  {
    const int type = centerlines->GetCellType(c);
    centerlines->GetCellPoints(c, cell);
    if ((type != VTK_LINE && type != VTK_POLY_LINE) || cell->GetNumberOfIds() < 2)
    {
      continue;
    }
    const int key = ids ? static_cast<int>(ids->GetComponent(c, 0)) : static_cast<int>(c);
    for (vtkIdType end : { cell->GetId(0), cell->GetId(cell->GetNumberOfIds() - 1) })
    {
      vesselmorph::Vec3 p;
      centerlines->GetPoint(end, p.data());
      ends.push_back({ p, key });
    }
  }
  return ends;
}

/**
 * For each output place, the input point on the same branch nearest along it (on a branch
 * without input points of its own, the input point nearest in space).
 */
std::vector<vtkIdType> nearestInputPoints(const vesselmorph::VesselTree& tree,
  const std::vector<vesselmorph::TreePoint>& where, const std::vector<vesselmorph::Vec3>& places,
  vtkPointSet* centerlines)
{
  std::vector<std::vector<std::pair<double, vtkIdType>>> byBranch(tree.branches().size());
  const auto& located = tree.inputLocations();
  for (size_t i = 0; i < located.size(); ++i)
  {
    byBranch[located[i].branch].push_back({ located[i].s, static_cast<vtkIdType>(i) });
  }
  for (auto& list : byBranch)
  {
    std::sort(list.begin(), list.end());
  }
  std::vector<vtkIdType> source(where.size(), -1);
  for (size_t k = 0; k < where.size(); ++k)
  {
    const auto& list = byBranch[where[k].branch];
    if (list.empty())
    {
      source[k] = centerlines->FindPoint(const_cast<double*>(places[k].data()));
      continue;
    }
    auto it = std::lower_bound(list.begin(), list.end(), std::make_pair(where[k].s, vtkIdType(-1)));
    if (it == list.end() || (it != list.begin() && where[k].s - (it - 1)->first < it->first - where[k].s))
    {
      --it;
    }
    source[k] = it->second;
  }
  return source;
}
}

vtkSimVascularCenterlinesFilter::vtkSimVascularCenterlinesFilter()
{
  vesselmorph::useVtkSMPTools();
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MaximumInscribedSphereRadius");
}

int vtkSimVascularCenterlinesFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int vtkSimVascularCenterlinesFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPointSet* centerlines = vtkPointSet::GetData(inputVector[0], 0);
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!centerlines)
  {
    vtkErrorMacro("No centerlines on the input.");
    return 0;
  }
  try
  {
    vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector);
    vtkDataArray* radius = vesselmorph::findRadiusArray(centerlines, selected ? selected->GetName() : nullptr);
    vesselmorph::TreeOptions options;
    options.overlapTolerance = this->OverlapTolerance;
    vesselmorph::SurfaceMesh mesh;
    if (surface)
    {
      mesh = vesselmorph::toSurfaceMesh(surface);
    }
    else if (!radius)
    {
      throw vesselmorph::InputError("the centerlines carry no radius array (MaximumInscribedSphereRadius or "
                                    "Radius): connect the vessel surface to measure it");
    }
    const auto tree = vesselmorph::buildVesselTree(centerlines, radius, surface ? &mesh : nullptr, options);
    this->UpdateProgress(0.4);
    const auto converted =
      vesselmorph::toSimVascularCenterlines(tree, vesselmorph::outletsInInputOrder(tree, keyedLineEnds(centerlines)));
    const auto n = static_cast<vtkIdType>(converted.points.size());
    std::vector<double> area(converted.points.size(), std::nan(""));
    if (surface)
    {
      const auto binding = vesselmorph::SurfaceBinding::bind(tree, mesh, false);
      binding.checkFit(tree);
      const vesselmorph::SectionIndex index(tree, binding, mesh);
      area = vesselmorph::sectionAreas(tree, index, mesh, converted.where);
    }
    this->UpdateProgress(0.8);
    if (this->CheckAbort())
    {
      return 1;
    }

    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      points->SetPoint(i, converted.points[i].data());
    }
    vtkNew<vtkCellArray> lines;
    for (const auto& line : converted.lines)
    {
      const vtkIdType ids[2] = { line[0], line[1] };
      lines->InsertNextCell(2, ids);
    }
    output->SetPoints(points);
    output->SetLines(lines);
    output->GetFieldData()->PassData(centerlines->GetFieldData());

    // The input's own point arrays, from the nearest input point on the same branch.
    vtkPointData* inPD = centerlines->GetPointData();
    vtkPointData* outPD = output->GetPointData();
    for (const char* name : Computed)
    {
      outPD->CopyFieldOff(name);
    }
    outPD->CopyAllocate(inPD, n);
    const auto source = nearestInputPoints(tree, converted.where, converted.points, centerlines);
    for (vtkIdType i = 0; i < n; ++i)
    {
      outPD->CopyData(inPD, source[i], i);
    }

    auto* branchId = addArray<vtkIntArray>(output, "BranchId", n);
    auto* bifurcationId = addArray<vtkIntArray>(output, "BifurcationId", n);
    auto* path = addArray<vtkDoubleArray>(output, "Path", n);
    auto* centerlineId = addArray<vtkIntArray>(output, "CenterlineId", n, converted.numberOfPaths);
    auto* globalNodeId = addArray<vtkIntArray>(output, "GlobalNodeId", n);
    auto* radiusOut = addArray<vtkDoubleArray>(output, "MaximumInscribedSphereRadius", n);
    auto* areaOut = addArray<vtkDoubleArray>(output, "CenterlineSectionArea", n);
    auto* closed = addArray<vtkIntArray>(output, "CenterlineSectionClosed", n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      branchId->SetValue(i, converted.branchId[i]);
      bifurcationId->SetValue(i, converted.bifurcationId[i]);
      path->SetValue(i, converted.path[i]);
      for (int k = 0; k < converted.numberOfPaths; ++k)
      {
        centerlineId->SetTypedComponent(i, k, converted.centerlineId[i * converted.numberOfPaths + k]);
      }
      globalNodeId->SetValue(i, static_cast<int>(i));
      const double r = converted.radius[i];
      radiusOut->SetValue(i, r);
      areaOut->SetValue(i, std::isfinite(area[i]) ? area[i] : 3.14159265358979323846 * r * r);
      closed->SetValue(i, std::isfinite(area[i]));
    }
  }
  catch (const vesselmorph::InputError& e)
  {
    vtkErrorMacro(<< e.what());
    output->Initialize();
    return 0;
  }
  return 1;
}

void vtkSimVascularCenterlinesFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OverlapTolerance: " << this->OverlapTolerance << "\n";
}
