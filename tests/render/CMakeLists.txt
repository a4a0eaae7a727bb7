# Render tests, label "render" (docs/headless.md):
#   test_render_support      the scenario format, the image comparison and the headless mode's edges
#   render_<scenario>        every resources/scenarios/*.yaml and tests/render/scenarios/*.yaml (real
#                            hands on YCB scans from tests/data/ycb) rendered by `graspbox --headless` and
#                            compared with tests/baselines/<screenshot>.png (8/255 per channel, at
#                            most 0.5% of the pixels); actual and diff images of a failure are left in
#                            <build>/Testing/Temporary/render/<scenario>/
#   test_scene_update        overlays updated in place draw the image of a scene built fresh
#   render_private_xvfb      the default scene with DISPLAY unset: the headless mode's own Xvfb
# They need an X server: ctest runs under `xvfb-run -a -s "-screen 0 1280x1024x24 -noreset"`
# (tools/dev.sh test; -noreset, else a window opened while the server resets after its last client
# left fails on a busy machine), or the headless mode starts Xvfb itself. Where neither works they are skipped (exit 77),
# except with CI=true, where that is a failure.
#
# After an intended change of the pictures: `cmake --build BUILD --target update-baselines`, look at
# the new tests/baselines/*.png, commit them.

set(GRASPBOX_BASELINE_DIR ${PROJECT_SOURCE_DIR}/tests/baselines)
set(GRASPBOX_RENDER_OUTPUT ${CMAKE_BINARY_DIR}/Testing/Temporary/render)
file(GLOB GRASPBOX_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/scenarios/*.yaml
  ${PROJECT_SOURCE_DIR}/tests/render/scenarios/*.yaml)

add_executable(test_render_support test_render_support.cpp)
target_link_libraries(test_render_support PRIVATE graspbox_scene GTest::gtest_main)
target_compile_definitions(test_render_support PRIVATE
  GRASPBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GRASPBOX_EXE="$<TARGET_FILE:graspbox>")
add_dependencies(test_render_support graspbox)
gtest_discover_tests(test_render_support DISCOVERY_MODE PRE_TEST PROPERTIES LABELS render TIMEOUT 300
  ENVIRONMENT "GRASPBOX_DATA_DIR=${PROJECT_SOURCE_DIR}/resources")

add_executable(test_scene_update test_scene_update.cpp)
target_link_libraries(test_scene_update PRIVATE graspbox_scene GTest::gtest_main)
target_compile_definitions(test_scene_update PRIVATE GRASPBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_scene_update DISCOVERY_MODE PRE_TEST PROPERTIES LABELS render TIMEOUT 300)

foreach(scenario ${GRASPBOX_SCENARIOS})
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME render_${name}
    COMMAND graspbox --headless ${scenario} --output ${GRASPBOX_RENDER_OUTPUT}/${name}
            --baseline-dir ${GRASPBOX_BASELINE_DIR} --threshold 8 --max-fraction 0.005 --skip-without-display)
  set_tests_properties(render_${name} PROPERTIES LABELS render SKIP_RETURN_CODE 77 TIMEOUT 600)
endforeach()

add_test(NAME render_private_xvfb
  COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY
          $<TARGET_FILE:graspbox> --headless ${PROJECT_SOURCE_DIR}/resources/scenarios/default_scene.yaml
          --output ${GRASPBOX_RENDER_OUTPUT}/private_xvfb --baseline-dir ${GRASPBOX_BASELINE_DIR}
          --skip-without-display)
set_tests_properties(render_private_xvfb PROPERTIES LABELS render SKIP_RETURN_CODE 77 TIMEOUT 300)

add_custom_target(update-baselines
  COMMAND graspbox --headless ${GRASPBOX_SCENARIOS} --output ${GRASPBOX_RENDER_OUTPUT}/update
          --update-baselines ${GRASPBOX_BASELINE_DIR}
  DEPENDS graspbox
  COMMENT "Rendering every resources/scenarios/*.yaml into tests/baselines/ (look at them before committing)"
  VERBATIM)
