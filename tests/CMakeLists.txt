include(GoogleTest)
find_package(GTest REQUIRED)

# Unit tests of core: one executable per tests/unit/test_<topic>.cpp, label "unit".
file(GLOB GRASPBOX_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.cpp)
foreach(src ${GRASPBOX_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
  target_link_libraries(${name} PRIVATE graspbox::core GTest::gtest_main GTest::gmock yaml-cpp)
  target_compile_definitions(${name} PRIVATE
    GRASPBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GRASPBOX_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS unit
    ENVIRONMENT "GRASPBOX_DATA_DIR=${CMAKE_SOURCE_DIR}/resources")
endforeach()

# No function longer than 120 lines (Universal Ctags' start and end lines; docs/CONTRIBUTING.md).
add_test(NAME function_length COMMAND bash ${CMAKE_SOURCE_DIR}/tools/check_function_length.sh)
set_tests_properties(function_length PROPERTIES LABELS lint)

if(GRASPBOX_CLI_TESTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
if(GRASPBOX_BUILD_UI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
if(GRASPBOX_BUILD_UI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
if(GRASPBOX_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
