# VesselMorphMeshingCore: surface checks (CGAL) and tetrahedral meshing (TetGen), plain C++17.
# No VTK, CGAL or TetGen types in the headers, so only SelfIntersections.cxx pays CGAL's compile.
find_package(CGAL 5 REQUIRED)
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet tetgen REQUIRED)

add_library(VesselMorphMeshingCore STATIC
  SelfIntersections.cxx
  RegionRemesher.cxx
  SurfaceQuality.cxx
  TetMesher.cxx)
target_include_directories(VesselMorphMeshingCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(VesselMorphMeshingCore PRIVATE "${TETGEN_INCLUDE_DIR}")
target_link_libraries(VesselMorphMeshingCore PRIVATE CGAL::CGAL "${TETGEN_LIBRARY}")
target_compile_options(VesselMorphMeshingCore PRIVATE -Wall -Wextra)
