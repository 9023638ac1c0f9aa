# Google Benchmark harness: timings live here, never in pass/fail tests.
find_package(benchmark REQUIRED)
add_executable(bench_elastic bench_elastic.cpp)
target_link_libraries(bench_elastic PRIVATE Fracas::fracas benchmark::benchmark)
add_executable(bench_damage bench_damage.cpp)
target_link_libraries(bench_damage PRIVATE Fracas::fracas benchmark::benchmark)
add_executable(bench_yardstick bench_yardstick.cpp)
target_link_libraries(bench_yardstick PRIVATE Fracas::fracas benchmark::benchmark)
target_compile_definitions(bench_yardstick PRIVATE FRACAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
