# Benchmarks (Google Benchmark): speed is measured here, never asserted in tests.
find_package(benchmark REQUIRED)
add_executable(bench_analysis analysis_bench.cpp)
target_link_libraries(bench_analysis PRIVATE packsim_core benchmark::benchmark)
target_include_directories(bench_analysis PRIVATE ${VORO_INCLUDE_DIR})
