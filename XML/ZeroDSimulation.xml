<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="ZeroDSimulation" class="vtkZeroDSimulationFilter" label="ZeroD Simulation">
      <Documentation short_help="Lumped-parameter blood flow along the centerlines."
                     long_help="Builds a 0D model from the (morphed) centerlines and solves it.">
        Builds a 0D model from the centerlines as SimVascular's reduced-order pipeline does (a
        BloodVessel per segment with Poiseuille resistance, inductance, compliance and a
        stenosis coefficient; branches split where the area drops below the stenosis
        threshold; normal junctions; the inflow; resistance or RCR outlets sharing the total
        resistance by Murray's law, or the outlets of SimVascular rcrt.dat / resistance.dat files,
        or coronary outlets) and solves it with the svZeroDSolver-compatible solver. Give the
        capped surface (ModelFaceID) as Surface and a .mdl or .facenames file to name the inlet
        and outlets after their cap faces.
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
      <InputProperty name="Surface" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Hints><Optional /></Hints>
        <Documentation>Optional: the capped surface with ModelFaceID (port 0 of the same VesselMorph tool). With a face names file, each cap face names the centerline end nearest its centroid.</Documentation>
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
      <StringVectorProperty name="FaceNamesFile" command="SetFaceNamesFile" number_of_elements="1" default_values="">
        <FileListDomain name="files" />
        <Hints><FileChooser extensions="mdl facenames" file_description="SimVascular face names" /></Hints>
        <Documentation>SimVascular face names of the Surface's ModelFaceID: a model file (.mdl) or a .vtp.facenames file. The inlet and outlets are then named after their cap faces in the table and the saved model. Empty: INFLOW and OUTLET_[vessel].</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="OutletType" command="SetOutletType" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Murray" />
          <Entry value="1" text="Files" />
          <Entry value="2" text="Coronary" />
        </EnumerationDomain>
        <Documentation>Murray: the total resistance (and compliance) split over the outlets by Murray's law. Files: every outlet from the RCR and resistance files, by cap face name (needs the face names and the Surface). Coronary: the coronary outlets (all when Coronary Outlets is empty) get the coronary values; the others come from the files when set, else from Murray's split.</Documentation>
      </IntVectorProperty>
      <StringVectorProperty name="RCRFile" command="SetRCRFile" number_of_elements="1" default_values="">
        <FileListDomain name="files" />
        <Hints><FileChooser extensions="dat" file_description="SimVascular rcrt.dat" /></Hints>
        <Documentation>SimVascular rcrt.dat: per outlet its cap face name, Rp, C, Rd and the distal pressure table (t Pd).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ResistanceFile" command="SetResistanceFile" number_of_elements="1" default_values="">
        <FileListDomain name="files" />
        <Hints><FileChooser extensions="dat" file_description="SimVascular resistance.dat" /></Hints>
        <Documentation>SimVascular resistance.dat: lines "face_name R" (optionally a third column, the distal pressure).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="CoronaryOutlets" command="SetCoronaryOutlets" number_of_elements="1" default_values="">
        <Documentation>With Outlet Type Coronary: the cap face names of the coronary outlets, separated by spaces; empty: every outlet.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="CoronaryRa" label="Coronary Ra" command="SetCoronaryRa" number_of_elements="1" default_values="100" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Coronary arterial resistance Ra (dyn s/cm^5).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CoronaryCa" label="Coronary Ca" command="SetCoronaryCa" number_of_elements="1" default_values="1e-4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Coronary arterial compliance Ca (cm^5/dyn).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CoronaryRam" label="Coronary Ram" command="SetCoronaryRam" number_of_elements="1" default_values="100" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Coronary microvascular resistance Ram (dyn s/cm^5).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CoronaryCim" label="Coronary Cim" command="SetCoronaryCim" number_of_elements="1" default_values="1e-4" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Coronary intramyocardial compliance Cim (cm^5/dyn, positive).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CoronaryRv" label="Coronary Rv" command="SetCoronaryRv" number_of_elements="1" default_values="100" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Coronary venous resistance Rv (dyn s/cm^5, positive).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CoronaryPim" label="Coronary Pim" command="SetCoronaryPim" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>Intramyocardial pressure Pim (dyn/cm^2, constant).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CoronaryPv" label="Coronary Pv" command="SetCoronaryPv" number_of_elements="1" default_values="0" panel_visibility="advanced">
        <Documentation>Venous pressure Pv (dyn/cm^2).</Documentation>
      </DoubleVectorProperty>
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
