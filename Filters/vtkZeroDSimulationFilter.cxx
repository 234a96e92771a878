#include "vtkZeroDSimulationFilter.h"

#include "ZeroDJson.h"
#include "ZeroDModelBuilder.h"
#include "ZeroDSolver.h"
#include "vtkVesselMorphConversion.h"

#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <cstdio>
#include <fstream>
#include <string>

vtkStandardNewMacro(vtkZeroDSimulationFilter);

namespace
{
constexpr double DynPerMmHg = 1333.22;

vtkDoubleArray* addColumn(vtkTable* table, const std::string& name, vtkIdType rows)
{
  vtkNew<vtkDoubleArray> column;
  column->SetName(name.c_str());
  column->SetNumberOfTuples(rows);
  table->AddColumn(column);
  return column;
}
}

vtkZeroDSimulationFilter::vtkZeroDSimulationFilter()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MaximumInscribedSphereRadius");
}

vtkZeroDSimulationFilter::~vtkZeroDSimulationFilter()
{
  this->SetInflowFile(nullptr);
  this->SetModelFileName(nullptr);
}

int vtkZeroDSimulationFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkZeroDSimulationFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkTable" : "vtkPolyData");
  return 1;
}

int vtkZeroDSimulationFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* centerlines = vtkPolyData::GetData(inputVector[0], 0);
  vtkTable* table = vtkTable::GetData(outputVector, 0);
  vtkPolyData* coloured = vtkPolyData::GetData(outputVector, 1);
  try
  {
    vtkDataArray* selected = this->GetInputArrayToProcess(0, inputVector);
    vtkDataArray* radius = vesselmorph::findRadiusArray(centerlines, selected ? selected->GetName() : nullptr);
    const auto tree = vesselmorph::VesselTree::fromCenterlines(vesselmorph::toCenterlineInput(centerlines, radius));
    vesselmorph::zerod::BuilderOptions options;
    options.inflow = this->Inflow;
    options.totalResistance = this->TotalResistance;
    options.totalCompliance = this->TotalCompliance;
    options.stenosisThreshold = this->StenosisThreshold;
    options.density = this->Density;
    options.viscosity = this->Viscosity;
    options.lengthScale = this->Units == MILLIMETRES ? 0.1 : 1.0;
    options.cardiacCycles = this->NumberOfCycles;
    options.pointsPerCycle = this->PointsPerCycle;
    if (this->InflowFile && *this->InflowFile)
    {
      std::ifstream file(this->InflowFile);
      if (!file)
      {
        throw vesselmorph::InputError(std::string("cannot open the inflow file ") + this->InflowFile);
      }
      const auto waveform = vesselmorph::zerod::readFlowFile(file);
      options.inflowTimes = waveform.times;
      options.inflowValues = waveform.flows;
    }
    else if (this->Pulsatile)
    {
      const auto waveform = vesselmorph::zerod::physiologicalWaveform(this->Inflow, this->CardiacPeriod, 101);
      options.inflowTimes = waveform.times;
      options.inflowValues = waveform.flows;
    }
    const auto built = vesselmorph::zerod::buildFromTree(tree, options);
    if (this->ModelFileName && *this->ModelFileName)
    {
      // Never leave a half-written file in place of a good one.
      const std::string target = this->ModelFileName, partial = target + ".partial";
      vesselmorph::zerod::writeModelFile(built.model, partial);
      if (std::rename(partial.c_str(), target.c_str()) != 0)
      {
        std::remove(partial.c_str());
        throw vesselmorph::InputError("cannot write the 0D model to " + target);
      }
    }
    this->UpdateProgress(0.3);
    const auto result = vesselmorph::zerod::solve(built.model);
    this->UpdateProgress(0.9);

    const auto rows = static_cast<vtkIdType>(result.times.size());
    auto* time = addColumn(table, "Time", rows);
    for (vtkIdType j = 0; j < rows; ++j)
    {
      time->SetValue(j, result.times[j]);
    }
    auto addPlace = [&](const std::string& name, int flowVariable, int pressureVariable) {
      auto* flow = addColumn(table, "Flow " + name, rows);
      auto* pressure = addColumn(table, "Pressure " + name, rows);
      auto* mmHg = addColumn(table, "Pressure (mmHg) " + name, rows);
      for (vtkIdType j = 0; j < rows; ++j)
      {
        flow->SetValue(j, result.y(flowVariable, j));
        pressure->SetValue(j, result.y(pressureVariable, j));
        mmHg->SetValue(j, result.y(pressureVariable, j) / DynPerMmHg);
      }
    };
    std::vector<const vesselmorph::zerod::Result::VesselVariables*> vessels;
    for (const auto& segment : built.segments)
    {
      vessels.push_back(result.findVessel(segment.name));
    }
    addPlace(built.inlet, vessels.front()->flowIn, vessels.front()->pressureIn);
    for (size_t k = 0; k < built.segments.size(); ++k)
    {
      const auto& name = built.model.vessels[k].outletBoundary;
      if (!name.empty())
      {
        addPlace(name, vessels[k]->flowOut, vessels[k]->pressureOut);
      }
    }

    // Mean, minimum and maximum over the cycle along the centerline, interpolated between each
    // vessel's ends (pressure) or taken at its inlet (flow).
    coloured->ShallowCopy(centerlines);
    const vtkIdType n = centerlines->GetNumberOfPoints();
    const char* names[] = { "Pressure", "PressureMin", "PressureMax", "PressureMmHg", "Flow", "FlowMin", "FlowMax" };
    std::vector<vtkSmartPointer<vtkDoubleArray>> arrays;
    for (const char* name : names)
    {
      auto array = vtkSmartPointer<vtkDoubleArray>::New();
      array->SetName(name);
      array->SetNumberOfTuples(n);
      array->Fill(0.0);
      coloured->GetPointData()->AddArray(array);
      arrays.push_back(array);
    }
    const auto& where = tree.inputLocations();
    for (vtkIdType i = 0; i < n; ++i)
    {
      for (size_t k = 0; k < built.segments.size(); ++k)
      {
        const auto& segment = built.segments[k];
        if (segment.branch != where[i].branch || where[i].s < segment.begin || where[i].s > segment.end)
        {
          continue;
        }
        const double w = segment.end > segment.begin ? (where[i].s - segment.begin) / (segment.end - segment.begin) : 0.0;
        const Eigen::VectorXd p =
          (1.0 - w) * result.y.row(vessels[k]->pressureIn).transpose() + w * result.y.row(vessels[k]->pressureOut).transpose();
        const Eigen::VectorXd q = result.y.row(vessels[k]->flowIn).transpose();
        const double values[] = { p.mean(), p.minCoeff(), p.maxCoeff(), p.mean() / DynPerMmHg, q.mean(), q.minCoeff(),
          q.maxCoeff() };
        for (size_t a = 0; a < arrays.size(); ++a)
        {
          arrays[a]->SetValue(i, values[a]);
        }
        break;
      }
    }
  }
  catch (const std::runtime_error& e) // vessel-model and 0D input errors, solver failures
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  return 1;
}

void vtkZeroDSimulationFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Inflow: " << this->Inflow << "\n";
  os << indent << "InflowFile: " << (this->InflowFile ? this->InflowFile : "(none)") << "\n";
  os << indent << "ModelFileName: " << (this->ModelFileName ? this->ModelFileName : "(none)") << "\n";
  os << indent << "Pulsatile: " << (this->Pulsatile ? "on" : "off") << "\n";
  os << indent << "CardiacPeriod: " << this->CardiacPeriod << "\n";
  os << indent << "NumberOfCycles: " << this->NumberOfCycles << "\n";
  os << indent << "PointsPerCycle: " << this->PointsPerCycle << "\n";
  os << indent << "TotalResistance: " << this->TotalResistance << "\n";
  os << indent << "TotalCompliance: " << this->TotalCompliance << "\n";
  os << indent << "StenosisThreshold: " << this->StenosisThreshold << "\n";
  os << indent << "Density: " << this->Density << "\n";
  os << indent << "Viscosity: " << this->Viscosity << "\n";
  os << indent << "Units: " << (this->Units == CENTIMETRES ? "cm" : "mm") << "\n";
}
