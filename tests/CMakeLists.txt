# Tests: one executable per package or physics fact, with ctest labels (unit, physics, mpi, input, install).
find_package(GTest REQUIRED)
include(GoogleTest)
find_program(FRACAS_MPIEXEC NAMES mpirun mpiexec REQUIRED)
set(FRACAS_MPIEXEC_FLAGS --allow-run-as-root --oversubscribe CACHE STRING "Extra flags for mpirun in tests")

# fracas_add_test(NAME name SOURCES ... LABELS ... [RANKS n ...]): one ctest per rank count.
function(fracas_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LABELS;RANKS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE Fracas::fracas GTest::gtest)
  target_compile_options(${T_NAME} PRIVATE ${FRACAS_FLOATING_POINT_OPTIONS})
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  if(NOT T_RANKS)
    set(T_RANKS 1)
  endif()
  foreach(n IN LISTS T_RANKS)
    set(test_name ${T_NAME}_np${n})
    # One rank runs as a plain process (an MPI singleton, as a user runs fracas): mpirun -np 1 costs 2-3 s a time.
    if(n EQUAL 1)
      add_test(NAME ${test_name} COMMAND $<TARGET_FILE:${T_NAME}>)
    else()
      add_test(NAME ${test_name}
               COMMAND ${FRACAS_MPIEXEC} ${FRACAS_MPIEXEC_FLAGS} -np ${n} $<TARGET_FILE:${T_NAME}>)
    endif()
    set(labels ${T_LABELS})
    if(n GREATER 1)
      list(APPEND labels mpi)
    endif()
    set_tests_properties(${test_name} PROPERTIES LABELS "${labels}" PROCESSORS ${n}
                         ENVIRONMENT "OMPI_MCA_rmaps_base_oversubscribe=1")
  endforeach()
endfunction()

# The blocked kernels built for AVX2 alone, for the block tests (tests/portability/Avx2Kernels.hpp).
add_library(fracas_avx2_kernels STATIC ${CMAKE_CURRENT_SOURCE_DIR}/portability/Avx2Kernels.cpp)
target_link_libraries(fracas_avx2_kernels PUBLIC Fracas::fracas)
target_include_directories(fracas_avx2_kernels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/portability)
target_compile_options(fracas_avx2_kernels PRIVATE ${FRACAS_FLOATING_POINT_OPTIONS})
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(fracas_avx2_kernels PRIVATE -mavx2)
endif()

foreach(dir core mesh output interfaces contact physics app install)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# The kernels on Serial against OpenMP: in an OpenMP build here too (elsewhere scripts/run-portability-tests.sh
# builds the directory as a project of its own against a Kokkos-only prefix).
if(Kokkos_DEVICES MATCHES "OPENMP")
  add_subdirectory(portability)
endif()
