# The Python module `graspbox` (pybind11): graspbox/_graspbox.so next to the package's .py files in
# build/python/graspbox, so `PYTHONPATH=build/python python3 -c "import graspbox"` works from a
# build; installed into Debian's python3 path by the .deb (component python).
# Debian's python3 (the one the .deb installs for), not another one first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)
set(GRASPBOX_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "the python3 of the module")

set(GRASPBOX_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/graspbox)
file(MAKE_DIRECTORY ${GRASPBOX_PYTHON_DIR})
# The package's Python files are linked, not copied: an edit shows in the build tree at once.
file(GLOB GRASPBOX_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/graspbox/*.py)
foreach(py ${GRASPBOX_PYTHON_FILES})
  get_filename_component(name ${py} NAME)
  file(CREATE_LINK ${py} ${GRASPBOX_PYTHON_DIR}/${name} SYMBOLIC)
endforeach()

# NO_EXTRAS: no link-time optimisation or stripping (the build stays fast; CPack strips).
pybind11_add_module(graspbox_python MODULE NO_EXTRAS src/module.cpp)
set_target_properties(graspbox_python PROPERTIES OUTPUT_NAME _graspbox
  LIBRARY_OUTPUT_DIRECTORY ${GRASPBOX_PYTHON_DIR})
target_link_libraries(graspbox_python PRIVATE graspbox::core)

# Debian's python3 reads /usr/lib/python3/dist-packages.
set(GRASPBOX_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
  "Where the graspbox package is installed, relative to the prefix")
install(TARGETS graspbox_python LIBRARY DESTINATION ${GRASPBOX_PYTHON_INSTALL_DIR}/graspbox
  COMPONENT python)
install(FILES ${GRASPBOX_PYTHON_FILES} DESTINATION ${GRASPBOX_PYTHON_INSTALL_DIR}/graspbox
  COMPONENT python)

if(GRASPBOX_BUILD_TESTS)
  # One ctest per pytest file (label "python"), against the build tree's module and CLI.
  file(GLOB GRASPBOX_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t ${GRASPBOX_PYTHON_TESTS})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME python_${name}
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t})
    set_tests_properties(python_${name} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;GRASPBOX_CLI=$<TARGET_FILE:graspbox-cli>;GRASPBOX_DATA_DIR=${CMAKE_SOURCE_DIR}/resources;GRASPBOX_SOURCE_DIR=${CMAKE_SOURCE_DIR};GRASPBOX_SHARED_DIR=${CMAKE_SOURCE_DIR}/../shared")
  endforeach()
endif()
