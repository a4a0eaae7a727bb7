# graspbox_ui: shows and edits core's data; never plans.
#   scene/    the VTK scene (actors for robot, object, table, OCPs, GRCs, contacts...; offscreen
#             render and image comparison). No Qt: the headless mode uses it without a window.
#   widgets/  the Qt5 widgets over it (main window, panels, document with change signals).
set(CMAKE_AUTOMOC ON)
file(GLOB GRASPBOX_UI_SCENE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp)
add_library(graspbox_scene STATIC ${GRASPBOX_UI_SCENE})
target_include_directories(graspbox_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graspbox_scene PUBLIC graspbox::core ${VTK_LIBRARIES})
target_compile_options(graspbox_scene PRIVATE -Wall -Wextra)
# The scene makes its own render windows (GraspScene::renderToPng, the headless mode): VTK's
# OpenGL and text factories registered by the library itself, not only by the programs that link it
# (without them vtkRenderWindow::New() gives a window that cannot draw).
vtk_module_autoinit(TARGETS graspbox_scene MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle)

file(GLOB GRASPBOX_UI_WIDGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/widgets/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/widgets/*.h)
add_library(graspbox_ui STATIC ${GRASPBOX_UI_WIDGETS})
target_include_directories(graspbox_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(graspbox_ui PUBLIC graspbox_scene Qt5::Widgets Qt5::OpenGL ${VTK_LIBRARIES})
target_compile_options(graspbox_ui PRIVATE -Wall -Wextra)
