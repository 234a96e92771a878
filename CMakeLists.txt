cmake_minimum_required(VERSION 3.16)
# ParaView's package config runs FindHDF5/FindMPI for C, so C must be enabled too.
project(VesselMorph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

option(VESSELMORPH_BUILD_PLUGIN "Build the ParaView plugin (needs paraview-dev)" ON)
option(BUILD_TESTING "Build the tests" ON)
option(VESSELMORPH_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
# ParaView loads plugins as shared libraries.
option(BUILD_SHARED_LIBS "Build shared libraries" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

include(CTest)
if (BUILD_TESTING)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif ()

# Plain C++ mathematics (no VTK types): vessel model, morph kernels, 0D hemodynamics.
add_subdirectory(Filters/Core)

if (VESSELMORPH_BUILD_PLUGIN)
  find_package(ParaView 5.11 REQUIRED)
  include(GNUInstallDirs)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
  set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
  set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
  # Surface checks (CGAL) and tetrahedral meshing (TetGen), plain C++: used by VesselMorph::Meshing
  # and by the shape tools' quality check in VesselMorph::Filters.
  add_subdirectory(Filters/Meshing/Core)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS  plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
    PLUGINS ${plugins}
    AUTOLOAD ${plugins})
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
