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
  add_library(Fracas::TrilinosDeps INTERFACE IMPORTED)
  set_target_properties(Fracas::TrilinosDeps PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${Trilinos_INCLUDE_DIRS};${Trilinos_TPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${Trilinos_LIBRARIES};${Trilinos_TPL_LIBRARIES}")
endif()
