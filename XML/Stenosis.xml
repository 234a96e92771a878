<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="Stenosis" class="vtkStenosisFilter" label="Stenosis">
      <Documentation short_help="Narrow a vessel by an exact percentage of lumen area."
                     long_help="Wall vertices move toward their centerline projection with a Gaussian or cosine profile along the vessel.">
        Narrows the vessel around Center. Area Reduction p is exact: the lumen cross-section
        area at the centre, measured on the output surface by a plane section normal to the
        centerline, becomes (100 - p) percent of what it was, whatever the section's shape: each
        cross-section is scaled about its centerline point by f, its area by f squared. Along the
        centerline f returns to 1 with a Gaussian of width sigma (Width), shifted to reach 1
        exactly at 4 sigma, or with a raised cosine reaching 1 at 2 sigma; nothing farther along
        the vessel moves, and vessels that are only near in space do not move. Center snaps to
        the nearest centerline point. The output keeps the input's points, cells and arrays;
        the output centerlines carry the new radius and CenterlineSectionArea.
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The vessel surface (closed and triangulated for simulation; open surfaces and polygons are accepted).</Documentation>
      </InputProperty>
      <InputProperty name="Centerlines" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPointSet" /></DataTypeDomain>
        <Documentation>The centerlines (SimVascular or VMTK convention). The lumen radius is read from MaximumInscribedSphereRadius, else Radius, else measured from the surface. Connect output port 1 of another VesselMorph tool to chain edits.</Documentation>
      <Hints><Optional /><VesselMorphPort name="Centerlines" /></Hints>
      </InputProperty>
      <DoubleVectorProperty name="Center" command="SetCenter" number_of_elements="3" default_values="0 0 0">
        <BoundsDomain name="range" mode="normal" default_mode="mid">
          <RequiredProperties><Property name="Centerlines" function="Input" /></RequiredProperties>
        </BoundsDomain>
        <Documentation>Centre of the stenosis; snapped to the nearest centerline point.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="AreaReduction" command="SetAreaReduction" number_of_elements="1" default_values="50"
                            label="Area Reduction">
        <DoubleRangeDomain name="range" min="0" max="99.9" />
        <Documentation>Percent of the lumen area removed at the centre (0 &lt;= p &lt; 100).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Width" command="SetWidth" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="1e-9" />
        <Documentation>Width sigma of the profile along the centerline, in model units.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Profile" command="SetProfile" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Gaussian" />
          <Entry value="1" text="Cosine" />
        </EnumerationDomain>
        <Documentation>Shape of the narrowing along the centerline.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ControlPointSpacing" command="SetControlPointSpacing" number_of_elements="1"
                            default_values="1" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0.05" max="100" />
        <Documentation>Control-point spacing of the vessel model, in multiples of the branch's mean radius.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CheckQuality" command="SetCheckQuality" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool" />
        <Documentation>Check the result as Vessel Quality does (self-intersections with CGAL, degenerate triangles) and the smallest angle of the moved triangles, and warn, naming the parameter to change, when the surface intersects itself more, has more degenerate triangles, or that angle fell below half. Off by default: it costs many morph updates.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ControlPointInformation" command="GetControlPointInformation"
                            information_only="1" si_class="vtkSIDataArrayProperty">
        <Documentation>The control points of the last update (rest and current position, role, upstream neighbour), for the 3D widget.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Stenosis Centre" panel_widget="vesselmorph_centerline_point">
        <Property function="WorldPosition" name="Center" />
        <Property function="ControlPoints" name="ControlPointInformation" />
      </PropertyGroup>
      <PropertyGroup label="Narrowing">
        <Property name="AreaReduction" />
        <Property name="Width" />
        <Property name="Profile" />
      </PropertyGroup>
      <OutputPort name="Surface" index="0" />
      <OutputPort name="Centerlines" index="1" />
      <OutputPort name="ControlPoints" index="2" />
      <Hints>
        <ShowInMenu category="VesselMorph" icon=":/VesselMorph/Icons/Stenosis.svg" />
        <Visibility replace_input="1" />
        <!-- Control points are shown by the handle widget while the panel is open, not by default. -->
        <View type="None" port="2" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
