cmake_minimum_required(VERSION 3.22)
# C is required: Debian's VTK links VTK::mpi -> MPI::MPI_C.
project(graspbox VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Fast grasp planning for hand/arm systems based on convex models")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(GRASPBOX_BUILD_UI "Build the Qt5/VTK application (graspbox_ui, graspbox)" ON)
option(GRASPBOX_BUILD_TESTS "Build the tests" ON)
option(GRASPBOX_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(GRASPBOX_CLI_TESTS "Build the end-to-end tests of graspbox-cli" ON)
option(GRASPBOX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(GRASPBOX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Build tree mirrors the install tree: bin/ and share/graspbox/, so the executables find their
# resources relative to themselves in both (core/util/Paths.h).
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share)
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/resources ${CMAKE_BINARY_DIR}/share/graspbox SYMBOLIC)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)
find_package(Qhull 8.0 REQUIRED)
find_package(assimp 5.2 REQUIRED)
find_package(ompl 1.5 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
if(NOT TARGET graspbox::ompl)
  add_library(graspbox::ompl INTERFACE IMPORTED)
  target_include_directories(graspbox::ompl INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(graspbox::ompl INTERFACE ${OMPL_LIBRARIES})
endif()

add_subdirectory(core)
if(GRASPBOX_BUILD_UI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets OpenGL Test)
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonColor CommonDataModel FiltersSources
    FiltersCore RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle
    InteractionWidgets IOImage GUISupportQt)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
if(GRASPBOX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(packaging)
