<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="VesselQuality" class="vtkVesselQualityFilter" label="Vessel Quality">
      <Documentation short_help="Is the surface ready for simulation? Edges, self-intersections, angles, volume."
                     long_help="Reports boundary and non-manifold edges, self-intersecting triangles (CGAL), minimum angle, aspect ratio, volume and orientation of a vessel surface.">
        The output is the input surface, unchanged, with the report attached as field data
        (Information panel, Data Arrays; or the Spreadsheet view's Field Data): BoundaryEdges
        (edges used by one polygon: the surface is open), NonManifoldEdges (edges of three or
        more polygons), InconsistentEdges (shared by two polygons that run it the same way),
        DegenerateTriangles, SelfIntersections (the number of pairs of intersecting triangles,
        found with CGAL's Polygon Mesh Processing and exact predicates; triangles that only share
        an edge or a vertex do not count), SelfIntersectingTriangles (triangles in at least one
        such pair), MinimumAngle (degrees), MaximumAspectRatio (longest edge times perimeter over
        4 sqrt(3) area: 1 for an equilateral triangle), Volume (signed: positive when the normals
        point outward; meaningful for a closed surface), ConsistentlyOriented (0/1) and
        ReadyForVolumeMeshing (0/1: closed, manifold, no degenerate or intersecting triangles, as
        Volume Mesh requires). The cell array SelfIntersecting is 1 on every polygon that cuts
        another: threshold it at 1 to see where the surface folds. In pvpython:
        servermanager.Fetch(VesselQuality(Input=s)).GetFieldData().GetArray("SelfIntersections").GetValue(0).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>The vessel surface (polygons; they are fan-triangulated for the measures).</Documentation>
      </InputProperty>
      <Hints>
        <ShowInMenu category="VesselMorph" icon=":/VesselMorph/Icons/VesselQuality.svg" />
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
