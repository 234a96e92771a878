# Tests of the 0D solver: svZeroDSolver reference cases (skipped when the shared data folder
# is absent), analytic solutions and input validation.
add_executable(TestZeroD
  TestZeroDReferenceCases.cxx
  TestZeroDAnalytic.cxx
  TestZeroDInput.cxx)
target_link_libraries(TestZeroD PRIVATE VesselMorphZeroD GTest::gtest_main)
target_compile_definitions(TestZeroD PRIVATE
  "VESSELMORPH_SHARED_DATA=\"${VESSELMORPH_SHARED_DATA}\"")
gtest_discover_tests(TestZeroD
  PROPERTIES ENVIRONMENT "VESSELMORPH_SHARED_DATA=${VESSELMORPH_SHARED_DATA}")
