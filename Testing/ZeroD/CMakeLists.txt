# Tests of the 0D solver: svZeroDSolver reference cases and VMR models (skipped when the
# shared data folder is absent), analytic solutions, output, command line, input validation.
add_executable(TestZeroD
  TestZeroDReferenceCases.cxx
  TestZeroDAnalytic.cxx
  TestZeroDOutput.cxx
  TestZeroDInput.cxx
  TestZeroDRobustness.cxx
  TestZeroDModelBuilder.cxx
  TestZeroDOutlets.cxx)
target_link_libraries(TestZeroD PRIVATE VesselMorphZeroD GTest::gtest_main)
target_compile_options(TestZeroD PRIVATE -Wall -Wextra)
target_compile_definitions(TestZeroD PRIVATE
  "VESSELMORPH_SHARED_DATA=\"${VESSELMORPH_SHARED_DATA}\""
  "VESSELMORPH_ZEROD_EXECUTABLE=\"$<TARGET_FILE:vesselmorph-zerod>\"")
add_dependencies(TestZeroD vesselmorph-zerod)
gtest_discover_tests(TestZeroD
  PROPERTIES ENVIRONMENT "VESSELMORPH_SHARED_DATA=${VESSELMORPH_SHARED_DATA}")
