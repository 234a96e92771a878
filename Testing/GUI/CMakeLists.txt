set(gui_result "${CMAKE_BINARY_DIR}/Testing/Temporary/GuiLoadsPlugin.txt")
add_test(NAME GUI.LoadsPlugin
  COMMAND "${CMAKE_COMMAND}"
    "-DPARAVIEW=$<TARGET_FILE:ParaView::paraview>"
    "-DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/TestGuiLoadsPlugin.py"
    "-DRESULT=${gui_result}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunGuiScript.cmake")
set_tests_properties(GUI.LoadsPlugin PROPERTIES
  TIMEOUT 300
  RESOURCE_LOCK display
  ENVIRONMENT
    "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:VesselMorph>;VESSELMORPH_GUI_RESULT=${gui_result};VESSELMORPH_TEST_OUTPUT=${CMAKE_BINARY_DIR}/Testing/Temporary")
