<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="Tortuosity" class="vtkTortuosityFilter" label="Tortuosity">
      <Documentation short_help="Bend a vessel by dragging a centerline control point."
                     long_help="Oriented Particles move the centerline's control points; the surface follows by skinning.">
        Drags the unpinned control point nearest to Handle Position to Target Position, in
        Number Of Steps equal increments or along Drag Path (one Oriented Particles time step
        per position, as a GUI drag records them). Each step predicts from positions and
        velocities, then runs Iterations rounds of shape matching over every control point and
        its neighbours, moving points toward their goals by Stiffness; Damping removes part of
        the velocity. Relaxation Steps with the handle at the target let the chain settle.
        Junctions and ends are pinned by default. The surface follows by linear blend skinning
        over the Bones Per Vertex nearest control points of each vertex's own branch with
        weights (1/d)^Skinning Exponent; cap vertices follow one bone, so caps stay planar.
        Dual-quaternion skinning avoids the collapse of linear blending at sharp bends. The
        output keeps the input's points, cells and arrays; the output centerlines move with
        the same bones (direction arrays turned, radii kept). The same properties always give
        the same output.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The vessel surface.</Documentation>
      </InputProperty>
      <InputProperty name="Centerlines" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet" /></DataTypeDomain>
        <Documentation>The centerlines (SimVascular or VMTK convention). The lumen radius is read from MaximumInscribedSphereRadius, else Radius, else measured from the surface. Connect output port 1 of another VesselMorph tool to chain edits.</Documentation>
      <Hints><Optional /><VesselMorphPort name="Centerlines" /></Hints>
      </InputProperty>
      <DoubleVectorProperty name="HandlePosition" command="SetHandlePosition" number_of_elements="3" default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="mid">
          <RequiredProperties><Property name="Centerlines" function="Input" /></RequiredProperties>
        </BoundsDomain>
        <Documentation>Where the drag grabs the centerline: the nearest unpinned control point.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetPosition" command="SetTargetPosition" number_of_elements="3" default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="mid">
          <RequiredProperties><Property name="Centerlines" function="Input" /></RequiredProperties>
        </BoundsDomain>
        <Documentation>Where the handle ends.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSteps" command="SetNumberOfSteps" number_of_elements="1" default_values="10">
        <IntRangeDomain name="range" min="1" max="1000" />
        <Documentation>Increments of the straight drag (one Oriented Particles time step each).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="DragPath" command="AddDragPathPosition" clean_command="RemoveAllDragPathPositions"
                            repeat_command="1" number_of_elements_per_command="3" number_of_elements="0"
                            panel_visibility="advanced">
        <Documentation>An explicit drag: handle positions, one per time step (x y z each). When given, it replaces the straight drag to Target Position.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Iterations" command="SetIterations" number_of_elements="1" default_values="4"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="100" />
        <Documentation>Shape-matching rounds per time step.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Stiffness" command="SetStiffness" number_of_elements="1" default_values="0.8">
        <DoubleRangeDomain name="range" min="0.01" max="1" />
        <Documentation>Fraction of the way to the shape-matching goal per round: higher keeps the vessel's shape stiffer.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Damping" command="SetDamping" number_of_elements="1" default_values="0.2"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="1" />
        <Documentation>Fraction of the velocity removed per time step.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="RelaxationSteps" command="SetRelaxationSteps" number_of_elements="1" default_values="20"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="1000" />
        <Documentation>Time steps with the handle held at the target after the drag.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PinJunctions" command="SetPinJunctions" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Junction control points never move.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PinEndpoints" command="SetPinEndpoints" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Inlet and outlet control points never move.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PinnedPointIds" command="AddPinnedPointId" clean_command="RemoveAllPinnedPointIds"
                         repeat_command="1" number_of_elements_per_command="1" number_of_elements="0">
        <Documentation>More control points to pin, by id (as numbered in the Vessel Model filter's control points).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BonesPerVertex" command="SetBonesPerVertex" number_of_elements="1" default_values="4"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="1" max="16" />
        <Documentation>Control points each wall vertex follows.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SkinningExponent" command="SetSkinningExponent" number_of_elements="1" default_values="2"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0" max="16" />
        <Documentation>Exponent s of the skinning weights (1/d)^s.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SkinningMethod" command="SetSkinningMethod" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Linear blend" />
          <Entry value="1" text="Dual quaternion" />
        </EnumerationDomain>
        <Documentation>Linear blend skinning (as in svMorph) or dual-quaternion skinning.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ControlPointSpacing" command="SetControlPointSpacing" number_of_elements="1"
                            default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.05" max="100" />
        <Documentation>Control-point spacing in multiples of the branch's mean radius.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CheckQuality" command="SetCheckQuality" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Check the result as Vessel Quality does (self-intersections with CGAL, degenerate triangles) and the smallest angle of the moved triangles, and warn, naming the parameter to change, when the surface intersects itself more, has more degenerate triangles, or that angle fell below half. Off by default: it costs many morph updates.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ControlPointInformation" command="GetControlPointInformation"
                            information_only="1" si_class="vtkSIDataArrayProperty">
        <Documentation>The control points of the last update (rest and current position, role, upstream neighbour), for the 3D widget.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Drag" panel_widget="vesselmorph_centerline_point">
        <Property function="WorldPosition" name="TargetPosition" />
        <Property function="GrabPosition" name="HandlePosition" />
        <Property function="DragPath" name="DragPath" />
        <Property function="PinnedPointIds" name="PinnedPointIds" />
        <Property function="ControlPoints" name="ControlPointInformation" />
      </PropertyGroup>
      <PropertyGroup label="Pinning">
        <Property name="PinJunctions" />
        <Property name="PinEndpoints" />
      </PropertyGroup>
      <PropertyGroup label="Oriented Particles">
        <Property name="NumberOfSteps" />
        <Property name="Stiffness" />
        <Property name="Iterations" />
        <Property name="Damping" />
        <Property name="RelaxationSteps" />
      </PropertyGroup>
      <PropertyGroup label="Skinning">
        <Property name="SkinningMethod" />
        <Property name="BonesPerVertex" />
        <Property name="SkinningExponent" />
      </PropertyGroup>
      <OutputPort name="Surface" index="0" />
      <OutputPort name="Centerlines" index="1" />
      <OutputPort name="ControlPoints" index="2" />
      <Hints>
        <ShowInMenu category="VesselMorph" icon=":/VesselMorph/Icons/Tortuosity.svg" />
        <Visibility replace_input="1" />
        <!-- Control points are shown by the handle widget while the panel is open, not by default. -->
        <View type="None" port="2" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
