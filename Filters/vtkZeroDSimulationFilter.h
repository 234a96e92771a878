/**
 * @class vtkZeroDSimulationFilter
 * @brief Builds a 0D (lumped-parameter) model from centerlines and solves it.
 *
 * Input 0: centerlines (vtkPolyData, SimVascular or VMTK convention) with a radius array — for
 * instance output port 1 of a VesselMorph tool, so the simulation re-runs after each edit.
 * Optional input 1 (Surface): the capped surface with ModelFaceID (output port 0 of the same
 * tool); with a FaceNamesFile its cap faces name the inlet and outlets (each cap goes to the
 * centerline end nearest its centroid), and the outlets can take SimVascular rcrt.dat /
 * resistance.dat values. The model follows SimVascular's reduced-order pipeline (see
 * vesselmorph::zerod::buildFromTree): a BloodVessel per segment (R, C, L, stenosis coefficient),
 * branches split at stenoses, the inflow, and outlets as OutletType chooses; it is solved with the
 * svZeroDSolver-compatible generalized-alpha solver.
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

namespace vesselmorph
{
class VesselTree;
struct CenterlineInput;
namespace zerod
{
struct BuilderOptions;
struct CoronaryValues;
}
}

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

  enum OutletTypes
  {
    MURRAY = 0,  ///< TotalResistance (and TotalCompliance) split by Murray's law
    FILES = 1,   ///< every outlet from RCRFile / ResistanceFile, by cap face name
    CORONARY = 2 ///< CoronaryOutlets (all when empty) coronary; the others from the files or Murray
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
  /**
   * SimVascular face names of the Surface input's ModelFaceID: a model file (.mdl) or a
   * .vtp.facenames file. Empty (default): the inlet is INFLOW and outlets OUTLET_<vessel>.
   */
  vtkSetStringMacro(FaceNamesFile);
  vtkGetStringMacro(FaceNamesFile);
  ///@}

  ///@{
  /** How outlets are set: MURRAY (default), FILES or CORONARY (see OutletTypes). */
  vtkSetClampMacro(OutletType, int, MURRAY, CORONARY);
  vtkGetMacro(OutletType, int);
  ///@}

  ///@{
  /** SimVascular rcrt.dat (RCR per cap face) and resistance.dat ("face R" lines) files. */
  vtkSetStringMacro(RCRFile);
  vtkGetStringMacro(RCRFile);
  vtkSetStringMacro(ResistanceFile);
  vtkGetStringMacro(ResistanceFile);
  ///@}

  ///@{
  /**
   * With OutletType CORONARY: the cap face names (separated by spaces) of the coronary outlets;
   * empty: every outlet. Their values (cgs): Ra, Ca, Ram, Cim, Rv, intramyocardial pressure Pim
   * and venous pressure Pv (svZeroDSolver's CORONARY Ra1, Ca, Ra2, Cc, Rv1, Pim, P_v).
   */
  vtkSetStringMacro(CoronaryOutlets);
  vtkGetStringMacro(CoronaryOutlets);
  vtkSetClampMacro(CoronaryRa, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CoronaryRa, double);
  vtkSetClampMacro(CoronaryCa, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CoronaryCa, double);
  vtkSetClampMacro(CoronaryRam, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CoronaryRam, double);
  vtkSetClampMacro(CoronaryCim, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CoronaryCim, double);
  vtkSetClampMacro(CoronaryRv, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CoronaryRv, double);
  vtkSetMacro(CoronaryPim, double);
  vtkGetMacro(CoronaryPim, double);
  vtkSetMacro(CoronaryPv, double);
  vtkGetMacro(CoronaryPv, double);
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

  /**
   * The vessel tree, its ends named after their cap faces and the outlet conditions OutletType
   * asks for; with outlet files, rooted at the one cap they give no condition.
   */
  vesselmorph::VesselTree ChooseOutlets(const vesselmorph::CenterlineInput& centerlines, vtkPolyData* surface,
    vesselmorph::zerod::BuilderOptions& options);
  vesselmorph::zerod::CoronaryValues CoronaryParameters() const;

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
  char* FaceNamesFile = nullptr;
  int OutletType = MURRAY;
  char* RCRFile = nullptr;
  char* ResistanceFile = nullptr;
  char* CoronaryOutlets = nullptr;
  double CoronaryRa = 100.0;
  double CoronaryCa = 1e-4;
  double CoronaryRam = 100.0;
  double CoronaryCim = 1e-4;
  double CoronaryRv = 100.0;
  double CoronaryPim = 0.0;
  double CoronaryPv = 0.0;

private:
  vtkZeroDSimulationFilter(const vtkZeroDSimulationFilter&) = delete;
  void operator=(const vtkZeroDSimulationFilter&) = delete;
};

#endif
