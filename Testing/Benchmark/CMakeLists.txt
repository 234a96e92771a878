# The benchmark program (not a test): ./build/bin/vesselmorph-bench [repetitions] [largest size]
add_executable(vesselmorph-bench VesselMorphBench.cxx)
target_link_libraries(vesselmorph-bench PRIVATE VesselMorph::Filters VTK::CommonCore VTK::FiltersGeneral
  VTK::FiltersModeling VTK::IOGeometry VTK::IOLegacy Eigen3::Eigen)
