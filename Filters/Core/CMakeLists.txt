# VesselMorphCore: the vessel model and morph mathematics, plain C++17 + Eigen, no VTK.
add_library(VesselMorphCore STATIC
  SegmentSearch.cxx
  VesselTree.cxx
  SurfaceBinding.cxx
  IdealizedVessel.cxx
  SimVascularCenterlines.cxx
  MeshTopology.cxx
  LumenMorphs.cxx
  OrientedParticles.cxx
  Skinning.cxx
  Tortuosity.cxx
  Parallel.cxx
  HugePages.cxx
  FaceNames.cxx)
target_include_directories(VesselMorphCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(VesselMorphCore PUBLIC Eigen3::Eigen)
target_compile_options(VesselMorphCore PRIVATE -Wall -Wextra)

# 0D hemodynamics: svZeroDSolver-compatible solver and model builder.
add_subdirectory(ZeroD)
