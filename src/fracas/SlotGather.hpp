#pragma once
// The deterministic scatter's kernel, needing nothing but Kokkos: node i sums the contributions of its slots
// slots(offsets(i)) .. slots(offsets(i + 1) - 1) in that order and adds them to its force. A node without slots
// is not touched: adding 0 would change only a force of -0, and no force is -0 (the forces are cleared to +0, and
// a sum is -0 only where both terms are). No atomics, so the sums are bitwise the same on every backend and
// thread count. Host backends only (Serial, OpenMP): the loop is a plain host function.
#include <Kokkos_Core.hpp>

#include <cstddef>

namespace fracas {

// Rows begin to end - 1 over raw arrays (contribution c's component d at contribution[c sc + d sd], node i's
// force at force[i fi + d fd]); row r is node rows[r], or node r where rows is null. A plain function, not
// inlined, so that both backends run the same loop: the same loop written in the parallel_for's lambda ran 30 %
// slower inside OpenMP's outlined region.
__attribute__((noinline)) inline void gatherSlotRange(int begin, int end, const int* __restrict rows,
                                                      const int* __restrict offsets, const int* __restrict slots,
                                                      const double* __restrict contribution, std::ptrdiff_t sc,
                                                      std::ptrdiff_t sd, double* __restrict force, std::ptrdiff_t fi,
                                                      std::ptrdiff_t fd) {
  for (int r = begin; r < end; ++r) {
    const int i = rows ? rows[r] : r;
    const int first = offsets[i], last = offsets[i + 1];
    if (first == last) continue;
    double fx = 0.0, fy = 0.0;
    for (int k = first; k < last; ++k) {
      const double* c = contribution + slots[k] * sc;
      fx += c[0];
      fy += c[sd];
    }
    force[i * fi] += fx;
    force[i * fi + fd] += fy;
  }
}

// The nodes with at least one slot, ascending: all that a gather needs to visit. A module's slots often reach a
// small part of the nodes (a fault's, the shared corners'), and the others would cost a pass over their offsets.
template <class Offsets>
Kokkos::View<int*, typename Offsets::memory_space> rowsWithSlots(const Offsets& offsets) {
  const int numNodes = offsets.extent(0) > 0 ? static_cast<int>(offsets.extent(0)) - 1 : 0;
  const auto o = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), offsets);
  int count = 0;
  for (int i = 0; i < numNodes; ++i) count += o(i) != o(i + 1);
  Kokkos::View<int*, typename Offsets::memory_space> rows("gather rows", count);
  const auto h = Kokkos::create_mirror_view(rows);
  count = 0;
  for (int i = 0; i < numNodes; ++i)
    if (o(i) != o(i + 1)) h(count++) = i;
  Kokkos::deep_copy(rows, h);
  return rows;
}

// A gather's raw arrays and strides, taken from its views once: gather(begin, end) sums rows begin .. end - 1
// (gatherSlotRange), row r being node rows[r], or node r where rows is null.
struct SlotGatherRange {
  const int *rows, *offsets, *slots;
  const double* contribution;
  std::ptrdiff_t sc, sd;
  double* force;
  std::ptrdiff_t fi, fd;

  template <class Offsets, class Slots, class Contributions, class Force>
  SlotGatherRange(const Offsets& o, const Slots& s, const int* r, const Contributions& c, const Force& f)
      : rows(r), offsets(o.data()), slots(s.data()), contribution(c.data()), sc(c.stride(0)), sd(c.stride(1)),
        force(f.data()), fi(f.stride(0)), fd(f.stride(1)) {}

  void operator()(int begin, int end) const {
    gatherSlotRange(begin, end, rows, offsets, slots, contribution, sc, sd, force, fi, fd);
  }
};

// Sums the slots of the nodes listed in `rows` (rowsWithSlots), or of every node where `rows` is null.
template <class ExecSpace, class Offsets, class Slots, class Contributions, class Force>
void gatherSlotsOn(const Offsets& offsets, const Slots& slots, const int* rows, int numRows,
                   const Contributions& contributions, const Force& force) {
  static_assert(Kokkos::SpaceAccessibility<ExecSpace, Kokkos::HostSpace>::accessible,
                "gatherSlotsOn runs on host execution spaces");
  if (numRows <= 0) return;
  constexpr int kRowsPerChunk = 128;  // small enough that a gather of a few thousand rows splits evenly
  const SlotGatherRange gather(offsets, slots, rows, contributions, force);
  Kokkos::parallel_for(
      "fracas::gather_slots", Kokkos::RangePolicy<ExecSpace>(0, (numRows + kRowsPerChunk - 1) / kRowsPerChunk),
      KOKKOS_LAMBDA(const int chunk) {
        const int begin = chunk * kRowsPerChunk, end = begin + kRowsPerChunk;
        gather(begin, end < numRows ? end : numRows);
      });
}

// Every node's slots.
template <class ExecSpace, class Offsets, class Slots, class Contributions, class Force>
void gatherSlotsOn(const Offsets& offsets, const Slots& slots, const Contributions& contributions, const Force& force) {
  const int numNodes = static_cast<int>(offsets.extent(0)) - 1;
  gatherSlotsOn<ExecSpace>(offsets, slots, nullptr, numNodes, contributions, force);
}

}  // namespace fracas
