paraview_add_plugin(VesselMorph
  VERSION "${PROJECT_VERSION}"
  MODULES VesselMorph::Filters VesselMorph::Meshing
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/Meshing/vtk.module"
  SERVER_MANAGER_XML
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/ReparseSafeXMLReaders.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/IdealizedVessel.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/VesselModel.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/Stenosis.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/Aneurysm.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/Tortuosity.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/ZeroDSimulation.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/ZeroDModelReader.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/VesselQuality.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/VolumeMesh.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/SimVascularMeshWriter.xml")
