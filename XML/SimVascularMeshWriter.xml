<ServerManagerConfiguration>
  <ProxyGroup name="writers">
    <WriterProxy name="SimVascularMeshWriter" class="vtkSimVascularMeshWriter" label="SimVascular Mesh Writer">
      <Documentation short_help="Write a tetrahedral mesh as SimVascular's mesh-complete folder.">
        Writes FileName (a folder, conventionally .../mesh-complete) with
        mesh-complete.mesh.vtu (the tetrahedra, GlobalNodeID, GlobalElementID, ModelRegionID,
        1-based), mesh-complete.exterior.vtp (boundary with GlobalNodeID of the volume mesh,
        GlobalElementID of the tetrahedron of each face, ModelFaceID), walls_combined.vtp and
        mesh-surfaces/[face name].vtp per face. Face names and wall/cap types come from the
        SimVascular model file (.mdl) when Model File Name is set, else cap_[id] for planar
        faces and wall_[id] for the others. Each file is written to a temporary name and
        renamed. In pvpython:
        w = servermanager.writers.SimVascularMeshWriter(Input=OutputPort(mesh, 0),
        FileName="out/mesh-complete", ModelFileName="model.mdl"); w.UpdatePipeline(), or
        SaveData("out/case.mesh-complete", proxy=OutputPort(mesh, 0)) (File > Save Data in the GUI:
        the extension .mesh-complete selects this writer).
      </Documentation>
      <InputProperty name="Input" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkUnstructuredGrid" /></DataTypeDomain>
        <Documentation>The tetrahedral mesh (output 0 of Volume Mesh).</Documentation>
      </InputProperty>
      <InputProperty name="Surface" port_index="1" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources" /><Group name="filters" /></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkPolyData" /></DataTypeDomain>
        <Documentation>Optional: its boundary with ModelFaceID (output 1 of Volume Mesh, or the surface that was meshed). Without it, the boundary comes from the BoundaryFaceID cell array that Volume Mesh puts on the tetrahedra.</Documentation>
        <Hints><Optional /></Hints>
      </InputProperty>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1">
        <FileListDomain name="files" />
        <Documentation>The folder to write (created when missing).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="ModelFileName" command="SetModelFileName" number_of_elements="1" default_values="">
        <FileListDomain name="files" />
        <Documentation>SimVascular model file (.mdl) naming the faces; empty for wall_[id] / cap_[id].</Documentation>
      </StringVectorProperty>
      <Hints>
        <!-- A folder, not a file: File > Save Data or SaveData("case.mesh-complete", mesh) writes the folder case.mesh-complete/. -->
        <WriterFactory extensions="mesh-complete" file_description="SimVascular mesh-complete folder" />
      </Hints>
    </WriterProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
