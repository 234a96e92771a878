# The benchmark program (not a test): ./build/bin/vesselmorph-bench [repetitions] [largest size]
add_executable(vesselmorph-bench VesselMorphBench.cxx)
target_link_libraries(vesselmorph-bench PRIVATE VesselMorph::Filters VTK::CommonCore VTK::FiltersGeneral)
