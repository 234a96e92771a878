<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="VesselModel" class="vtkVesselModelFilter" label="Vessel Model">
      <Documentation short_help="The vessel tree, control points and surface binding that VesselMorph edits."
                     long_help="Merges the centerlines into one tree and binds the surface to it.">
        Inputs: the vessel surface (Input) and its centerlines (Centerlines) in SimVascular's or
        VMTK's convention; paths that overlap along shared trunks are merged into one tree of
        branches and junctions. Outputs: the surface with BranchId, Abscissa,
        CenterlineDistance and CapId per vertex; the merged tree (one polyline per branch with
        its radius); the control points with junction and end flags, tangents and
        rotation-minimizing frames. Without a radius array the lumen radius is measured from
        the surface.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The vessel surface.</Documentation>
      </InputProperty>
      <InputProperty name="Centerlines" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet" /></DataTypeDomain>
        <Documentation>The centerlines: lines or polylines (vtkPolyData or vtkUnstructuredGrid).</Documentation>
      <Hints><Optional /><VesselMorphPort name="Centerlines" /></Hints>
      </InputProperty>
      <DoubleVectorProperty name="ControlPointSpacing" command="SetControlPointSpacing" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="0.05" max="100" />
        <Documentation>Control-point spacing in multiples of each branch's mean radius.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AbsoluteSpacing" command="SetAbsoluteSpacing" number_of_elements="1" default_values="0"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Control-point spacing in model units; 0 uses Control Point Spacing.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="OverlapTolerance" command="SetOverlapTolerance" number_of_elements="1" default_values="0.25"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="2" />
        <Documentation>Centerline paths closer than this fraction of the local radius are merged as one vessel.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Surface" index="0" />
      <OutputPort name="Tree" index="1" />
      <OutputPort name="ControlPoints" index="2" />
      <Hints>
        <ShowInMenu category="VesselMorph" icon=":/VesselMorph/Icons/VesselModel.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
