#pragma once
// The Kokkos execution space the kernels run on and its thread count, for the run summary and --check (the
// backend is a build choice, the thread count a run-time one: --kokkos-threads=N or OMP_NUM_THREADS).
#include <string>

namespace fracas {

struct BackendInfo {
  std::string space;  // "Serial", "OpenMP"
  int threads;
};

BackendInfo backend();
std::string describe(const BackendInfo& info);  // "OpenMP, 2 threads"

}  // namespace fracas
