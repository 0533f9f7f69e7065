# benchmarks: built with the project, run by hand (build/bench/bench_render), not by ctest
find_package(benchmark REQUIRED)

add_executable(bench_render render_bench.cpp)
target_link_libraries(bench_render PRIVATE adam_flags adam_app benchmark::benchmark_main)
target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_render PRIVATE ADAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
