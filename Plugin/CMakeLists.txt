paraview_add_plugin(VesselMorph
  VERSION "${PROJECT_VERSION}"
  MODULES VesselMorph::Filters
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
  SERVER_MANAGER_XML
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/ReparseSafeXMLReaders.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/IdealizedVessel.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/VesselModel.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/Stenosis.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/Aneurysm.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/Tortuosity.xml")
