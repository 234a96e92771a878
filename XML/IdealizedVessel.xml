<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="IdealizedVessel" class="vtkIdealizedVesselSource" label="Idealized Vessel">
      <Documentation short_help="Idealized vessel surface and centerlines."
                     long_help="A closed, capped, triangulated vessel surface with its SimVascular-style centerlines.">
        Output 0 (Surface): a closed, triangulated surface with outward normals and the cell
        array ModelFaceID (wall 1, inlet cap 2, outlet caps 3 and 4). Output 1 (Centerlines):
        two-point lines with BranchId, BifurcationId, Path, CenterlineId, GlobalNodeId,
        MaximumInscribedSphereRadius and CenterlineSectionArea. Shapes: a straight tube along
        +z from the origin, a tube bent in the xz-plane, and a symmetric Y bifurcation whose
        daughters follow Murray's law by default.
      </Documentation>
      <OutputPort name="Surface" index="0" />
      <OutputPort name="Centerlines" index="1" />
      <IntVectorProperty name="Shape" command="SetShape" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Straight tube" />
          <Entry value="1" text="Curved tube" />
          <Entry value="2" text="Y bifurcation" />
        </EnumerationDomain>
        <Documentation>Shape of the vessel.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Radius" command="SetRadius" number_of_elements="1" default_values="1.0">
        <DoubleRangeDomain name="range" min="1e-6" />
        <Documentation>Radius of the inlet (the trunk of a bifurcation), in model units.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Length" command="SetLength" number_of_elements="1" default_values="10.0">
        <DoubleRangeDomain name="range" min="1e-6" />
        <Documentation>Length along the centerline; for a bifurcation, the trunk's length.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BendAngle" command="SetBendAngle" number_of_elements="1" default_values="90.0">
        <DoubleRangeDomain name="range" min="-180" max="180" />
        <Documentation>Curved tube: the angle (degrees) the centerline turns over its length.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="1" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DaughterLength" command="SetDaughterLength" number_of_elements="1" default_values="8.0">
        <DoubleRangeDomain name="range" min="1e-6" />
        <Documentation>Bifurcation: length of each daughter vessel.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="2" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BifurcationAngle" command="SetBifurcationAngle" number_of_elements="1" default_values="70.0">
        <DoubleRangeDomain name="range" min="10" max="150" />
        <Documentation>Bifurcation: angle (degrees) between the two daughters.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="2" />
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="DaughterRadiusRatio" command="SetDaughterRadiusRatio" number_of_elements="1"
                            default_values="0.7937005259840998">
        <DoubleRangeDomain name="range" min="0.2" max="1.0" />
        <Documentation>Bifurcation: daughter radius over trunk radius. The default 2^(-1/3) is
        Murray's law for a symmetric split (r0^3 = r1^3 + r2^3).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="Shape" value="2" />
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="Resolution" command="SetResolution" number_of_elements="1" default_values="32">
        <IntRangeDomain name="range" min="8" max="1024" />
        <Documentation>Points around the circumference; sets the mesh size everywhere.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="VesselMorph" icon=":/VesselMorph/Icons/IdealizedVessel.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
