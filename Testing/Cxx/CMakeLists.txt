add_executable(TestVesselMorphCore
  TestVesselTree.cxx
  TestSurfaceBinding.cxx
  TestLumenMorphs.cxx
  TestTortuosity.cxx
  TestSimVascularCenterlines.cxx)
target_link_libraries(TestVesselMorphCore PRIVATE VesselMorphCore GTest::gtest_main)
gtest_discover_tests(TestVesselMorphCore TEST_PREFIX "Core.")

if (VESSELMORPH_BUILD_PLUGIN)
  # The VTK filters on bad input: messages, failed requests, untouched inputs.
  add_executable(TestFilterBadInput TestFilterBadInput.cxx)
  target_link_libraries(TestFilterBadInput PRIVATE VesselMorph::Filters VTK::CommonCore VTK::CommonDataModel
    GTest::gtest_main)
  gtest_discover_tests(TestFilterBadInput TEST_PREFIX "Filters.")

  # The shape tools' quality check (CheckQuality).
  add_executable(TestMorphQuality TestMorphQuality.cxx)
  target_link_libraries(TestMorphQuality PRIVATE VesselMorph::Filters VTK::CommonCore VTK::CommonDataModel
    GTest::gtest_main)
  gtest_discover_tests(TestMorphQuality TEST_PREFIX "Filters.")

  # A long session: 10,000 Tortuosity updates with no growth in resident memory.
  add_executable(TestLongSession TestLongSession.cxx)
  target_link_libraries(TestLongSession PRIVATE VesselMorph::Filters VTK::CommonCore VTK::CommonDataModel
    GTest::gtest_main)
  gtest_discover_tests(TestLongSession TEST_PREFIX "Filters." PROPERTIES TIMEOUT 300)
endif ()
