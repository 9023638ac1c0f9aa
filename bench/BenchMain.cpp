// The main of every benchmark: Tpetra (MPI, Kokkos) around Google Benchmark.
#include "fracas/MpiStart.hpp"

#include <Tpetra_Core.hpp>
#include <benchmark/benchmark.h>

int main(int argc, char** argv) {
  fracas::preferLeanMpiSingleton();
  Tpetra::ScopeGuard scope(&argc, &argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
