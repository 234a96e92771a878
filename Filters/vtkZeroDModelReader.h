/**
 * @class vtkZeroDModelReader
 * @brief Opens an svZeroDSolver JSON model and solves it.
 *
 * Output: a table with the output times and, for every vessel, its inlet and outlet flow
 * (cm^3/s) and pressure (dyn/cm^2), named "<quantity> <vessel>" as svZeroDSolver's columns
 * flow_in, flow_out, pressure_in, pressure_out. Malformed or unsupported models fail the
 * request with the solver's message (which names the block and key).
 */
#ifndef vtkZeroDModelReader_h
#define vtkZeroDModelReader_h

#include "vtkTableAlgorithm.h"

#include "VesselMorphFiltersModule.h" // for export macro

class VESSELMORPHFILTERS_EXPORT vtkZeroDModelReader : public vtkTableAlgorithm
{
public:
  static vtkZeroDModelReader* New();
  vtkTypeMacro(vtkZeroDModelReader, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The svZeroDSolver JSON file. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

protected:
  vtkZeroDModelReader();
  ~vtkZeroDModelReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;

private:
  vtkZeroDModelReader(const vtkZeroDModelReader&) = delete;
  void operator=(const vtkZeroDModelReader&) = delete;
};

#endif
