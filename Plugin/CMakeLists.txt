# GUI parts: the handle and sphere widgets, the toolbar, the input auto-connection and the 0D
# chart's default series.
paraview_plugin_add_property_widget(
  KIND GROUP_WIDGET
  TYPE "vesselmorph_centerline_point"
  CLASS_NAME pqCenterlinePointPropertyWidget
  INTERFACES widget_interfaces
  SOURCES widget_sources)
paraview_plugin_add_property_widget(
  KIND GROUP_WIDGET
  TYPE "vesselmorph_aneurysm_sphere"
  CLASS_NAME pqAneurysmSpherePropertyWidget
  INTERFACES sphere_interfaces
  SOURCES sphere_sources)
paraview_plugin_add_toolbar(
  CLASS_NAME pqVesselMorphToolBar
  INTERFACES toolbar_interfaces
  SOURCES toolbar_sources)
paraview_plugin_add_auto_start(
  CLASS_NAME pqVesselMorphCenterlinesBehavior
  INTERFACES behavior_interfaces
  SOURCES behavior_sources)
paraview_plugin_add_auto_start(
  CLASS_NAME pqVesselMorphChartBehavior
  INTERFACES chart_interfaces
  SOURCES chart_sources)
set(widgets_dir "${CMAKE_CURRENT_SOURCE_DIR}/../Widgets")
set(gui_interfaces ${widget_interfaces} ${sphere_interfaces} ${toolbar_interfaces} ${behavior_interfaces}
  ${chart_interfaces})
set(gui_sources ${widget_sources} ${sphere_sources} ${toolbar_sources} ${behavior_sources} ${chart_sources}
  "${widgets_dir}/pqVesselMorphControlPoints.cxx"
  "${widgets_dir}/pqVesselMorphControlPoints.h"
  "${widgets_dir}/pqVesselMorphWidgetChoice.h"
  "${widgets_dir}/pqAneurysmSpherePropertyWidget.cxx"
  "${widgets_dir}/pqAneurysmSpherePropertyWidget.h"
  "${widgets_dir}/pqCenterlinePointPropertyWidget.cxx"
  "${widgets_dir}/pqCenterlinePointPropertyWidget.h"
  "${widgets_dir}/pqVesselMorphToolBar.cxx"
  "${widgets_dir}/pqVesselMorphToolBar.h"
  "${widgets_dir}/pqVesselMorphCenterlinesBehavior.cxx"
  "${widgets_dir}/pqVesselMorphCenterlinesBehavior.h"
  "${widgets_dir}/pqVesselMorphChartBehavior.cxx"
  "${widgets_dir}/pqVesselMorphChartBehavior.h")

paraview_add_plugin(VesselMorph
  VERSION "${PROJECT_VERSION}"
  MODULES VesselMorph::Filters VesselMorph::Meshing
  MODULE_FILES "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/../Filters/Meshing/vtk.module"
  UI_INTERFACES ${gui_interfaces}
  UI_RESOURCES "${widgets_dir}/VesselMorph.qrc"
  SOURCES ${gui_sources}
  SERVER_MANAGER_XML
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/ReparseSafeXMLReaders.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/IdealizedVessel.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/VesselModel.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/SimVascularCenterlines.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/Stenosis.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/Aneurysm.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/Tortuosity.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/ZeroDSimulation.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/ZeroDModelReader.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/VesselQuality.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/VolumeMesh.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/RemeshRegion.xml"
    "${CMAKE_CURRENT_SOURCE_DIR}/../XML/SimVascularMeshWriter.xml")
target_link_libraries(VesselMorph PRIVATE ParaView::pqApplicationComponents ParaView::RemotingViews)
target_include_directories(VesselMorph PRIVATE "${widgets_dir}")
set_target_properties(VesselMorph PROPERTIES AUTOMOC ON AUTORCC ON)
