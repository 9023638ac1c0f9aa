# The dependencies of the fracas library, shared by the build and by the installed FracasConfig.cmake.
include(CMakeFindDependencyMacro)
find_dependency(MPI COMPONENTS C CXX)
# Trilinos 13.2: ask for the components (find_package(Tpetra 13.2) does not work with Debian's packages).
find_dependency(Trilinos 13.2 COMPONENTS Tpetra Teuchos Kokkos)
find_dependency(METIS)
find_dependency(Gmsh)
find_dependency(HDF5OpenMPI)
if(NOT TARGET Fracas::TrilinosDeps)
  # Trilinos 13.2's imported targets carry no include directories: gather them in one interface target.
  # A source-built Trilinos may list TPL include directories that do not exist (BLAS's /usr/lib/include): drop them.
  set(_fracas_trilinos_includes "")
  foreach(dir IN LISTS Trilinos_INCLUDE_DIRS Trilinos_TPL_INCLUDE_DIRS)
    if(IS_DIRECTORY "${dir}")
      list(APPEND _fracas_trilinos_includes "${dir}")
    endif()
  endforeach()
  add_library(Fracas::TrilinosDeps INTERFACE IMPORTED)
  set_target_properties(Fracas::TrilinosDeps PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${_fracas_trilinos_includes}"
    INTERFACE_LINK_LIBRARIES "${Trilinos_LIBRARIES};${Trilinos_TPL_LIBRARIES}")
  # An OpenMP Kokkos needs the compiler's OpenMP flags in everything that includes it (Kokkos::kokkos would carry
  # them, but Debian's lists a non-existent include directory).
  if(Kokkos_DEVICES MATCHES "OPENMP")
    find_dependency(OpenMP COMPONENTS CXX)
    set_property(TARGET Fracas::TrilinosDeps APPEND PROPERTY INTERFACE_LINK_LIBRARIES OpenMP::OpenMP_CXX)
  endif()
endif()
