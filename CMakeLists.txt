cmake_minimum_required(VERSION 3.18)
project(Fracas VERSION 0.1.0 DESCRIPTION "FRActure And Slip: dynamic rupture with off-fault damage (FDEM)"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FRACAS_ENABLE_TESTS "Build the test suite" ON)
option(FRACAS_ENABLE_BENCHMARKS "Build the Google Benchmark harness in bench/" ON)

# Another Trilinos 13.2 than the system's, e.g. the OpenMP build of scripts/build-openmp-kokkos.sh --with-tpetra
# (the "openmp" preset): its install prefix. Empty: Debian's (Serial Kokkos).
set(FRACAS_TRILINOS_PREFIX "" CACHE PATH "Install prefix of the Trilinos 13.2 to build against (empty: the system's)")
if(FRACAS_TRILINOS_PREFIX)
  if(NOT EXISTS "${FRACAS_TRILINOS_PREFIX}/lib/cmake/Trilinos/TrilinosConfig.cmake")
    message(FATAL_ERROR "FRACAS_TRILINOS_PREFIX=${FRACAS_TRILINOS_PREFIX} holds no lib/cmake/Trilinos/TrilinosConfig.cmake "
                        "(build it with scripts/build-openmp-kokkos.sh --with-tpetra)")
  endif()
  list(PREPEND CMAKE_PREFIX_PATH "${FRACAS_TRILINOS_PREFIX}")
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(FracasDependencies)
message(STATUS "Fracas: Trilinos ${Trilinos_VERSION} from ${Trilinos_DIR}")
include(GNUInstallDirs)

# One library, Fracas::fracas, assembled from the framework core (src/) and the physics and I/O packages
# (packages/*), each of which adds its own sources.
add_library(fracas SHARED)
add_library(Fracas::fracas ALIAS fracas)
set_target_properties(fracas PROPERTIES EXPORT_NAME fracas VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR})
# Every header is included as "fracas/...": src/ holds fracas/ (the core), the package tree fracas/<pkg> (links to
# packages/<pkg>) and generated/ fracas/Version.hpp; installed, all of them lie under <prefix>/include/fracas/.
include(FracasIncludeTree)
fracas_package_include_tree("${PROJECT_BINARY_DIR}/package-include" "${PROJECT_SOURCE_DIR}")
target_include_directories(fracas PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/package-include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# HDF5 is public: the installed fracas/output/Hdf5Io.hpp includes hdf5.h.
target_link_libraries(fracas PUBLIC Fracas::TrilinosDeps MPI::MPI_CXX HDF5OpenMPI::HDF5
                      PRIVATE METIS::METIS Gmsh::Gmsh)
include(FracasFloatingPoint)
target_compile_options(fracas PRIVATE -Wall -Wextra -Wno-unused-parameter ${FRACAS_FLOATING_POINT_OPTIONS})
configure_file(cmake/Version.hpp.in "${PROJECT_BINARY_DIR}/generated/fracas/Version.hpp" @ONLY)

# Installed executables find the installed libfracas (and dependencies outside the system's directories, such as a
# source-built Trilinos) without LD_LIBRARY_PATH.
file(RELATIVE_PATH _fracas_bin_to_lib "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_INSTALL_RPATH "$ORIGIN/${_fracas_bin_to_lib}")
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

add_subdirectory(src)
add_subdirectory(packages)
add_subdirectory(app)

if(FRACAS_ENABLE_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FRACAS_ENABLE_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Installation: the library, its headers and a package configuration for find_package(Fracas).
include(CMakePackageConfigHelpers)
install(TARGETS fracas EXPORT FracasTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY src/fracas/ "${PROJECT_BINARY_DIR}/generated/fracas/"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fracas FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY packages/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/fracas FILES_MATCHING PATTERN "*.hpp")
set(FRACAS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Fracas)
install(EXPORT FracasTargets NAMESPACE Fracas:: DESTINATION ${FRACAS_CMAKE_DIR})
configure_package_config_file(cmake/FracasConfig.cmake.in "${PROJECT_BINARY_DIR}/FracasConfig.cmake"
                              INSTALL_DESTINATION ${FRACAS_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/FracasConfigVersion.cmake"
                                 COMPATIBILITY SameMajorVersion)
install(FILES "${PROJECT_BINARY_DIR}/FracasConfig.cmake" "${PROJECT_BINARY_DIR}/FracasConfigVersion.cmake"
              cmake/FracasDependencies.cmake cmake/FindMETIS.cmake cmake/FindGmsh.cmake
              cmake/FindHDF5OpenMPI.cmake
        DESTINATION ${FRACAS_CMAKE_DIR})
