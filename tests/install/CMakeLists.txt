# Tests of the installed tree (label install) and of the Debian package (label package).
# Registered from packaging/CMakeLists.txt. They use the built programs: build first.
set(_here ${CMAKE_CURRENT_SOURCE_DIR})
set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(_gui OFF)
if(TARGET graspbox)
  set(_gui ON)
endif()

add_test(NAME install_tree COMMAND bash ${_here}/install_tree.sh ${CMAKE_BINARY_DIR} ${_prefix})
set_tests_properties(install_tree PROPERTIES LABELS install FIXTURES_SETUP graspbox_installed
  ENVIRONMENT CMAKE=${CMAKE_COMMAND})

add_test(NAME install_cli COMMAND bash ${_here}/check_cli.sh ${_prefix} ${PROJECT_VERSION} ${CMAKE_SOURCE_DIR})
add_test(NAME install_files COMMAND bash ${_here}/check_files.sh ${_prefix} ${PROJECT_VERSION} ${_gui})
set_tests_properties(install_cli install_files PROPERTIES LABELS install
  FIXTURES_REQUIRED graspbox_installed)
set_tests_properties(install_files PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME install_consumer COMMAND bash ${_here}/check_consumer.sh ${_prefix} ${CMAKE_SOURCE_DIR}
  ${PROJECT_VERSION})
set_tests_properties(install_consumer PROPERTIES LABELS install FIXTURES_REQUIRED graspbox_installed
  TIMEOUT 600 ENVIRONMENT CMAKE=${CMAKE_COMMAND})
if(TARGET graspbox_python)
  add_test(NAME install_python COMMAND bash ${_here}/check_python.sh ${_prefix} ${GRASPBOX_PYTHON_EXECUTABLE})
  set_tests_properties(install_python PROPERTIES LABELS install FIXTURES_REQUIRED graspbox_installed)
endif()
if(_gui)
  add_test(NAME install_gui COMMAND bash ${_here}/check_gui.sh ${_prefix} ${PROJECT_VERSION})
  set_tests_properties(install_gui PROPERTIES LABELS install FIXTURES_REQUIRED graspbox_installed
    SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

add_test(NAME package_deb COMMAND bash ${_here}/check_package.sh ${CMAKE_BINARY_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/package ${PROJECT_VERSION} ${CMAKE_SOURCE_DIR} ${_gui})
set_tests_properties(package_deb PROPERTIES LABELS package SKIP_RETURN_CODE 77 TIMEOUT 1200
  ENVIRONMENT CPACK=${CMAKE_CPACK_COMMAND})
