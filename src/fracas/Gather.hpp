#pragma once
// The deterministic scatter: every module writes one contribution per slot (per element corner, per edge end,
// ...) and each owned node sums its slots in the fixed order of its gather list. No atomics, so the sums are
// bitwise the same on every backend, thread count and rank count.
#include "fracas/Discretization.hpp"

#include <Kokkos_Core.hpp>

namespace fracas {

template <class ForceView>
void gatherSlots(const GatherLists& lists, const Kokkos::View<double* [2], MemSpace>& contributions,
                 const ForceView& force) {
  const auto offsets = lists.offsets;
  const auto slots = lists.slots;
  const int numNodes = static_cast<int>(offsets.extent(0)) - 1;
  Kokkos::parallel_for(
      "fracas::gather_slots", Kokkos::RangePolicy<ExecSpace>(0, numNodes), KOKKOS_LAMBDA(const int i) {
        double fx = 0.0, fy = 0.0;
        for (int k = offsets(i); k < offsets(i + 1); ++k) {
          fx += contributions(slots(k), 0);
          fy += contributions(slots(k), 1);
        }
        force(i, 0) += fx;
        force(i, 1) += fy;
      });
}

}  // namespace fracas
