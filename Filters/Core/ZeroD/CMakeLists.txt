# VesselMorphZeroD: svZeroDSolver-compatible 0D hemodynamics (plain C++17 + Eigen, no VTK).
add_library(VesselMorphZeroD STATIC
  ZeroDModel.cxx
  ZeroDJson.cxx
  ZeroDBlocks.cxx
  ZeroDVesselBlocks.cxx
  ZeroDBoundaryBlocks.cxx
  ZeroDHeartBlocks.cxx
  ZeroDSparseSystem.cxx
  ZeroDSolver.cxx
  ZeroDCsv.cxx
  ZeroDModelBuilder.cxx
  ZeroDOutlets.cxx)
target_include_directories(VesselMorphZeroD PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# The model builder reads the vessel tree of VesselMorphCore.
target_link_libraries(VesselMorphZeroD PUBLIC VesselMorphCore Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(VesselMorphZeroD PRIVATE -Wall -Wextra)

add_executable(vesselmorph-zerod ZeroDMain.cxx)
target_link_libraries(vesselmorph-zerod PRIVATE VesselMorphZeroD)
install(TARGETS vesselmorph-zerod)

# Timing of the solver on real and generated models (only with Google Benchmark installed).
find_package(benchmark QUIET)
if (benchmark_FOUND)
  add_executable(vesselmorph-zerod-bench ZeroDBench.cxx)
  target_link_libraries(vesselmorph-zerod-bench PRIVATE VesselMorphZeroD benchmark::benchmark)
  target_compile_definitions(vesselmorph-zerod-bench PRIVATE
    "VESSELMORPH_SHARED_DATA=\"${CMAKE_CURRENT_SOURCE_DIR}/../../../../shared/data\"")
endif ()
