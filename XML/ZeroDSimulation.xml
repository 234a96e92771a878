<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ZeroDSimulation" class="vtkZeroDSimulationFilter" label="ZeroD Simulation">
      <Documentation short_help="Lumped-parameter blood flow along the centerlines."
                     long_help="Builds a 0D model from the (morphed) centerlines and solves it.">
        Builds a 0D model from the centerlines as SimVascular's reduced-order pipeline does (a
        BloodVessel per segment with Poiseuille resistance, inductance, compliance and a
        stenosis coefficient; branches split where the area drops below the stenosis
        threshold; normal junctions; steady inflow; resistance or RCR outlets sharing the total
        resistance by Murray's law) and solves it with the svZeroDSolver-compatible solver.
        Connect output port 1 of a VesselMorph tool so it re-runs after each edit. Output 0:
        flow and pressure (dyn/cm^2 and mmHg) at the inlet and the outlets over time. Output 1:
        the centerlines with Pressure (mean), PressureMin, PressureMax, PressureMmHg, Flow,
        FlowMin and FlowMax over the cycle per point, to colour the vessel by pressure drop.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>Centerlines with a radius array.</Documentation>
      <Hints><VesselMorphPort name="Centerlines" /></Hints>
      </InputProperty>
      <DoubleVectorProperty name="Inflow" command="SetInflow" number_of_elements="1" default_values="5">
        <Documentation>Steady (or mean, with Pulsatile) inflow (cm^3/s).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="InflowFile" command="SetInflowFile" number_of_elements="1" default_values="">
        <FileListDomain name="files" />
        <Hints><FileChooser extensions="flow" file_description="SimVascular inflow" /></Hints>
        <Documentation>A SimVascular .flow file (time and flow per line, one cardiac cycle). Empty: the built-in or steady inflow.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ModelFileName" command="SetModelFileName" number_of_elements="1" default_values=""
                            panel_visibility="advanced">
        <FileListDomain name="files" />
        <Hints><FileChooser extensions="json" file_description="svZeroDSolver model" /><AcceptAnyFile /></Hints>
        <Documentation>When set, the built 0D model is also saved there as svZeroDSolver JSON.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="Pulsatile" command="SetPulsatile" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Without an inflow file: a built-in physiological waveform of mean Inflow (on) or steady Inflow (off).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CardiacPeriod" command="SetCardiacPeriod" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0.01" />
        <Documentation>Period (s) of the built-in waveform.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfCycles" command="SetNumberOfCycles" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="1" max="1000" />
        <Documentation>Cardiac cycles simulated; the last one is output.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PointsPerCycle" command="SetPointsPerCycle" number_of_elements="1" default_values="200"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="2" max="100000" />
        <Documentation>Time points per cardiac cycle.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="TotalResistance" command="SetTotalResistance" number_of_elements="1" default_values="1000">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Total outlet resistance (dyn s/cm^5), split over the outlets by Murray's law.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TotalCompliance" command="SetTotalCompliance" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Total outlet compliance (cm^5/dyn). 0: resistance outlets; positive: RCR outlets with Rp = 0.09 R and Rd = 0.91 R of each outlet's resistance and the compliance shared by Murray's law.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StenosisThreshold" command="SetStenosisThreshold" number_of_elements="1" default_values="0.1"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="0.9" />
        <Documentation>Relative area drop (below a branch's median area) that makes a separate stenosis vessel.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Density" command="SetDensity" number_of_elements="1" default_values="1.06" panel_visibility="advanced">
        <Documentation>Blood density (g/cm^3).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Viscosity" command="SetViscosity" number_of_elements="1" default_values="0.04" panel_visibility="advanced">
        <Documentation>Blood viscosity (dyn s/cm^2).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Units" command="SetUnits" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="cm" />
          <Entry value="1" text="mm" />
        </EnumerationDomain>
        <Documentation>Units of the model's coordinates (the 0D model is in cgs).</Documentation>
      </IntVectorProperty>
      <OutputPort name="FlowAndPressure" index="0" />
      <OutputPort name="Centerlines" index="1" />
      <Hints>
        <ShowInMenu category="VesselMorph" icon=":/VesselMorph/Icons/ZeroDSimulation.svg" />
        <View type="XYChartView" port="0" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
