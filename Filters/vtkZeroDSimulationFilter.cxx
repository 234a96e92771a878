#include "vtkZeroDSimulationFilter.h"

#include "FaceNames.h"
#include "ZeroDJson.h"
#include "ZeroDModelBuilder.h"
#include "ZeroDOutlets.h"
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

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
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

bool isSet(const char* text)
{
  return text && *text;
}

/** The outlets of a SimVascular boundary-condition file, messages prefixed with its path. */
template <typename Read>
std::vector<vesselmorph::zerod::BoundaryCondition> readOutletFile(const char* path, Read read)
{
  std::ifstream file(path);
  if (!file)
  {
    throw vesselmorph::InputError(std::string("cannot open the boundary-condition file ") + path);
  }
  try
  {
    return read(file);
  }
  catch (const vesselmorph::InputError& e)
  {
    throw vesselmorph::InputError(std::string(path) + ": " + e.what());
  }
}
}

vtkZeroDSimulationFilter::vtkZeroDSimulationFilter()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "MaximumInscribedSphereRadius");
}

vtkZeroDSimulationFilter::~vtkZeroDSimulationFilter()
{
  this->SetInflowFile(nullptr);
  this->SetModelFileName(nullptr);
  this->SetFaceNamesFile(nullptr);
  this->SetRCRFile(nullptr);
  this->SetResistanceFile(nullptr);
  this->SetCoronaryOutlets(nullptr);
}

int vtkZeroDSimulationFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

vesselmorph::VesselTree vtkZeroDSimulationFilter::ChooseOutlets(
  const vesselmorph::CenterlineInput& centerlines, vtkPolyData* surface, vesselmorph::zerod::BuilderOptions& options)
{
  using vesselmorph::InputError;
  namespace zerod = vesselmorph::zerod;
  auto tree = vesselmorph::VesselTree::fromCenterlines(centerlines);
  std::istringstream coronaryList(isSet(this->CoronaryOutlets) ? this->CoronaryOutlets : "");
  const std::vector<std::string> coronaryNames{ std::istream_iterator<std::string>(coronaryList), {} };
  const bool allCoronary = this->OutletType == CORONARY && coronaryNames.empty();
  const bool files = isSet(this->RCRFile) || isSet(this->ResistanceFile);
  const bool named = this->OutletType == FILES || (this->OutletType == CORONARY && !allCoronary);
  if (this->OutletType == FILES && !files)
  {
    throw InputError("OutletType Files needs an RCRFile (rcrt.dat) or a ResistanceFile (resistance.dat)");
  }
  if (this->OutletType == CORONARY && !(this->CoronaryCim > 0.0 && this->CoronaryRv > 0.0))
  {
    throw InputError("coronary outlets need a positive CoronaryCim and CoronaryRv");
  }
  if (named && !isSet(this->FaceNamesFile))
  {
    throw InputError("outlets are chosen by their cap face names: set FaceNamesFile (.mdl or .facenames) and the "
                     "Surface input with ModelFaceID");
  }
  std::map<int, vesselmorph::EndFace> caps;
  vesselmorph::FaceNames names;
  vesselmorph::SurfaceMesh mesh;
  if (isSet(this->FaceNamesFile))
  {
    if (!surface)
    {
      throw InputError("the face names need the Surface input (with ModelFaceID) to find the cap of each centerline end");
    }
    names = vesselmorph::readFaceNames(this->FaceNamesFile);
    mesh = vesselmorph::toSurfaceMesh(surface);
    caps = vesselmorph::matchCapsToEnds(tree, mesh, names);
  }
  std::vector<zerod::BoundaryCondition> conditions;
  if (named && isSet(this->RCRFile))
  {
    conditions = readOutletFile(this->RCRFile, zerod::readRcrtFile);
  }
  if (named && isSet(this->ResistanceFile))
  {
    const auto resistances = readOutletFile(this->ResistanceFile, zerod::readResistanceFile);
    conditions.insert(conditions.end(), resistances.begin(), resistances.end());
  }
  for (size_t k = 0; this->OutletType == CORONARY && k < coronaryNames.size(); ++k)
  {
    conditions.push_back(zerod::BoundaryCondition::coronary(coronaryNames[k], this->CoronaryParameters()));
  }
  if (named && files)
  {
    // The one cap without an outlet condition is the inlet, wherever the centerlines start.
    std::vector<std::pair<int, vesselmorph::EndFace>> free;
    std::string freeNames;
    for (const auto& cap : caps)
    {
      const std::string& name = cap.second.name;
      if (std::none_of(conditions.begin(), conditions.end(), [&](const auto& bc) { return bc.name == name; }))
      {
        free.push_back(cap);
        freeNames += (freeNames.empty() ? "\"" : ", \"") + name + "\"";
      }
    }
    if (free.size() > 1)
    {
      throw InputError("the cap faces " + freeNames +
        " have no outlet boundary condition in the files: only the inlet's cap may have none");
    }
    if (free.size() == 1 && free.front().first != tree.inletNode())
    {
      vesselmorph::TreeOptions rooted;
      rooted.inlet = free.front().second.centroid;
      tree = vesselmorph::VesselTree::fromCenterlines(centerlines, rooted);
      caps = vesselmorph::matchCapsToEnds(tree, mesh, names);
    }
  }
  for (const auto& [node, cap] : caps)
  {
    options.endNames[node] = cap.name;
  }
  if (named)
  {
    options.outletConditions = zerod::outletConditionsByEnd(tree, options.endNames, conditions, files);
  }
  for (size_t n = 0; allCoronary && n < tree.nodes().size(); ++n)
  {
    if (tree.nodes()[n].isEnd() && static_cast<int>(n) != tree.inletNode())
    {
      options.outletConditions[static_cast<int>(n)] = zerod::BoundaryCondition::coronary("", this->CoronaryParameters());
    }
  }
  return tree;
}

vesselmorph::zerod::CoronaryValues vtkZeroDSimulationFilter::CoronaryParameters() const
{
  vesselmorph::zerod::CoronaryValues v;
  v.Ra = this->CoronaryRa;
  v.Ca = this->CoronaryCa;
  v.Ram = this->CoronaryRam;
  v.Cim = this->CoronaryCim;
  v.Rv = this->CoronaryRv;
  v.Pim = this->CoronaryPim;
  v.Pv = this->CoronaryPv;
  return v;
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
    const auto tree = this->ChooseOutlets(
      vesselmorph::toCenterlineInput(centerlines, radius), vtkPolyData::GetData(inputVector[1], 0), options);
    if (isSet(this->InflowFile))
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
    if (isSet(this->ModelFileName))
    {
      // Never leave a half-written file in place of a good one.
      const std::string target = this->ModelFileName, partial = target + ".partial";
      try
      {
        vesselmorph::zerod::writeModelFile(built.model, partial);
      }
      catch (const std::runtime_error&)
      {
        std::error_code ignored;
        if (std::filesystem::is_regular_file(partial, ignored))
        {
          std::remove(partial.c_str()); // a partial file of ours, not whatever else holds the name
        }
        throw vesselmorph::InputError("cannot write the 0D model to " + target);
      }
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
  os << indent << "FaceNamesFile: " << (this->FaceNamesFile ? this->FaceNamesFile : "(none)") << "\n";
  const char* outletTypes[] = { "Murray", "Files", "Coronary" };
  os << indent << "OutletType: " << outletTypes[this->OutletType] << "\n";
  os << indent << "RCRFile: " << (this->RCRFile ? this->RCRFile : "(none)") << "\n";
  os << indent << "ResistanceFile: " << (this->ResistanceFile ? this->ResistanceFile : "(none)") << "\n";
  os << indent << "CoronaryOutlets: " << (this->CoronaryOutlets ? this->CoronaryOutlets : "(all)") << "\n";
  os << indent << "CoronaryRa: " << this->CoronaryRa << "\n";
  os << indent << "CoronaryCa: " << this->CoronaryCa << "\n";
  os << indent << "CoronaryRam: " << this->CoronaryRam << "\n";
  os << indent << "CoronaryCim: " << this->CoronaryCim << "\n";
  os << indent << "CoronaryRv: " << this->CoronaryRv << "\n";
  os << indent << "CoronaryPim: " << this->CoronaryPim << "\n";
  os << indent << "CoronaryPv: " << this->CoronaryPv << "\n";
}
