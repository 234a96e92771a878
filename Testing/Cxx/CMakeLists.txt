add_executable(TestVesselMorphCore
  TestVesselTree.cxx
  TestSurfaceBinding.cxx
  TestLumenMorphs.cxx
  TestTortuosity.cxx)
target_link_libraries(TestVesselMorphCore PRIVATE VesselMorphCore GTest::gtest_main)
gtest_discover_tests(TestVesselMorphCore TEST_PREFIX "Core.")
