// The blocked element kernel (CstBlockKernel.hpp: sixteen elements at a time, the damped law vectorised) against
// CstForceKernel one element at a time, on the same random perturbed grid: corner forces, viscous power and the
// gathered nodal forces must be the same to the bit. The blocked kernel runs twice: built here for the x86-64
// baseline alone (FRACAS_NO_CPU_CLONES), and as the library runs it (computeElementForces: the widest clone the
// CPU has). With damping in every element (every full block takes the vectorised path) and with damping in a
// random 70 % of them (most blocks fall back to the element-by-element path). And the damage zone's case: elements
// with nodes of their own, whose corners add into their nodes directly, most blocks with consecutive nodes.
// The test's kernels take non-const displacement views: other instantiations than the library's, so the two
// builds of the blocked code never meet under one name.
#define FRACAS_NO_CPU_CLONES
#include "Avx2Kernels.hpp"
#include "PortabilityCases.hpp"
#include "fracas/elasticity/CstForces.hpp"
#include "fracas/elasticity/DirectCorners.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace fracas::portability;

namespace {

using Case = ElementCase<fracas::ExecSpace>;

void expectSame(const Case& a, const Case& b, const std::string& what) {
  EXPECT_EQ(bitwiseDifferences(flatten(a.corners), flatten(b.corners)), 0u) << what << ": corner forces";
  EXPECT_EQ(bitwiseDifferences(flatten(a.viscousPower), flatten(b.viscousPower)), 0u) << what << ": viscous power";
  EXPECT_EQ(bitwiseDifferences(flatten(a.force), flatten(b.force)), 0u) << what << ": nodal forces";
}

// Beta 2.75 ms in a random share of the elements, 0 in the others.
void dampSome(Case& c, double share, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  c.elementDamping = Kokkos::View<double*, Case::Mem>("element damping", c.numElements);
  auto h = Kokkos::create_mirror_view(c.elementDamping);
  for (int e = 0; e < c.numElements; ++e) h(e) = unit(random) < share ? 2.75e-3 : 0.0;
  Kokkos::deep_copy(c.elementDamping, h);
}

void expectSamePaths(double dampedShare) {
  Case each(61, 41, 7), blocked(61, 41, 7), library(61, 41, 7);  // 5002 elements: a partial last block (of 10)
  if (dampedShare < 1.0)
    for (Case* c : {&each, &blocked, &library}) dampSome(*c, dampedShare, 3);
  each.each = true;
  each.run();
  blocked.run();
  fracas::elasticity::computeElementForces(library.kernel<fracas::ConstNodalView>(), library.numElements);
  fracas::gatherSlotsOn<fracas::ExecSpace>(library.offsets, library.slots, library.corners, library.force);
  Kokkos::fence();
  expectSame(each, blocked, "blocked (baseline) against element by element");
  expectSame(each, library, "library against element by element");
  if (avx2KernelsRunHere()) {  // the AVX2 build, which the library runs on AVX2-only CPUs
    Case avx2(61, 41, 7);
    if (dampedShare < 1.0) dampSome(avx2, dampedShare, 3);
    runElementsAvx2(avx2);
    expectSame(each, avx2, "blocked (AVX2) against element by element");
  }
  size_t powered = 0;
  for (double p : flatten(each.viscousPower)) powered += p > 0.0;
  EXPECT_GT(powered, static_cast<size_t>(0.5 * dampedShare * each.numElements));  // the damping acts
}

}  // namespace

TEST(CstBlock, DampedEverywhereMatchesElementByElementBitwise) { expectSamePaths(1.0); }

// Every corner into its own node directly (DirectCorners.hpp), through the consecutive blocks' vector loads and
// stores where the block's nodes are 3 e .. 3 e + 2, against element by element into slots and the gather; the
// blocked kernel as the library runs it and built here for the baseline.
TEST(CstBlock, ElementsWithTheirOwnNodesMatchElementByElementBitwise) {
  Case each(31, 21, 9, true), direct(31, 21, 9, true), baseline(31, 21, 9, true);  // 1302: a partial last block
  each.each = true;
  each.run();
  const int ne = direct.numElements, blocks = (ne + fracas::elasticity::kBlockElements - 1) /
                                               fracas::elasticity::kBlockElements;
  // Every node has one element, so every corner's target is its node (owned = overlap here).
  Kokkos::View<int*, Case::Mem> target("targets", 3 * ne), first("first nodes", blocks);
  const auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), direct.elementNodes);
  std::vector<int> cornerNodes(3 * ne);
  for (int c = 0; c < 3 * ne; ++c) cornerNodes[c] = nodes(c / 3, c % 3);
  const std::vector<int> starts =
      fracas::elasticity::consecutiveBlockStarts(cornerNodes, fracas::elasticity::kBlockElements);
  auto ht = Kokkos::create_mirror_view(target);
  auto hf = Kokkos::create_mirror_view(first);
  for (int c = 0; c < 3 * ne; ++c) ht(c) = cornerNodes[c];
  int consecutive = 0;
  for (int b = 0; b < blocks; ++b) consecutive += (hf(b) = starts[b]) >= 0;
  Kokkos::deep_copy(target, ht);
  Kokkos::deep_copy(first, hf);
  const auto directly = [&](auto kernel, Case& c) {
    kernel.cornerTarget = target;
    kernel.force = c.force;
    kernel.blockFirstNode = kernel.blockFirstTarget = first;
    return kernel;
  };
  fracas::elasticity::computeElementForces(directly(direct.kernel<fracas::ConstNodalView>(), direct), ne);
  fracas::elasticity::BlockedCstForces<fracas::ExecSpace, Case::Mem, Case::Nodal>::run(
      directly(baseline.kernel(), baseline), ne);
  Kokkos::fence();
  for (const Case* c : {&direct, &baseline}) {
    const char* what = c == &direct ? "library" : "baseline";
    EXPECT_EQ(bitwiseDifferences(flatten(each.viscousPower), flatten(c->viscousPower)), 0u) << what << ": power";
    EXPECT_EQ(bitwiseDifferences(flatten(each.force), flatten(c->force)), 0u) << what << ": nodal forces";
  }
  // The fixture has both kinds of block: most consecutive, a third of them (and the last) not.
  EXPECT_GT(consecutive, blocks / 2);
  EXPECT_LT(consecutive, blocks - blocks / 4);
}

TEST(CstBlock, DampedInPartMatchesElementByElementBitwise) { expectSamePaths(0.7); }

// The rule that marks a block consecutive, on hand-made corner values (blocks of two elements: six corners).
TEST(DirectCorners, ConsecutiveBlockStartsOnlyWhereEveryCornerFollows) {
  using fracas::elasticity::consecutiveBlockStarts;
  const std::vector<int> values = {6, 7, 8, 9, 10, 11,    // consecutive from 6
                                   0, 1, 2, 3, 5, 4,      // two corners swapped
                                   -1, 0, 1, 2, 3, 4,     // a corner without a target
                                   12, 13, 14, 15, 16, 17,  // consecutive from 12
                                   20, 21, 22};           // a partial last block
  EXPECT_EQ(consecutiveBlockStarts(values, 2), (std::vector<int>{6, -1, -1, 12, -1}));
  EXPECT_EQ(consecutiveBlockStarts(values, 1), (std::vector<int>{6, 9, 0, -1, -1, 2, 12, 15, 20}));
  EXPECT_TRUE(consecutiveBlockStarts({}, 16).empty());
}
