#include "vtkVesselModelFilter.h"

#include "vtkVesselMorphConversion.h"
#include "vtkVesselMorphModel.h"

#include "vtkCellArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkVesselModelFilter);

namespace
{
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

void addCount(vtkPolyData* data, const char* name, int value)
{
  vtkNew<vtkIntArray> array;
  array->SetName(name);
  array->InsertNextValue(value);
  data->GetFieldData()->AddArray(array);
}
}

vtkVesselModelFilter::vtkVesselModelFilter()
{
  vesselmorph::useVtkSMPTools();
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  this->SetInputArrayToProcess(
    0, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MaximumInscribedSphereRadius");
}

int vtkVesselModelFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  }
  return 1;
}

int vtkVesselModelFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* surface = vtkPolyData::GetData(inputVector[0], 0);
  vtkPointSet* centerlines = vtkPointSet::GetData(inputVector[1], 0);
  vtkPolyData* boundSurface = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* treeOutput = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* controlOutput = vtkPolyData::GetData(outputVector, 2);
  if (!centerlines)
  {
    vtkErrorMacro("No centerlines: connect them to the Centerlines input (port 1).");
    return 0;
  }
  vesselmorph::TreeOptions options;
  options.controlPointSpacing = this->ControlPointSpacing;
  options.absoluteSpacing = this->AbsoluteSpacing;
  options.overlapTolerance = this->OverlapTolerance;
  try
  {
    vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector);
    vtkDataArray* radius = vesselmorph::findRadiusArray(centerlines, selected ? selected->GetName() : nullptr);
    const auto model = vesselmorph::buildMorphModel(surface, centerlines, radius, options);
    const auto& tree = model->Tree;
    const auto& mesh = model->Mesh;
    const auto& binding = model->Binding;
    this->UpdateProgress(0.5);

    boundSurface->ShallowCopy(surface);
    const auto n = static_cast<vtkIdType>(mesh.points.size());
    auto* branch = addArray<vtkIntArray>(boundSurface, "BranchId", n);
    auto* abscissa = addArray<vtkDoubleArray>(boundSurface, "Abscissa", n);
    auto* distance = addArray<vtkDoubleArray>(boundSurface, "CenterlineDistance", n);
    auto* cap = addArray<vtkIntArray>(boundSurface, "CapId", n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const auto& v = binding.vertices()[i];
      branch->SetValue(i, v.branch);
      abscissa->SetValue(i, v.s);
      distance->SetValue(i, v.distance);
      cap->SetValue(i, v.cap);
    }

    vtkNew<vtkPoints> treePoints;
    vtkNew<vtkCellArray> treeLines;
    vtkIdType total = 0;
    for (const auto& b : tree.branches())
    {
      total += static_cast<vtkIdType>(b.points.size());
    }
    auto* treeBranch = addArray<vtkIntArray>(treeOutput, "BranchId", total);
    auto* treeAbscissa = addArray<vtkDoubleArray>(treeOutput, "Abscissa", total);
    auto* treeRadius = addArray<vtkDoubleArray>(treeOutput, "Radius", total);
    for (size_t b = 0; b < tree.branches().size(); ++b)
    {
      const auto& br = tree.branches()[b];
      treeLines->InsertNextCell(static_cast<vtkIdType>(br.points.size()));
      for (size_t i = 0; i < br.points.size(); ++i)
      {
        const vtkIdType id = treePoints->InsertNextPoint(br.points[i].data());
        treeLines->InsertCellPoint(id);
        treeBranch->SetValue(id, static_cast<int>(b));
        treeAbscissa->SetValue(id, br.arc[i]);
        treeRadius->SetValue(id, br.radius[i]);
      }
    }
    treeOutput->SetPoints(treePoints);
    treeOutput->SetLines(treeLines);

    const auto& controls = tree.controlPoints();
    const auto m = static_cast<vtkIdType>(controls.size());
    vtkNew<vtkPoints> controlPoints;
    controlPoints->SetNumberOfPoints(m);
    auto* cpBranch = addArray<vtkIntArray>(controlOutput, "BranchId", m);
    auto* cpAbscissa = addArray<vtkDoubleArray>(controlOutput, "Abscissa", m);
    auto* cpRadius = addArray<vtkDoubleArray>(controlOutput, "Radius", m);
    auto* cpJunction = addArray<vtkIntArray>(controlOutput, "Junction", m);
    auto* cpEnd = addArray<vtkIntArray>(controlOutput, "Endpoint", m);
    auto* cpTangent = addArray<vtkDoubleArray>(controlOutput, "Tangent", m, 3);
    auto* cpNormal = addArray<vtkDoubleArray>(controlOutput, "Normal", m, 3);
    vtkNew<vtkCellArray> links;
    for (vtkIdType i = 0; i < m; ++i)
    {
      const auto& cp = controls[i];
      controlPoints->SetPoint(i, cp.position.data());
      cpBranch->SetValue(i, cp.branch);
      cpAbscissa->SetValue(i, cp.s);
      cpRadius->SetValue(i, cp.radius);
      cpJunction->SetValue(i, cp.junction);
      cpEnd->SetValue(i, cp.endpoint);
      cpTangent->SetTuple(i, cp.tangent.data());
      cpNormal->SetTuple(i, cp.normal.data());
      for (int j : cp.neighbours)
      {
        if (j > i)
        {
          const vtkIdType link[2] = { i, j };
          links->InsertNextCell(2, link);
        }
      }
    }
    controlOutput->SetPoints(controlPoints);
    controlOutput->SetLines(links);
    addCount(controlOutput, "NumberOfBranches", static_cast<int>(tree.branches().size()));
    addCount(controlOutput, "NumberOfJunctions", tree.numberOfJunctions());
    addCount(controlOutput, "NumberOfEnds", tree.numberOfEnds());
  }
  catch (const vesselmorph::InputError& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

void vtkVesselModelFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ControlPointSpacing: " << this->ControlPointSpacing << "\n";
  os << indent << "AbsoluteSpacing: " << this->AbsoluteSpacing << "\n";
  os << indent << "OverlapTolerance: " << this->OverlapTolerance << "\n";
}
