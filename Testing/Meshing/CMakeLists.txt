# pvpython tests of the meshing tools (VesselQuality, VolumeMesh, SimVascularMeshWriter): each
# script loads the plugin from PV_PLUGIN_PATH and exits 0 (pass), 1 (fail) or 125 (skipped:
# shared data absent). The helpers are Testing/Python/vesselmorph_testing.py.
set(meshing_tests
  TestVesselQuality
  TestVolumeMesh
  TestSimVascularExport
  TestSimVascularRealModel
  TestRemeshRegion)

foreach (test IN LISTS meshing_tests)
  add_test(NAME "Meshing.${test}"
    COMMAND ParaView::pvpython --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
  set_tests_properties("Meshing.${test}" PROPERTIES
    SKIP_RETURN_CODE 125
    TIMEOUT 300
    ENVIRONMENT
      "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:VesselMorph>;PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}:${CMAKE_SOURCE_DIR}/Testing/Python;VESSELMORPH_SHARED_DATA=${VESSELMORPH_SHARED_DATA};VESSELMORPH_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary;VESSELMORPH_BASELINES=${CMAKE_SOURCE_DIR}/Testing/Data/Baseline")
endforeach ()

# The meshing core alone (plain C++, no ParaView): GoogleTest.
add_executable(TestMeshingCore TestMeshingCore.cxx)
target_link_libraries(TestMeshingCore PRIVATE VesselMorphMeshingCore GTest::gtest_main)
gtest_discover_tests(TestMeshingCore TEST_PREFIX "MeshingCore.")
