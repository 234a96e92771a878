set(classes
  vtkAneurysmFilter
  vtkStenosisFilter
  vtkTortuosityFilter
  vtkVesselMorphFilter
  vtkZeroDModelReader
  vtkZeroDSimulationFilter
  vtkSimVascularCenterlinesFilter
  vtkIdealizedVesselSource
  vtkVesselModelFilter
  vtkReparseSafeXMLDataParser
  vtkReparseSafeXMLPolyDataReader
  vtkReparseSafeXMLUnstructuredGridReader)

vtk_module_add_module(VesselMorph::Filters
  CLASSES ${classes}
  SOURCES vtkVesselMorphConversion.cxx vtkVesselMorphPieces.cxx
  PRIVATE_HEADERS vtkVesselMorphConversion.h vtkVesselMorphModel.h vtkVesselMorphPieces.h)
vtk_module_link(VesselMorph::Filters PRIVATE VesselMorphCore VesselMorphZeroD VesselMorphMeshingCore)

# Debian's libexpat 2.5.0 backports reparse deferral together with the call that turns it off.
include(CheckSymbolExists)
set(CMAKE_REQUIRED_LIBRARIES expat)
check_symbol_exists(XML_SetReparseDeferralEnabled "expat.h" VESSELMORPH_EXPAT_HAS_REPARSE_DEFERRAL)
unset(CMAKE_REQUIRED_LIBRARIES)
vtk_module_definitions(VesselMorph::Filters PRIVATE
  VESSELMORPH_EXPAT_HAS_REPARSE_DEFERRAL=$<BOOL:${VESSELMORPH_EXPAT_HAS_REPARSE_DEFERRAL}>)
