# Kernel portability tests and benchmarks: a project of its own, built against a Kokkos with both the Serial and
# the OpenMP backends (scripts/build-openmp-kokkos.sh; Debian's has Serial only), needing nothing else of
# Fracas' dependencies. scripts/run-portability-tests.sh configures, builds and runs it.
# Inside an OpenMP build of Fracas (tests/CMakeLists.txt adds it there) it uses that build's Kokkos.
cmake_minimum_required(VERSION 3.18)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(FracasPortability LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  find_package(Kokkos 3.4 REQUIRED)
  kokkos_check(DEVICES Serial OpenMP)  # fails the configuration, naming the backend, if one is missing
  find_package(GTest REQUIRED)
  set(kokkos_target Kokkos::kokkos)
else()
  set(kokkos_target Fracas::TrilinosDeps)  # Trilinos' Kokkos with its include directories and OpenMP flags
endif()
find_package(benchmark QUIET)

set(FRACAS_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../..)
include(${FRACAS_SOURCE_DIR}/cmake/FracasIncludeTree.cmake)
fracas_package_include_tree("${CMAKE_CURRENT_BINARY_DIR}/package-include" "${FRACAS_SOURCE_DIR}")
add_library(fracas_kernels INTERFACE)
target_include_directories(fracas_kernels INTERFACE ${FRACAS_SOURCE_DIR}/src
                                                    ${CMAKE_CURRENT_BINARY_DIR}/package-include
                                                    ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fracas_kernels INTERFACE ${kokkos_target})
include(${FRACAS_SOURCE_DIR}/cmake/FracasFloatingPoint.cmake)
target_compile_options(fracas_kernels INTERFACE ${FRACAS_FLOATING_POINT_OPTIONS})

enable_testing()
add_executable(test_kernel_portability test_kernel_portability.cpp)
target_link_libraries(test_kernel_portability PRIVATE fracas_kernels GTest::gtest)
foreach(threads 1 2)
  add_test(NAME kernel_portability_threads${threads}
           COMMAND test_kernel_portability --kokkos-threads=${threads})
  set_tests_properties(kernel_portability_threads${threads} PROPERTIES LABELS portability PROCESSORS ${threads}
                       ENVIRONMENT "OMP_PROC_BIND=false")
endforeach()

if(benchmark_FOUND)
  add_executable(bench_kernel_backends bench_kernel_backends.cpp)
  target_link_libraries(bench_kernel_backends PRIVATE fracas_kernels benchmark::benchmark)
endif()
