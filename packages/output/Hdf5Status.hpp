#pragma once
// What a program needs to know of HDF5 at exit, without HDF5's headers.

namespace fracas::hdf5 {

// HDF5 objects (files, groups, datasets, ...) still open in this process. After a write failed on a full disk,
// HDF5 may keep a half-closed dataset that its own clean-up at exit (run from MPI_Finalize) crashes on.
long long openObjectCount();

}  // namespace fracas::hdf5
