# libFuzzer harnesses of the loaders (docs/fuzzing.md). Configured only with -DGRASPBOX_FUZZ=ON and
# clang; the top-level CMakeLists.txt then instruments the whole tree (core included) with
# -fsanitize=fuzzer-no-link,address,undefined, and the harnesses link libFuzzer's main here.
# `ninja graspbox_fuzzers` builds them all and nothing else (no UI, no tests, no app).
set(GRASPBOX_FUZZ_TARGETS
  mesh_stl mesh_obj mesh_ply mesh_off mesh_dae mesh_gltf mesh_glb
  urdf hand scene object contacts scenario)
add_custom_target(graspbox_fuzzers)
foreach(target ${GRASPBOX_FUZZ_TARGETS})
  add_executable(fuzz_${target} fuzz_target.cpp)
  target_link_libraries(fuzz_${target} PRIVATE graspbox::core)
  target_compile_definitions(fuzz_${target} PRIVATE
    GRASPBOX_FUZZ_TARGET="${target}" GRASPBOX_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(graspbox_fuzzers fuzz_${target})
endforeach()
