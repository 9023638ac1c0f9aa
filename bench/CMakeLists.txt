# Google Benchmark harness: timings live here, never in pass/fail tests. Every benchmark shares BenchMain.cpp.
find_package(benchmark REQUIRED)
foreach(name bench_elastic bench_damage bench_yardstick)
  add_executable(${name} ${name}.cpp BenchMain.cpp)
  target_link_libraries(${name} PRIVATE Fracas::fracas benchmark::benchmark)
endforeach()
target_compile_definitions(bench_yardstick PRIVATE FRACAS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Per-kernel times through Kokkos Tools (KOKKOS_PROFILE_LIBRARY=build/bench/libfracas_kernel_timer.so).
add_library(fracas_kernel_timer MODULE KernelTimer.cpp)
