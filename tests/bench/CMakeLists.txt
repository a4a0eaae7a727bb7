# Benchmarks (Google Benchmark). Not tests: nothing here is labelled or registered with ctest.
find_package(benchmark REQUIRED)

add_executable(graspbox_bench_closure bench_closure.cpp)
target_link_libraries(graspbox_bench_closure PRIVATE graspbox::core benchmark::benchmark)
