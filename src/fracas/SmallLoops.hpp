#pragma once
// Per-step loops over a few items (a boundary's nodes). Below kFewItems items the loop runs on the calling thread
// (Kokkos::Serial, which shares the host's memory): waking the other threads and waiting for them costs more than
// such a loop does (about 4 us per launch at 2 threads against 2 us for the whole loop on one, docs/performance.md).
// Each item is independent of the others, so which space runs the loop changes no result.
#include "fracas/LoopBatch.hpp"
#include "fracas/Types.hpp"

#include <Kokkos_Core.hpp>

namespace fracas {

constexpr int kFewItems = 4096;

// f(k) for k = 0 .. n - 1, each k independent of the others.
template <class Functor>
void forEachItem(const char* name, int n, const Functor& f) {
#ifdef KOKKOS_ENABLE_SERIAL
  static_assert(Kokkos::SpaceAccessibility<Kokkos::Serial, MemSpace>::accessible,
                "the few-item loops run on the host, in the kernels' memory");
  if (n < kFewItems) {
    Kokkos::parallel_for(name, Kokkos::RangePolicy<Kokkos::Serial>(0, n), f);
    return;
  }
#endif
  Kokkos::parallel_for(name, Kokkos::RangePolicy<ExecSpace>(0, n), f);
}

// The same queued in `loops` where given (LoopBatch.hpp): on one thread below kFewItems items.
template <class Functor>
void forEachItem(LoopBatch* loops, const char* name, int n, const Functor& f) {
  if (!loops) {
    forEachItem(name, n, f);
    return;
  }
  const auto body = [f](int begin, int end) {
    for (int k = begin; k < end; ++k) f(k);
  };
  if (n < kFewItems)
    loops->addOnOneThread(name, n, body);
  else
    loops->add(name, n, body);
}

}  // namespace fracas
