#include "vtkZeroDModelReader.h"

#include "ZeroDJson.h"
#include "ZeroDSolver.h"

#include "vtkDoubleArray.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"

#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkZeroDModelReader);

vtkZeroDModelReader::vtkZeroDModelReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkZeroDModelReader::~vtkZeroDModelReader()
{
  this->SetFileName(nullptr);
}

int vtkZeroDModelReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkTable* table = vtkTable::GetData(outputVector, 0);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName: set the svZeroDSolver JSON file to open.");
    return 0;
  }
  try
  {
    const auto result = vesselmorph::zerod::solve(vesselmorph::zerod::readModelFile(this->FileName));
    const auto rows = static_cast<vtkIdType>(result.times.size());
    auto column = [&](const std::string& name, const auto& value) {
      vtkNew<vtkDoubleArray> array;
      array->SetName(name.c_str());
      array->SetNumberOfTuples(rows);
      for (vtkIdType j = 0; j < rows; ++j)
      {
        array->SetValue(j, value(j));
      }
      table->AddColumn(array);
    };
    column("Time", [&](vtkIdType j) { return result.times[j]; });
    for (const auto& v : result.vessels)
    {
      column("flow_in " + v.name, [&](vtkIdType j) { return result.y(v.flowIn, j); });
      column("flow_out " + v.name, [&](vtkIdType j) { return result.y(v.flowOut, j); });
      column("pressure_in " + v.name, [&](vtkIdType j) { return result.y(v.pressureIn, j); });
      column("pressure_out " + v.name, [&](vtkIdType j) { return result.y(v.pressureOut, j); });
    }
  }
  catch (const std::exception& e) // input, unsupported-feature and solver errors, unreadable files
  {
    vtkErrorMacro(<< e.what()); // the message names the file
    return 0;
  }
  return 1;
}

void vtkZeroDModelReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
