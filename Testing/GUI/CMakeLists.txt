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

# Recorded GUI sessions (ParaView's XML playback through smTestDriver): menus, Apply, mouse
# drags of the handle widgets, undo/redo, compared views (Testing/Data/Baseline). Each session
# saves its Python trace and results; a pvpython check then asserts the numbers and replays
# the trace.
include("${ParaView_DIR}/ParaViewTesting.cmake")
set(GUI_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(BASELINE_DIR "${CMAKE_SOURCE_DIR}/Testing/Data/Baseline")
set(gui_output "${CMAKE_BINARY_DIR}/Testing/Temporary")
foreach (session IN ITEMS TortuosityDrag MorphPanels ZeroDChart)
  configure_file("Test${session}.xml.in" "${CMAKE_CURRENT_BINARY_DIR}/Test${session}.xml" @ONLY)
  set("Test${session}_USES_DIRECT_DATA" ON)
  paraview_add_client_tests(
    PREFIX GUI
    LOAD_PLUGIN VesselMorph
    PLUGIN_PATH "$<TARGET_FILE_DIR:VesselMorph>"
    TEST_DIRECTORY "${gui_output}"
    ENVIRONMENT "VESSELMORPH_TEST_OUTPUT=${gui_output}"
    TEST_SCRIPTS "${CMAKE_CURRENT_BINARY_DIR}/Test${session}.xml")
  set_tests_properties("GUI.Test${session}" PROPERTIES
    TIMEOUT 300
    RESOURCE_LOCK display
    FIXTURES_SETUP "gui_${session}")
  add_test(NAME "GUI.Check${session}"
    COMMAND ParaView::pvpython --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/Check${session}.py")
  set_tests_properties("GUI.Check${session}" PROPERTIES
    TIMEOUT 300
    RESOURCE_LOCK display
    FIXTURES_REQUIRED "gui_${session}"
    ENVIRONMENT
      "PV_PLUGIN_PATH=$<TARGET_FILE_DIR:VesselMorph>;PYTHONPATH=${CMAKE_SOURCE_DIR}/Testing/Python;VESSELMORPH_TEST_OUTPUT=${gui_output}")
endforeach ()
