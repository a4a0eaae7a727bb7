# End-to-end tests of graspbox-cli: run the built executable, check exit codes, messages and JSON.
add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli PRIVATE
  GRASPBOX_CLI="$<TARGET_FILE:graspbox-cli>"
  GRASPBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  GRASPBOX_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
add_dependencies(test_cli graspbox-cli)
gtest_discover_tests(test_cli DISCOVERY_MODE PRE_TEST PROPERTIES LABELS cli)
