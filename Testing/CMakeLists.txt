set(VESSELMORPH_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
  "Shared real models and svZeroDSolver cases (tests skip when absent)")
add_subdirectory(Cxx)
add_subdirectory(ZeroD)
if (VESSELMORPH_BUILD_PLUGIN)
  add_subdirectory(Python)
  add_subdirectory(GUI)
  add_subdirectory(Meshing)
endif ()
