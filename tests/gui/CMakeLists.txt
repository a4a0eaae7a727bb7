# GUI tests: QTest drives the main window under an X server (CI: Xvfb through tools/dev.sh).
set(CMAKE_AUTOMOC ON)
add_executable(test_gui test_gui.cpp)
target_link_libraries(test_gui PRIVATE graspbox_ui Qt5::Test)
vtk_module_autoinit(TARGETS test_gui MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
  VTK::RenderingFreeType VTK::GUISupportQt)
add_test(NAME gui COMMAND test_gui)
set_tests_properties(gui PROPERTIES SKIP_RETURN_CODE 77)
set_tests_properties(gui PROPERTIES LABELS gui TIMEOUT 300
  ENVIRONMENT "GRASPBOX_DATA_DIR=${CMAKE_SOURCE_DIR}/resources;GRASPBOX_GUI_SCREENSHOTS=${CMAKE_BINARY_DIR}/Testing/gui")
