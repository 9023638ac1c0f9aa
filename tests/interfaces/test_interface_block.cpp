// The blocked interface kernel (InterfaceBlockKernel.hpp: eight interfaces at a time, the elastic range without
// branches) against the general path of InterfaceForceKernel one interface at a time, on the same random states:
// every slot force, end state, record and time must be the same to the bit. The blocked kernel runs twice: built
// here for the x86-64 baseline alone (FRACAS_NO_CPU_CLONES), and as the library runs it (computeInterfaceForces:
// the widest clone the CPU has). Two mixes: one that drives most ends through damage and breaking (most
// interfaces leave the blocked path), one that keeps most in the elastic range (most stay on it), with enough of
// everything else (damage growth, sliding, rupture times) to cross over.
// The test's kernels take non-const displacement views: other instantiations than the library's, so the two
// builds of the blocked code never meet under one name.
#define FRACAS_NO_CPU_CLONES
#include "Avx2Kernels.hpp"
#include "PortabilityCases.hpp"
#include "fracas/interfaces/InterfaceForces.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

using namespace fracas::portability;

namespace {

using Case = InterfaceCase<fracas::ExecSpace>;

// The library's path: computeInterfaceForces on its backend, on the case's arrays.
void runLibrary(Case& c, int steps) {
  for (int step = 1; step <= steps; ++step) {
    c.advance(step);
    fracas::interfaces::computeInterfaceForces(c.kernelOf<fracas::ConstNodalView>(step), c.n);
    Kokkos::fence();
  }
}

void expectSame(const Case& a, const Case& b, const std::string& what) {
  EXPECT_EQ(bitwiseDifferences(flatten(a.slot), flatten(b.slot)), 0u) << what << ": slot forces";
  EXPECT_EQ(bitwiseDifferences(flatten(a.state), flatten(b.state)), 0u) << what << ": end state";
  EXPECT_EQ(bitwiseDifferences(flatten(a.record), flatten(b.record)), 0u) << what << ": end record";
  EXPECT_EQ(bitwiseDifferences(flatten(a.times), flatten(b.times)), 0u) << what << ": interface times";
}

// Runs `blocked` (the baseline build), and compares it and the library's path with the general path.
void expectSamePaths(int count, unsigned seed, const InterfaceMix& mix, int steps, Case& blocked) {
  Case each(count, seed, mix), library(count, seed, mix);
  each.each = true;
  each.run(steps);
  blocked.run(steps);
  runLibrary(library, steps);
  expectSame(each, blocked, "blocked (baseline) against general");
  expectSame(each, library, "library against general");
  if (avx2KernelsRunHere()) {  // the AVX2 build, which the library runs on AVX2-only CPUs
    Case avx2(count, seed, mix);
    runInterfacesAvx2(avx2, steps);
    expectSame(each, avx2, "blocked (AVX2) against general");
  }
}

// Ends still undamaged on an interface with cohesion: almost all of them went through the blocked path at every
// step (the others lie in mixed-law blocks or the last partial block).
size_t intactEnds(const Case& c) {
  const auto state = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.state);
  const auto law = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), c.law);
  size_t n = 0;
  for (int q = 0; q < 2 * c.n; ++q) n += law(q / 2) == 0 && state(q, fracas::interfaces::kDamage) == 0.0;
  return n;
}

size_t positive(const std::vector<double>& v, size_t column, size_t width) {
  size_t n = 0;
  for (size_t k = column; k < v.size(); k += width) n += v[k] > 0.0;
  return n;
}

}  // namespace

TEST(InterfaceBlock, DamagingAndBreakingEndsMatchTheGeneralPathBitwise) {
  const InterfaceMix mix;
  Case blocked(5003, 11, mix);  // a partial last block
  expectSamePaths(5003, 11, mix, 20, blocked);
  const auto times = flatten(blocked.times);
  EXPECT_GT(positive(times, fracas::interfaces::kBreakTime, 2), 10u);
}

TEST(InterfaceBlock, ElasticEndsMatchTheGeneralPathBitwise) {
  InterfaceMix mix;
  mix.cohesive = 0.97;
  mix.damaged = 0.05;
  mix.broken = 0.02;
  mix.rate = 0.004;
  Case blocked(8000, 5, mix);
  expectSamePaths(8000, 5, mix, 40, blocked);
  // What the case covers: most ends stayed on the blocked path, and beside them ends damaged, friction slid and
  // rupture times were set.
  const size_t intact = intactEnds(blocked);
  const auto record = flatten(blocked.record);
  const auto width = static_cast<size_t>(fracas::interfaces::kNumEndRecordFields);
  const size_t heated = positive(record, fracas::interfaces::kDissipatedFriction, width);
  const size_t ruptured = positive(record, fracas::interfaces::kRuptureTime, width);
  const size_t weakened = positive(flatten(blocked.times), fracas::interfaces::kWeakeningTime, 2);
  std::cout << intact << " of 16000 ends intact, " << heated << " heated by friction, " << ruptured
            << " with a rupture time, " << weakened << " of 8000 interfaces weakened\n";
  EXPECT_GT(intact, 8000u);
  EXPECT_GT(heated, 100u);
  EXPECT_GT(ruptured, 100u);
  EXPECT_GT(weakened, 100u);
}
