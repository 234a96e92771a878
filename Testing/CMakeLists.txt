set(VESSELMORPH_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
  "Shared real models and svZeroDSolver cases (tests skip when absent)")
add_subdirectory(Cxx)
if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/ZeroD/CMakeLists.txt")
  add_subdirectory(ZeroD)
endif ()
if (VESSELMORPH_BUILD_PLUGIN)
  add_subdirectory(Python)
endif ()
