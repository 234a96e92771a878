<ServerManagerConfiguration>
  <ProxyGroup name="internal_sources">
    <!-- Replaces ParaView's XMLPolyDataReaderCore so that the ".vtp" reader, file series included,
         parses with expat's reparse deferral disabled (Debian's libexpat 2.5.0-1+deb12u5). -->
    <Proxy name="XMLPolyDataReaderCore" class="vtkReparseSafeXMLPolyDataReader" label="XML PolyData Reader">
      <Documentation short_help="Read VTK XML polydata files (.vtp)."
                     long_help="Reads serial VTK XML polydata files, including files with appended data.">
        ParaView's XML polydata reader with one change: the XML parser is created with
        expat's reparse deferral turned off, which VTK 9.2 needs to read files with
        appended data on systems whose libexpat backports reparse deferral.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The file to read.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper />
        <Documentation>Time steps of the file.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="CellArrayInfo" information_only="1">
        <ArraySelectionInformationHelper attribute_name="Cell" />
      </StringVectorProperty>
      <StringVectorProperty name="CellArrayStatus" command="SetCellArrayStatus" label="Cell Arrays"
                            information_property="CellArrayInfo" element_types="2 0"
                            number_of_elements="0" number_of_elements_per_command="2"
                            repeat_command="1">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property name="CellArrayInfo" function="ArrayList" />
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>Cell arrays to read.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PointArrayInfo" information_only="1">
        <ArraySelectionInformationHelper attribute_name="Point" />
      </StringVectorProperty>
      <StringVectorProperty name="PointArrayStatus" command="SetPointArrayStatus" label="Point Arrays"
                            information_property="PointArrayInfo" element_types="2 0"
                            number_of_elements="0" number_of_elements_per_command="2"
                            repeat_command="1">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property name="PointArrayInfo" function="ArrayList" />
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>Point arrays to read.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TimeArrayInfo" command="GetTimeDataStringArray"
                            information_only="1" si_class="vtkSIDataArrayProperty" />
      <StringVectorProperty name="TimeArray" command="SetActiveTimeDataArrayName" label="Time Array"
                            element_types="str" default_values="TimeValue" number_of_elements="1">
        <StringListDomain name="array_list" none_string="None">
          <RequiredProperties>
            <Property name="TimeArrayInfo" function="ArrayList" />
          </RequiredProperties>
        </StringListDomain>
        <Documentation>Field-data array holding the time value; None numbers time steps 0, 1, ...</Documentation>
      </StringVectorProperty>
    </Proxy>
    <!-- Replaces ParaView's XMLUnstructuredGridReaderCore so that the ".vtu" reader, file series included,
         parses with expat's reparse deferral disabled (Debian's libexpat 2.5.0-1+deb12u5). -->
    <Proxy name="XMLUnstructuredGridReaderCore" class="vtkReparseSafeXMLUnstructuredGridReader" label="XML Unstructured Grid Reader">
      <Documentation short_help="Read VTK XML unstructured grid files (.vtu)."
                     long_help="Reads serial VTK XML unstructured grid files, including files with appended data.">
        ParaView's XML unstructured grid reader with one change: the XML parser is created with
        expat's reparse deferral turned off, which VTK 9.2 needs to read files with
        appended data on systems whose libexpat backports reparse deferral.
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1"
                            animateable="0" panel_visibility="never">
        <FileListDomain name="files" />
        <Documentation>The file to read.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="TimestepValues" information_only="1" repeatable="1">
        <TimeStepsInformationHelper />
        <Documentation>Time steps of the file.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="CellArrayInfo" information_only="1">
        <ArraySelectionInformationHelper attribute_name="Cell" />
      </StringVectorProperty>
      <StringVectorProperty name="CellArrayStatus" command="SetCellArrayStatus" label="Cell Arrays"
                            information_property="CellArrayInfo" element_types="2 0"
                            number_of_elements="0" number_of_elements_per_command="2"
                            repeat_command="1">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property name="CellArrayInfo" function="ArrayList" />
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>Cell arrays to read.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="PointArrayInfo" information_only="1">
        <ArraySelectionInformationHelper attribute_name="Point" />
      </StringVectorProperty>
      <StringVectorProperty name="PointArrayStatus" command="SetPointArrayStatus" label="Point Arrays"
                            information_property="PointArrayInfo" element_types="2 0"
                            number_of_elements="0" number_of_elements_per_command="2"
                            repeat_command="1">
        <ArraySelectionDomain name="array_list">
          <RequiredProperties>
            <Property name="PointArrayInfo" function="ArrayList" />
          </RequiredProperties>
        </ArraySelectionDomain>
        <Documentation>Point arrays to read.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="TimeArrayInfo" command="GetTimeDataStringArray"
                            information_only="1" si_class="vtkSIDataArrayProperty" />
      <StringVectorProperty name="TimeArray" command="SetActiveTimeDataArrayName" label="Time Array"
                            element_types="str" default_values="TimeValue" number_of_elements="1">
        <StringListDomain name="array_list" none_string="None">
          <RequiredProperties>
            <Property name="TimeArrayInfo" function="ArrayList" />
          </RequiredProperties>
        </StringListDomain>
        <Documentation>Field-data array holding the time value; None numbers time steps 0, 1, ...</Documentation>
      </StringVectorProperty>
    </Proxy>
  </ProxyGroup>
</ServerManagerConfiguration>
