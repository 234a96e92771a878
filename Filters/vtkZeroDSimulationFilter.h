/**
 * @class vtkZeroDSimulationFilter
 * @brief Builds a 0D (lumped-parameter) model from centerlines and solves it.
 *
 * Input: centerlines (vtkPolyData, SimVascular or VMTK convention) with a radius array — for
 * instance output port 1 of a VesselMorph tool, so the simulation re-runs after each edit.
 * The model follows SimVascular's reduced-order pipeline (see vesselmorph::zerod::buildFromTree):
 * a BloodVessel per segment (R, C, L, stenosis coefficient), branches split at stenoses, a
 * steady inflow and resistance outlets sharing TotalResistance by Murray's law; it is solved
 * with the svZeroDSolver-compatible generalized-alpha solver.
 *
 * Output port 0: a table of time with flow (cm^3/s) and pressure (dyn/cm^2 and mmHg) at the
 * inlet and every outlet. Output port 1: the input centerlines with point arrays Pressure,
 * PressureMin, PressureMax, PressureMmHg (interpolated along each vessel) and Flow, FlowMin,
 * FlowMax (over the output cycle).
 */
#ifndef vtkZeroDSimulationFilter_h
#define vtkZeroDSimulationFilter_h

#include "vtkPolyDataAlgorithm.h"

#include "VesselMorphFiltersModule.h" // for export macro

class VESSELMORPHFILTERS_EXPORT vtkZeroDSimulationFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkZeroDSimulationFilter* New();
  vtkTypeMacro(vtkZeroDSimulationFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum UnitsType
  {
    CENTIMETRES = 0,
    MILLIMETRES = 1
  };

  ///@{
  /** Steady inflow in cm^3/s (default 5). */
  vtkSetMacro(Inflow, double);
  vtkGetMacro(Inflow, double);
  ///@}

  ///@{
  /**
   * Inflow over a cardiac cycle: a SimVascular .flow file (time, flow per line) when InflowFile
   * is set; otherwise, with Pulsatile on, a built-in physiological waveform of mean Inflow and
   * period CardiacPeriod; otherwise the steady Inflow.
   */
  vtkSetStringMacro(InflowFile);
  vtkGetStringMacro(InflowFile);
  vtkSetMacro(Pulsatile, vtkTypeBool);
  vtkGetMacro(Pulsatile, vtkTypeBool);
  vtkBooleanMacro(Pulsatile, vtkTypeBool);
  vtkSetMacro(CardiacPeriod, double);
  vtkGetMacro(CardiacPeriod, double);
  ///@}

  ///@{
  /**
   * When set, the built model is also saved there as svZeroDSolver JSON (written to a temporary
   * name first, then renamed), so svZeroDSolver or vesselmorph-zerod can run it.
   */
  vtkSetStringMacro(ModelFileName);
  vtkGetStringMacro(ModelFileName);
  ///@}

  ///@{
  /** Cardiac cycles simulated (the last is output, default 3) and time points per cycle (default 200). */
  vtkSetClampMacro(NumberOfCycles, int, 1, 1000);
  vtkGetMacro(NumberOfCycles, int);
  vtkSetClampMacro(PointsPerCycle, int, 2, 100000);
  vtkGetMacro(PointsPerCycle, int);
  ///@}

  ///@{
  /** Total outlet resistance in dyn s/cm^5, split over the outlets by Murray's law (default 1000). */
  vtkSetMacro(TotalResistance, double);
  vtkGetMacro(TotalResistance, double);
  ///@}

  ///@{
  /**
   * Total outlet compliance in cm^5/dyn (default 0: resistance outlets). When positive, outlets
   * are RCR: Rp = 0.09 R_i, Rd = 0.91 R_i, compliance shared in proportion to r_i^3.
   */
  vtkSetMacro(TotalCompliance, double);
  vtkGetMacro(TotalCompliance, double);
  ///@}

  ///@{
  /** Relative area drop below the branch's median that makes a stenosis segment (default 0.1). */
  vtkSetClampMacro(StenosisThreshold, double, 0.01, 0.9);
  vtkGetMacro(StenosisThreshold, double);
  ///@}

  ///@{
  /** Blood density (g/cm^3, default 1.06) and viscosity (dyn s/cm^2, default 0.04). */
  vtkSetMacro(Density, double);
  vtkGetMacro(Density, double);
  vtkSetMacro(Viscosity, double);
  vtkGetMacro(Viscosity, double);
  ///@}

  ///@{
  /** Units of the model's coordinates: CENTIMETRES (default) or MILLIMETRES. */
  vtkSetClampMacro(Units, int, CENTIMETRES, MILLIMETRES);
  vtkGetMacro(Units, int);
  ///@}

protected:
  vtkZeroDSimulationFilter();
  ~vtkZeroDSimulationFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Inflow = 5.0;
  char* InflowFile = nullptr;
  char* ModelFileName = nullptr;
  vtkTypeBool Pulsatile = false;
  double CardiacPeriod = 1.0;
  int NumberOfCycles = 3;
  int PointsPerCycle = 200;
  double TotalResistance = 1000.0;
  double TotalCompliance = 0.0;
  double StenosisThreshold = 0.1;
  double Density = 1.06;
  double Viscosity = 0.04;
  int Units = CENTIMETRES;

private:
  vtkZeroDSimulationFilter(const vtkZeroDSimulationFilter&) = delete;
  void operator=(const vtkZeroDSimulationFilter&) = delete;
};

#endif
