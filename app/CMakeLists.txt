file(GLOB GRASPBOX_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(graspbox-cli ${GRASPBOX_CLI_SOURCES})
target_link_libraries(graspbox-cli PRIVATE graspbox::core CLI11::CLI11 nlohmann_json::nlohmann_json)

if(GRASPBOX_BUILD_UI)
  find_package(X11 REQUIRED)
  add_executable(graspbox gui/main.cpp gui/Headless.cpp)
  target_link_libraries(graspbox PRIVATE graspbox_ui graspbox_scene X11::X11 CLI11::CLI11)
  vtk_module_autoinit(TARGETS graspbox MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
    VTK::RenderingFreeType VTK::GUISupportQt)
endif()
