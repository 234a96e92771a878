<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="ZeroDModelReader" class="vtkZeroDModelReader" label="ZeroD Model Reader">
      <Documentation short_help="Open and solve an svZeroDSolver JSON model."
                     long_help="Reads an svZeroDSolver JSON input and solves it with VesselMorph's compatible solver.">
        Opens an svZeroDSolver JSON model (simulation_parameters, vessels, junctions,
        boundary_conditions, and the closed-loop blocks) and solves it. The output table holds
        the output times and every vessel's flow_in, flow_out, pressure_in and pressure_out.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" animateable="0">
        <FileListDomain name="files" />
        <Documentation>The svZeroDSolver JSON file.</Documentation>
      </StringVectorProperty>
      <Hints>
        <ReaderFactory extensions="json" file_description="svZeroDSolver model" />
        <View type="XYChartView" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
