# Finds the Open MPI build of HDF5 (Debian's libhdf5-openmpi-dev), not the serial one that may sit beside it.
# Defines HDF5OpenMPI::HDF5.
find_path(HDF5OpenMPI_INCLUDE_DIR hdf5.h PATHS /usr/include/hdf5/openmpi NO_DEFAULT_PATH)
find_path(HDF5OpenMPI_INCLUDE_DIR hdf5.h PATH_SUFFIXES hdf5/openmpi)
find_library(HDF5OpenMPI_LIBRARY NAMES hdf5_openmpi PATH_SUFFIXES hdf5/openmpi)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(HDF5OpenMPI REQUIRED_VARS HDF5OpenMPI_LIBRARY HDF5OpenMPI_INCLUDE_DIR)
if(HDF5OpenMPI_FOUND AND NOT TARGET HDF5OpenMPI::HDF5)
  add_library(HDF5OpenMPI::HDF5 UNKNOWN IMPORTED)
  set_target_properties(HDF5OpenMPI::HDF5 PROPERTIES IMPORTED_LOCATION "${HDF5OpenMPI_LIBRARY}"
                        INTERFACE_INCLUDE_DIRECTORIES "${HDF5OpenMPI_INCLUDE_DIR}")
endif()
mark_as_advanced(HDF5OpenMPI_INCLUDE_DIR HDF5OpenMPI_LIBRARY)
