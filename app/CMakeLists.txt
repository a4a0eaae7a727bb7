file(GLOB GRASPBOX_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(graspbox-cli ${GRASPBOX_CLI_SOURCES})
target_link_libraries(graspbox-cli PRIVATE graspbox::core CLI11::CLI11 nlohmann_json::nlohmann_json)

if(GRASPBOX_BUILD_UI)
  add_executable(graspbox gui/main.cpp)
  target_link_libraries(graspbox PRIVATE graspbox_ui)
  vtk_module_autoinit(TARGETS graspbox MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle
    VTK::RenderingFreeType VTK::GUISupportQt)
endif()
