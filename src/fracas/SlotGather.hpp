#pragma once
// The deterministic scatter's kernel, needing nothing but Kokkos: node i sums the contributions of its slots
// slots(offsets(i)) .. slots(offsets(i + 1) - 1) in that order and adds them to its force. No atomics, so the
// sums are bitwise the same on every backend and thread count.
#include <Kokkos_Core.hpp>

namespace fracas {

template <class ExecSpace, class Offsets, class Slots, class Contributions, class Force>
void gatherSlotsOn(const Offsets& offsets, const Slots& slots, const Contributions& contributions, const Force& force) {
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
