// Kernel throughput on Serial and on OpenMP at this process's thread count (--kokkos-threads=N), on the inputs
// of the portability tests. scripts/run-portability-tests.sh --bench runs it at 1 and 2 threads and prints the
// OpenMP / Serial ratios of one run each.
#include "PortabilityCases.hpp"

#include <benchmark/benchmark.h>

using namespace fracas::portability;

namespace {

template <class Space>
void ElementForces(benchmark::State& state) {
  ElementCase<Space> c(300, 300, 7);
  for (auto _ : state) c.run();
  state.SetItemsProcessed(state.iterations() * c.numElements);
}

template <class Space>
void InterfaceForces(benchmark::State& state) {
  InterfaceCase<Space> c(100000, 11);
  c.advance(1);
  for (auto _ : state) c.evaluate(1);
  state.SetItemsProcessed(state.iterations() * c.n);
}

template <class Space>
void ContactPairs(benchmark::State& state) {
  ContactCase<Space> c(100000, 13);
  for (auto _ : state) c.run();
  state.SetItemsProcessed(state.iterations() * c.pairs);
}

}  // namespace

BENCHMARK_TEMPLATE(ElementForces, Kokkos::Serial)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_TEMPLATE(ElementForces, Kokkos::OpenMP)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_TEMPLATE(InterfaceForces, Kokkos::Serial)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_TEMPLATE(InterfaceForces, Kokkos::OpenMP)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_TEMPLATE(ContactPairs, Kokkos::Serial)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK_TEMPLATE(ContactPairs, Kokkos::OpenMP)->Unit(benchmark::kMicrosecond)->UseRealTime();

int main(int argc, char** argv) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
