<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="VolumeMesh" class="vtkVolumeMeshFilter" label="Volume Mesh">
      <Documentation short_help="Fill a closed vessel surface with tetrahedra (TetGen), keeping the surface mesh."
                     long_help="TetGen tetrahedral mesh of a closed triangulated surface; the surface triangles become the boundary faces unchanged.">
        Meshes the inside of a closed, manifold, non-self-intersecting surface with TetGen
        (switches pzQY plus q and a): no point is added on the surface, so the boundary faces
        of the mesh are the input triangles and its first points are the input points. Open,
        non-manifold or self-intersecting input fails with an error saying what is wrong (run
        Vessel Quality to see where). Output 0 is the tetrahedral mesh with GlobalNodeID
        (points), GlobalElementID and ModelRegionID (cells), 1-based as in SimVascular, and
        BoundaryFaceID (4 components: ModelFaceID of the face opposite each vertex, -1 inside); output 1
        is its boundary surface with GlobalNodeID, ModelFaceID (from the input's ModelFaceID or
        CellEntityIds) and GlobalElementID (the tetrahedron each face bounds). Output 0 alone is
        enough for SimVascularMeshWriter to write a mesh-complete folder.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The closed vessel surface (e.g. an IdealizedVessel or the output of a morph).</Documentation>
      </InputProperty>
      <DoubleVectorProperty name="MaximumEdgeSize" command="SetMaximumEdgeSize" number_of_elements="1"
                            default_values="0" label="Maximum Edge Size">
        <DoubleRangeDomain name="range" min="0" />
        <Documentation>Target largest edge inside the volume, in model units: tetrahedra are no larger than a regular one of this edge (TetGen's a = h^3 / (6 sqrt 2)). 0: no size bound, the surface resolution sets the mesh.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiusEdgeRatio" command="SetRadiusEdgeRatio" number_of_elements="1"
                            default_values="1.5" label="Radius Edge Ratio">
        <DoubleRangeDomain name="range" min="0" max="10" />
        <Documentation>Quality bound of TetGen's refinement (q): circumradius over shortest edge of every tetrahedron. 0 turns refinement off; values between 0 and 1 are refused (TetGen would not terminate). Smaller is better-shaped and finer.</Documentation>
      </DoubleVectorProperty>
      <OutputPort name="Volume Mesh" index="0" />
      <OutputPort name="Boundary" index="1" />
      <Hints>
        <ShowInMenu category="VesselMorph" icon=":/VesselMorph/Icons/VolumeMesh.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
