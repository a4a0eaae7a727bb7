# graspbox_core: the planning library. No Qt, no VTK (tests/unit/test_architecture.cpp checks it).
# Sources are collected per pipeline layer; every .cpp below core/ belongs to the library.
file(GLOB_RECURSE GRASPBOX_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(graspbox_core STATIC ${GRASPBOX_CORE_SOURCES})
add_library(graspbox::core ALIAS graspbox_core)
set_target_properties(graspbox_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(graspbox_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>)
target_compile_options(graspbox_core PRIVATE -Wall -Wextra)
# Eigen is the shared vocabulary of the public headers; everything else stays private to the
# module that uses it. qhull through its reentrant C API only (libqhull_r): libqhullcpp must not be
# linked, its own qh_fprintf replaces libqhull_r's and exits the process (status 10025) on the first
# qhull error raised through the C API, instead of returning to qh_new_qhull's caller.
target_link_libraries(graspbox_core
  PUBLIC Eigen3::Eigen
  PRIVATE fcl Qhull::qhull_r assimp::assimp graspbox::ompl
          urdfdom::urdfdom_model yaml-cpp nlohmann_json::nlohmann_json)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/util/Version.h.in ${CMAKE_CURRENT_BINARY_DIR}/util/Version.h @ONLY)
