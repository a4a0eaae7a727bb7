# GUI tests: QTest drives the main window under an X server (CI: Xvfb through tools/dev.sh).
# One executable per test_<topic>.cpp, label "gui".
set(CMAKE_AUTOMOC ON)
foreach(name test_gui test_gui_authoring test_gui_editing test_gui_files test_gui_grasps test_gui_object
    test_gui_picking test_gui_path test_gui_tools)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE graspbox_ui Qt5::Test)
  target_compile_definitions(${name} PRIVATE GRASPBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  vtk_module_autoinit(TARGETS ${name} MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
    VTK::RenderingFreeType VTK::GUISupportQt)
endforeach()
add_test(NAME gui COMMAND test_gui)
add_test(NAME gui_authoring COMMAND test_gui_authoring)
add_test(NAME gui_editing COMMAND test_gui_editing)
add_test(NAME gui_files COMMAND test_gui_files)
add_test(NAME gui_grasps COMMAND test_gui_grasps)
add_test(NAME gui_object COMMAND test_gui_object)
add_test(NAME gui_picking COMMAND test_gui_picking)
add_test(NAME gui_path COMMAND test_gui_path)
add_test(NAME gui_tools COMMAND test_gui_tools)
# The window's performance figures (docs/PERFORMANCE.md, "GUI"): printed, never asserted.
add_test(NAME gui_measure COMMAND graspbox --measure)
# One at a time (RESOURCE_LOCK): they share one X server, and a window of one test taking the
# keyboard focus would take it from another's (the shortcut test needs the focus in the 3-D view).
set_tests_properties(gui gui_authoring gui_editing gui_files gui_grasps gui_object gui_picking gui_path gui_tools gui_measure PROPERTIES
  SKIP_RETURN_CODE 77 LABELS gui TIMEOUT 300 RESOURCE_LOCK x_display_focus
  ENVIRONMENT "GRASPBOX_DATA_DIR=${CMAKE_SOURCE_DIR}/resources;GRASPBOX_GUI_SCREENSHOTS=${CMAKE_BINARY_DIR}/Testing/gui")
