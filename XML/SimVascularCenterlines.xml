<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="SimVascularCenterlines" class="vtkSimVascularCenterlinesFilter" label="SimVascular Centerlines">
      <Documentation short_help="SimVascular-style centerline arrays (BranchId, BifurcationId, Path, CenterlineSectionArea, ...) from VMTK or 3D Slicer centerlines."
                     long_help="Turns VMTK, 3D Slicer or SimVascular centerlines into one tree with SimVascular's reduced-order arrays.">
        Input: centerlines from vmtkcenterlines (one path per outlet, overlapping along shared
        trunks), vmtkbranchextractor (CenterlineIds, TractIds, Blanking, GroupIds), 3D Slicer's
        VMTK extension (Radius) or SimVascular. Optional Surface: the vessel surface, to measure
        CenterlineSectionArea as the plane section normal to the centerline (else pi r^2) and the
        radius when the centerlines have none. Output: one tree of two-point lines, every place once,
        with BranchId (-1 inside junction regions), BifurcationId (-1 inside branches), Path (arc
        length from the start of each branch or junction region), CenterlineId (one 0/1 component
        per inlet-to-outlet path, in the input's order), GlobalNodeId, MaximumInscribedSphereRadius,
        CenterlineSectionArea and CenterlineSectionClosed (1 where the area was measured). A junction region covers, on each branch meeting there, the
        stretch still inside the lumen of another branch meeting there. The input's other point
        arrays are kept (from the nearest input point on the same branch); its cell arrays are
        dropped. Every VesselMorph tool and the 0D model accept the result.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet" /></DataTypeDomain>
        <Documentation>The centerlines: lines or polylines (vtkPolyData or vtkUnstructuredGrid).</Documentation>
      </InputProperty>
      <InputProperty name="Surface" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>Optional: the vessel surface, for section areas (and the radius when the centerlines carry none).</Documentation>
        <Hints><Optional /></Hints>
      </InputProperty>
      <DoubleVectorProperty name="OverlapTolerance" command="SetOverlapTolerance" number_of_elements="1" default_values="0.25"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.01" max="2" />
        <Documentation>Centerline paths closer than this fraction of the local radius are merged as one vessel.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="VesselMorph" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
