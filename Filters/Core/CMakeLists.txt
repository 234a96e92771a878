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
# The nearest-segment and Newton kernels work on vectors of four doubles (Lanes.h): square roots
# that need not set errno go in vector lanes, and the helpers that return those vectors are
# internal (no ABI to keep).
set_source_files_properties(SegmentSearch.cxx OrientedParticles.cxx PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-Wno-psabi")

# 0D hemodynamics: svZeroDSolver-compatible solver and model builder.
add_subdirectory(ZeroD)
