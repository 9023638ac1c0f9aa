#pragma once
// The interface forces in blocks of eight interfaces (sixteen ends), the common case in a loop over the ends that
// the compiler vectorises, so that one instruction advances several ends. The common case: an interface with
// cohesion whose two ends stay inside the elastic range (no damage growth in this evaluation, D < 1), the state of
// almost every interface of a damage zone at almost every step. Any other interface (a fault's, one damaging or
// broken, a block of mixed laws, the last partial block) goes through InterfaceForceKernel's general path.
// Both paths call the same law (CohesiveLaw.hpp) and sum the work in the same order, so the results are the same
// to the bit whichever path an interface takes (tests/interfaces/test_interface_block.cpp checks it on random states).
// Three phases per block: gather into per-end arrays, the law on the arrays (no memory but the arrays), store
// back; the end state is column-major (EndStateView), so each field of the sixteen ends is one run.
// Eight interfaces, not four: the law then runs over two AVX-512 vectors (four AVX2) whose chains overlap, and
// the gather and store of a block cost less per interface (docs/performance.md: 1.05x the whole step).
#include "fracas/CpuClones.hpp"
#include "fracas/interfaces/InterfaceKernel.hpp"

#include <stdexcept>
#include <type_traits>

namespace fracas::interfaces {

constexpr int kBlockInterfaces = 8;

template <class MemSpace, class DisplacementView>
struct BlockedInterfaceForces {
  static constexpr int B = kBlockInterfaces, E = 2 * kBlockInterfaces;
  static_assert(std::is_same_v<typename decltype(InterfaceForceKernel<MemSpace, DisplacementView>::slot)::array_layout,
                               Kokkos::LayoutRight>,
                "the slot forces are stored as row-major runs");
  InterfaceForceKernel<MemSpace, DisplacementView> k;
  int count;  // interfaces

  KOKKOS_INLINE_FUNCTION void operator()(const int block) const {
    const int i0 = B * block;
    if (i0 + B > count || !uniformCohesiveLaw(i0)) {
      for (int i = i0; i < i0 + B && i < count; ++i) k(i);
      return;
    }
    bool general[B];
    intactBlock(i0, general);
    for (int j = 0; j < B; ++j)
      if (general[j]) k(i0 + j);
  }

  template <class ExecSpace>
  static void run(const InterfaceForceKernel<MemSpace, DisplacementView>& kernel, int numInterfaces) {
    requireContiguousSlots(kernel);
    const int blocks = (numInterfaces + B - 1) / B;
    Kokkos::parallel_for("fracas::interface_forces", Kokkos::RangePolicy<ExecSpace>(0, blocks),
                         BlockedInterfaceForces{kernel, numInterfaces});
  }

  // The block's store writes each end's slots as one run.
  static void requireContiguousSlots(const InterfaceForceKernel<MemSpace, DisplacementView>& kernel) {
    if (!kernel.slot.span_is_contiguous()) throw std::logic_error("BlockedInterfaceForces: padded slot view");
  }

 private:
  KOKKOS_INLINE_FUNCTION bool uniformCohesiveLaw(const int i0) const {
    const int first = k.law(i0);
    for (int j = 1; j < B; ++j)
      if (k.law(i0 + j) != first) return false;
    return k.table(first).cohesive;
  }

  // The elastic-range path of the B interfaces from i0 (AVX-512, AVX2 or baseline, CpuClones.hpp). Sets
  // general[j] for an interface it leaves to the general path (an end beyond its elastic range, or broken), whose
  // state and records it leaves as they were.
  FRACAS_CPU_CLONES void intactBlock(const int i0, bool general[B]) const {
    const InterfaceLaw L = k.table(k.law(i0));
    const auto& s = k.s;
    const int q0 = 2 * i0;
    // Gather: geometry and constants per end; the end state field by field.
    double nx[E], ny[E], tx[E], ty[E], opening[E], slip[E], h[E], elasticI[E], elasticII[E], stiffness[E], fs[E];
    for (int j = 0; j < B; ++j) {
      const int i = i0 + j;
      double n[2], t[2];
      k.geo.frame(i, n, t);
      for (int end = 0; end < 2; ++end) {
        const int e = 2 * j + end;
        k.geo.relative(i, end, n, t, opening[e], slip[e]);
        nx[e] = n[0];
        ny[e] = n[1];
        tx[e] = t[0];
        ty[e] = t[1];
      }
    }
    // The constants, both ends of an interface alike: runs of the columns, spread over the ends (vectorised).
    for (int j = 0; j < B; ++j) {
      const int i = i0 + j;
      h[2 * j] = h[2 * j + 1] = k.length(i);
      elasticI[2 * j] = elasticI[2 * j + 1] = k.constants(i, kElasticI);
      elasticII[2 * j] = elasticII[2 * j + 1] = k.constants(i, kElasticII);
      stiffness[2 * j] = stiffness[2 * j + 1] = k.constants(i, kFrictionStiffness);
      fs[2 * j] = k.fs(i, 0);
      fs[2 * j + 1] = k.fs(i, 1);
    }
    double old[kNumEndFields][E];
    for (int f = 0; f < kNumEndFields; ++f)
      for (int e = 0; e < E; ++e) old[f][e] = s(q0 + e, f);
    bool leave[E];
    for (int e = 0; e < E; ++e)
      leave[e] = (old[kDamage][e] >= 1.0) | (opening[e] > elasticI[e]) |
                 (Kokkos::Experimental::fabs(slip[e]) > elasticII[e]);
    // The ends that keep their state (their interface goes to the general path): a mask as wide as the state, so
    // that the store's choice is one vector select (a bool mask made it a branch per end and field).
    long long stay[E];
    for (int j = 0; j < B; ++j) {
      stay[2 * j] = stay[2 * j + 1] = leave[2 * j] | leave[2 * j + 1];
      general[j] = stay[2 * j] != 0;
    }

    // The law of CohesiveLaw.hpp on every end (cohesiveTractionAt: D does not grow in the elastic range,
    // contactPressure, frictionTraction, frictionHeat), then InterfaceForceKernel's work, slip rate and slot forces.
    // Its choices are selects once inlined (the build has no trapping math), so the compiler vectorises the loop
    // in the vector clones; the baseline clone keeps some branches, which measured no slower than its 2-wide vectors.
    double next[kNumEndFields][E], heat[E], force[4][E];
    for (int e = 0; e < E; ++e) {
      const double w = 0.5 * h[e];
      const CohesiveMode I{L.cohesion.tensileStrength, elasticI[e], 0.0}, II{L.cohesion.cohesion, elasticII[e], 0.0};
      const CohesiveTraction c = cohesiveTractionAt(I, II, opening[e], slip[e], old[kDamage][e]);
      const double p = contactPressure(L.cohesion.penalty, h[e], opening[e]);
      const double path0 = old[kPath][e], increment = slip[e] - old[kLastSlip][e];
      const FrictionParameters fp{fs[e], L.dynamicFriction, L.criticalSlip, 0.0};  // the stiffness is a constant
      FrictionState fst{old[kStick][e], path0, old[kLastSlip][e]};
      double strength;
      const double friction = frictionTraction(fp, stiffness[e], slip[e], p, fst, strength);
      const double lastFriction = old[kLastFriction][e];
      heat[e] = w * frictionHeat(strength, path0, fst.path, lastFriction, friction);
      const double sigma = c.normal - p;
      const double dOpening = opening[e] - old[kLastOpening][e];
      next[kDamage][e] = old[kDamage][e];
      next[kStick][e] = fst.stick;
      next[kPath][e] = fst.path > path0 ? fst.path : path0;
      next[kLastSlip][e] = slip[e];
      next[kLastOpening][e] = opening[e];
      next[kLastNormal][e] = sigma;
      next[kLastCohesiveShear][e] = c.shear;
      next[kLastFriction][e] = friction;
      next[kWorkNormal][e] = old[kWorkNormal][e] + w * 0.5 * (old[kLastNormal][e] + sigma) * dOpening;
      next[kWorkCohesiveShear][e] =
          old[kWorkCohesiveShear][e] + w * 0.5 * (old[kLastCohesiveShear][e] + c.shear) * increment;
      next[kWorkFriction][e] = old[kWorkFriction][e] + w * 0.5 * (lastFriction + friction) * increment;
      const double rate = increment / k.dt;
      next[kSlipRate][e] = k.dt > 0.0 ? rate : 0.0;
      // The traction resists opening and slip: it pulls A towards B and B back.
      const double shear = c.shear + friction;
      force[0][e] = w * (sigma * nx[e] + shear * tx[e]);
      force[1][e] = w * (sigma * ny[e] + shear * ty[e]);
      force[2][e] = -force[0][e];
      force[3][e] = -force[1][e];
    }

    // Store: an interface left to the general path keeps its state, which that path starts from. D does not change
    // here, so its column (the first) is not written and its cache lines stay clean. Over raw columns, without a
    // test per field, so that each field's choice is one vector select.
    static_assert(kDamage == 0, "the damage column is the first of the end state");
    for (int f = 1; f < kNumEndFields; ++f) {
      double* __restrict column = &s(q0, f);
      for (int e = 0; e < E; ++e) column[e] = stay[e] ? old[f][e] : next[f][e];
    }
    // End e's two slot rows (A, then B; x and y each) are the doubles 4 e .. 4 e + 3 from the block's first (the
    // slot view is row-major, asserted above, and unpadded, run() checks it), stored as one interleaved run; the
    // general path rewrites its own.
    double* __restrict slots = &k.slot(4 * i0, 0);
    for (int e = 0; e < E; ++e)
      for (int c = 0; c < 4; ++c) slots[4 * e + c] = force[c][e];
    // The records, written only when they change: friction heat, rupture time, the first weakening. Which ends
    // might write one is found for all lanes at once (most blocks have none).
    long long record[E], any = 0;
    for (int e = 0; e < E; ++e) {
      record[e] = (stay[e] == 0) & ((next[kPath][e] > old[kPath][e]) |
                                    (Kokkos::Experimental::fabs(next[kSlipRate][e]) > k.threshold) |
                                    (old[kDamage][e] > 0.0));
      any |= record[e];
    }
    if (!any) return;
    for (int e = 0; e < E; ++e) {
      if (!record[e]) continue;
      const int q = q0 + e, i = i0 + e / 2;
      if (next[kPath][e] > old[kPath][e]) k.r(q, kDissipatedFriction) += heat[e];
      if (Kokkos::Experimental::fabs(next[kSlipRate][e]) > k.threshold && k.r(q, kRuptureTime) < 0.0)
        k.r(q, kRuptureTime) = k.time;
      if (old[kDamage][e] > 0.0 && k.times(i, kWeakeningTime) < 0.0) k.times(i, kWeakeningTime) = k.time;
    }
  }
};

}  // namespace fracas::interfaces
