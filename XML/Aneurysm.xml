<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="Aneurysm" class="vtkAneurysmFilter" label="Aneurysm">
      <Documentation short_help="Bulge a vessel wall inside a sphere of influence."
                     long_help="Wall vertices inside the sphere move along their normals with falloff (1 - |x - c| / R)^lambda.">
        Wall vertices x with |x - c| &lt; R move outward along their smoothed, area-weighted
        normal by Height * w / w_max, with w = (1 - |x - c| / R)^Exponent and w_max the weight
        of the wall vertex nearest the centre, which therefore moves by exactly Height.
        Vertices at or beyond R and the caps do not move. With Snap To Centerline (default) the
        centre moves to the nearest centerline point and the bulge is fusiform; without, a centre
        on or near the wall gives a saccular, lopsided bulge. Apply it again for compound shapes.
        The output keeps the input's points, cells and arrays; the output centerlines carry the
        new radius and CenterlineSectionArea.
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
        <Documentation>Centre of the sphere of influence.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SnapToCenterline" command="SetSnapToCenterline" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool" />
        <Documentation>Move the centre to the nearest centerline point (fusiform); off for a saccular bulge around a point near the wall.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="1e-9" />
        <Documentation>Radius R of the sphere of influence, in model units.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Exponent" command="SetExponent" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0.001" max="100" />
        <Documentation>Falloff exponent lambda: larger values give a more peaked bulge.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Height" command="SetHeight" number_of_elements="1" default_values="0.5">
        <Documentation>Largest outward wall displacement (model units), reached by the wall point nearest the centre; negative values dent the wall.</Documentation>
      </DoubleVectorProperty>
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
      <PropertyGroup label="Bulge">
        <Property name="Exponent" />
        <Property name="Height" />
      </PropertyGroup>
      <PropertyGroup label="Sphere of Influence" panel_widget="vesselmorph_aneurysm_sphere">
        <Property function="Center" name="Center" />
        <Property function="Radius" name="Radius" />
        <Property function="SnapToCenterline" name="SnapToCenterline" />
        <Property function="ControlPoints" name="ControlPointInformation" />
      </PropertyGroup>
      <OutputPort name="Surface" index="0" />
      <OutputPort name="Centerlines" index="1" />
      <OutputPort name="ControlPoints" index="2" />
      <Hints>
        <ShowInMenu category="VesselMorph" icon=":/VesselMorph/Icons/Aneurysm.svg" />
        <Visibility replace_input="1" />
        <!-- Control points are shown by the handle widget while the panel is open, not by default. -->
        <View type="None" port="2" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
