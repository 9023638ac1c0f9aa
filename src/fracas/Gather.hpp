#pragma once
// The deterministic scatter: every module writes one contribution per slot (per element corner, per edge end,
// ...) and each owned node sums its slots in the fixed order of its gather list (SlotGather.hpp); only an element
// corner whose node has no other contribution of its module adds into the node directly (DirectCorners.hpp). No
// atomics, so the sums are bitwise the same on every backend, thread count and rank count.
#include "fracas/Discretization.hpp"
#include "fracas/LoopBatch.hpp"
#include "fracas/SlotGather.hpp"

namespace fracas {

// Queued in `loops` where given (LoopBatch.hpp), else launched at once.
template <class ForceView>
void gatherSlots(const GatherLists& lists, const Kokkos::View<double* [2], MemSpace>& contributions,
                 const ForceView& force, LoopBatch* loops = nullptr) {
  const int numRows = static_cast<int>(lists.rows.extent(0));
  if (!loops) {
    gatherSlotsOn<ExecSpace>(lists.offsets, lists.slots, lists.rows.data(), numRows, contributions, force);
    return;
  }
  const int *rows = lists.rows.data(), *offsets = lists.offsets.data(), *slots = lists.slots.data();
  const double* c = contributions.data();
  double* f = force.data();
  const std::ptrdiff_t sc = contributions.stride(0), sd = contributions.stride(1);
  const std::ptrdiff_t fi = force.stride(0), fd = force.stride(1);
  loops->add("fracas::gather_slots", numRows, [=](int begin, int end) {
    gatherSlotRange(begin, end, rows, offsets, slots, c, sc, sd, f, fi, fd);
  });
}

}  // namespace fracas
