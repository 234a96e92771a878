# VesselMorph::Meshing: surface quality (CGAL), tetrahedral meshing (TetGen), SimVascular export.
# The CGAL and TetGen code lives in the plain C++ static library of Core/ (added by the top level,
# as VesselMorph::Filters uses it too).

set(classes
  vtkVesselQualityFilter
  vtkVolumeMeshFilter
  vtkSimVascularMeshWriter
  vtkRemeshRegionFilter)

vtk_module_add_module(VesselMorph::Meshing
  CLASSES ${classes}
  SOURCES vtkMeshingConversion.cxx
  PRIVATE_HEADERS vtkMeshingConversion.h)
vtk_module_link(VesselMorph::Meshing PRIVATE VesselMorphMeshingCore VesselMorphCore)
