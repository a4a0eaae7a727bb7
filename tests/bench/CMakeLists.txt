# Benchmarks (Google Benchmark). Not tests: nothing here is labelled or registered with ctest.
find_package(benchmark REQUIRED)

add_executable(graspbox_bench_closure bench_closure.cpp)
target_link_libraries(graspbox_bench_closure PRIVATE graspbox::core benchmark::benchmark)

# Approach path (docs/path.md): a plain main with its own loop over seeds.
add_executable(graspbox_bench_path bench_path.cpp)
target_link_libraries(graspbox_bench_path PRIVATE graspbox::core)

# Grasp search over the paper's objects (docs/PERFORMANCE.md): a plain main with its own loop.
add_executable(graspbox_bench_search bench_search.cpp)
target_link_libraries(graspbox_bench_search PRIVATE graspbox::core)

# Arm IK on the built-in arm (docs/PERFORMANCE.md): success rate and time per solve.
add_executable(graspbox_bench_ik bench_ik.cpp)
target_link_libraries(graspbox_bench_ik PRIVATE graspbox::core)

# The object's OCPs and convex pieces (docs/PERFORMANCE.md, "OCPs of scanned meshes").
add_executable(graspbox_bench_ocp bench_ocp.cpp)
target_link_libraries(graspbox_bench_ocp PRIVATE graspbox::core)

# Real hands on the YCB objects of ../shared/models (docs/PERFORMANCE.md, "YCB objects and real
# hands"): a plain main with its own loop over scenes, objects and seeds.
add_executable(graspbox_bench_objects bench_objects.cpp)
target_link_libraries(graspbox_bench_objects PRIVATE graspbox::core)
