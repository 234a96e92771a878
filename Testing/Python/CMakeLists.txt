# pvpython tests: each script loads the plugin from PV_PLUGIN_PATH and exits 0 (pass),
# 1 (fail) or 125 (skipped: shared data absent).
set(python_tests
  TestReparseSafeReaders
  TestIdealizedVessel
  TestVesselModelRealData
  TestSimVascularCenterlines
  TestRenderIdealizedVessel
  TestStenosis
  TestAneurysm
  TestDrivenMorphsRealData
  TestRenderMorphs
  TestTortuosity
  TestClientServer
  TestZeroDSimulation
  TestZeroDSimulationRealData
  TestRepeatedApplyDelete)

foreach (test IN LISTS python_tests)
  add_test(NAME "Python.${test}"
    COMMAND ParaView::pvpython --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/${test}.py")
  set_tests_properties("Python.${test}" PROPERTIES
    SKIP_RETURN_CODE 125
    TIMEOUT 300
    ENVIRONMENT
      "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:VesselMorph>;PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR};VESSELMORPH_SHARED_DATA=${VESSELMORPH_SHARED_DATA};VESSELMORPH_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary;VESSELMORPH_BASELINES=${CMAKE_SOURCE_DIR}/Testing/Data/Baseline;VESSELMORPH_ZEROD=$<TARGET_FILE:vesselmorph-zerod>")
endforeach ()

# The same checks in the batch application (pvbatch), which also loads the plugin from PV_PLUGIN_PATH.
add_test(NAME Batch.TestIdealizedVessel
  COMMAND ParaView::pvbatch --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/TestIdealizedVessel.py")
get_test_property(Python.TestIdealizedVessel ENVIRONMENT python_test_environment)
set_tests_properties(Batch.TestIdealizedVessel PROPERTIES
  TIMEOUT 300 SKIP_RETURN_CODE 125 ENVIRONMENT "${python_test_environment}")

# The tools on a surface split across two MPI processes give what they give on the whole surface.
# (OMPI_*: Open MPI refuses root, as in containers, and more processes than cores unless told.)
find_program(VESSELMORPH_MPIEXEC NAMES mpiexec mpirun)
if (VESSELMORPH_MPIEXEC)
  add_test(NAME Batch.TestParallelMorphs
    COMMAND "${VESSELMORPH_MPIEXEC}" -np 2 $<TARGET_FILE:ParaView::pvbatch> --mpi --force-offscreen-rendering
      "${CMAKE_CURRENT_SOURCE_DIR}/TestParallelMorphs.py")
  set_tests_properties(Batch.TestParallelMorphs PROPERTIES
    TIMEOUT 300 ENVIRONMENT "${python_test_environment};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endif ()

# Tests that open render windows take turns on the one X server (concurrent GLX windows under
# Xvfb have aborted at window creation here).
set_tests_properties(Python.TestRenderIdealizedVessel Python.TestRenderMorphs Python.TestTortuosity
  PROPERTIES RESOURCE_LOCK display)
