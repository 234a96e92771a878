<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="RemeshRegion" class="vtkRemeshRegionFilter" label="Remesh Region">
      <Documentation short_help="Isotropic remeshing (CGAL) of the region a shape tool moved; the rest of the surface kept exactly."
                     long_help="Remeshes the triangles that a Stenosis, Aneurysm or Tortuosity edit moved, keeping everything else and the face ids.">
        Input: the morphed surface (output 0 of a shape tool); Reference: the surface before the
        edit (same points and cells). The region is every triangle with a vertex that moved; it
        is remeshed with CGAL's isotropic remeshing toward Target Edge Length (0: the region's mean
        edge length before the edit), face by face (ModelFaceID or CellEntityIds). The region's
        border, face borders and open borders are protected: every point outside the region
        keeps its position exactly, caps stay. Output: the input's points that remain, in input
        order, then the new ones; the triangles outside the region, then the region's new ones (cell array
        Remeshed = 1). The face ids are exact; other arrays come from the nearest input point or
        cell; Normals are dropped. Severe constrictions crush the triangles of a coarse mesh
        (the svMorph paper's limitation): this restores their shape before Volume Mesh.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The morphed surface.</Documentation>
      </InputProperty>
      <InputProperty name="Reference" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The surface before the morph (same points and cells).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="TargetEdgeLength" command="SetTargetEdgeLength" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Edge length to remesh toward; 0 uses the region's mean edge length before the morph.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Iterations" command="SetIterations" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="1" max="100" />
        <Documentation>Rounds of edge splits, collapses, flips and tangential relaxation.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="VesselMorph" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
