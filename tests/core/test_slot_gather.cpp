// The deterministic gather (SlotGather.hpp) against the sum it documents, written out here: node i adds
// contributions(slots(k)) for k = offsets(i) .. offsets(i + 1) - 1 in that order, starting from 0, to its force.
// Every force must match to the bit, for node counts around the gather's chunk of 128 rows (none, one, a partial
// chunk, exactly one, one more), random list lengths and a non-zero starting force, on the column-major nodal
// layout the integrator uses and on a row-major one. A node with an empty list starts at -0 and must keep it: the
// gather does not touch it (adding +0 would make it +0). The gather that visits only the rows with slots
// (rowsWithSlots, what the modules use) must give the same bits.
#include "fracas/SlotGather.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

namespace {

using Contributions = Kokkos::View<double* [2], Kokkos::HostSpace>;
using Ints = Kokkos::View<int*, Kokkos::HostSpace>;

template <class Force>
int gatherDifferences(int nodes, unsigned seed, bool listedRows) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> value(-1e7, 1e7);
  std::uniform_int_distribution<int> length(0, 4);
  Ints offsets("offsets", nodes + 1);
  std::vector<int> flat;
  for (int n = 0; n < nodes; ++n) {
    offsets(n) = static_cast<int>(flat.size());
    for (int k = length(random); k > 0; --k) flat.push_back(static_cast<int>(flat.size()));
  }
  offsets(nodes) = static_cast<int>(flat.size());
  std::shuffle(flat.begin(), flat.end(), random);  // the slots of a node in no particular order
  Ints slots("slots", flat.size());
  Contributions contributions("contributions", flat.size());
  for (size_t k = 0; k < flat.size(); ++k) {
    slots(k) = flat[k];
    contributions(k, 0) = value(random);
    contributions(k, 1) = value(random);
  }
  Force force("force", nodes, 2);
  std::vector<double> expected(2 * nodes);
  for (int n = 0; n < nodes; ++n)
    for (int d = 0; d < 2; ++d) {
      const bool empty = offsets(n) == offsets(n + 1);
      force(n, d) = empty ? -0.0 : value(random);
      double sum = 0.0;
      for (int k = offsets(n); k < offsets(n + 1); ++k) sum += contributions(slots(k), d);
      expected[2 * n + d] = empty ? force(n, d) : force(n, d) + sum;
    }
  if (listedRows) {
    const Ints rows = fracas::rowsWithSlots(offsets);
    for (size_t r = 0; r < rows.extent(0); ++r)
      if (offsets(rows(r)) == offsets(rows(r) + 1) || (r > 0 && rows(r) <= rows(r - 1))) return -1;
    fracas::gatherSlotsOn<Kokkos::DefaultHostExecutionSpace>(offsets, slots, rows.data(),
                                                             static_cast<int>(rows.extent(0)), contributions, force);
  } else {
    fracas::gatherSlotsOn<Kokkos::DefaultHostExecutionSpace>(offsets, slots, contributions, force);
  }
  Kokkos::fence();
  int differ = 0;
  for (int n = 0; n < nodes; ++n)
    for (int d = 0; d < 2; ++d) differ += std::memcmp(&force(n, d), &expected[2 * n + d], sizeof(double)) != 0;
  return differ;
}

TEST(SlotGather, SumsEachNodesSlotsInListOrder) {
  using ColumnMajor = Kokkos::View<double**, Kokkos::LayoutLeft, Kokkos::HostSpace>;
  using RowMajor = Kokkos::View<double**, Kokkos::LayoutRight, Kokkos::HostSpace>;
  for (const int nodes : {0, 1, 100, 128, 129, 300, 512, 513, 3000})
    for (const bool listed : {false, true}) {
      const char* rows = listed ? " nodes, only the rows with slots, " : " nodes, every row, ";
      EXPECT_EQ(gatherDifferences<ColumnMajor>(nodes, 11 + nodes, listed), 0) << nodes << rows << "column-major";
      EXPECT_EQ(gatherDifferences<RowMajor>(nodes, 29 + nodes, listed), 0) << nodes << rows << "row-major";
    }
}

}  // namespace
