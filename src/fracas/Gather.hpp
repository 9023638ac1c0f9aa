#pragma once
// The deterministic scatter: every module writes one contribution per slot (per element corner, per edge end,
// ...) and each owned node sums its slots in the fixed order of its gather list (SlotGather.hpp); only an element
// corner whose node has no other contribution of its module adds into the node directly (DirectCorners.hpp). No
// atomics, so the sums are bitwise the same on every backend, thread count and rank count.
#include "fracas/Discretization.hpp"
#include "fracas/LoopBatch.hpp"
#include "fracas/SlotGather.hpp"

namespace fracas {

// Queued in `loops` where given (LoopBatch.hpp), else run at once.
template <class ForceView>
void gatherSlots(const GatherLists& lists, const Kokkos::View<double* [2], MemSpace>& contributions,
                 const ForceView& force, LoopBatch* loops = nullptr) {
  const SlotGatherRange gather(lists.offsets, lists.slots, lists.rows.data(), contributions, force);
  LoopBatch::addOrRun(loops, "fracas::gather_slots", static_cast<int>(lists.rows.extent(0)), gather);
}

}  // namespace fracas
