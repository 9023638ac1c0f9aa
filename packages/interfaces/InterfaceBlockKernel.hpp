#pragma once
// The interface forces in blocks of four interfaces (eight ends), with the common case written without branches
// so that the compiler advances several ends with one vector instruction. The common case: an interface with
// cohesion whose two ends stay inside the elastic range (no damage growth in this evaluation, D < 1), the state of
// almost every interface of a damage zone at almost every step. Any other interface (a fault's, one damaging or
// broken, a block of mixed laws, the last partial block) goes through InterfaceForceKernel's general path.
// Both paths evaluate the same expressions in the same order, so the results are the same to the bit whichever
// path an interface takes (tests/interfaces/test_interface_block.cpp checks it on random states).
// Three phases per block: gather into per-end arrays, the law on the arrays (no branches, no memory but the
// arrays), store back; the end state is column-major (EndStateView), so each field of the eight ends is one run.
#include "fracas/CpuClones.hpp"
#include "fracas/interfaces/InterfaceKernel.hpp"

namespace fracas::interfaces {

constexpr int kBlockInterfaces = 4;

template <class MemSpace, class DisplacementView>
struct BlockedInterfaceForces {
  static constexpr int B = kBlockInterfaces, E = 2 * kBlockInterfaces;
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
    const int blocks = (numInterfaces + B - 1) / B;
    Kokkos::parallel_for("fracas::interface_forces", Kokkos::RangePolicy<ExecSpace>(0, blocks),
                         BlockedInterfaceForces{kernel, numInterfaces});
  }

 private:
  KOKKOS_INLINE_FUNCTION bool uniformCohesiveLaw(const int i0) const {
    const int first = k.law(i0);
    for (int j = 1; j < B; ++j)
      if (k.law(i0 + j) != first) return false;
    return k.table(first).cohesive;
  }

  // The elastic-range path of the four interfaces from i0 (AVX2 or baseline, CpuClones.hpp). Sets general[j] for
  // an interface it leaves to the general path (an end beyond its elastic range, or broken), whose state and
  // records it leaves as they were.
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
        h[e] = k.length(i);
        elasticI[e] = k.constants(i, kElasticI);
        elasticII[e] = k.constants(i, kElasticII);
        stiffness[e] = k.constants(i, kFrictionStiffness);
        fs[e] = k.fs(i, end);
      }
    }
    double old[kNumEndFields][E];
    for (int f = 0; f < kNumEndFields; ++f)
      for (int e = 0; e < E; ++e) old[f][e] = s(q0 + e, f);
    bool leave[E];
    for (int e = 0; e < E; ++e)
      leave[e] = (old[kDamage][e] >= 1.0) | (opening[e] > elasticI[e]) |
                 (Kokkos::Experimental::fabs(slip[e]) > elasticII[e]);
    bool keep[E];
    for (int j = 0; j < B; ++j) general[j] = keep[2 * j] = keep[2 * j + 1] = leave[2 * j] | leave[2 * j + 1];

    // The law (CohesiveLaw.hpp: cohesiveTraction with D_I = D_II = 0, contactPressure, frictionTraction,
    // frictionHeat; InterfaceForceKernel: work, slip rate, slot forces), every end, no branches: both sides of a
    // choice are computed, divisions included, so the compiler may turn the choice into a vector select.
    double next[kNumEndFields][E], heat[E], force[4][E];
    for (int e = 0; e < E; ++e) {
      const double w = 0.5 * h[e];
      const double damage = old[kDamage][e], magnitude = slip[e] < 0.0 ? -slip[e] : slip[e];
      const double remaining = 1.0 - damage;
      const double xI = opening[e] / elasticI[e], xII = magnitude / elasticII[e];
      const double shapeI = xI >= 1.0 ? 1.0 : xI * (2.0 - xI), shapeII = xII >= 1.0 ? 1.0 : xII * (2.0 - xII);
      const double cohesiveNormal = opening[e] > 0.0 ? remaining * L.cohesion.tensileStrength * shapeI : 0.0;
      const double shearMagnitude = remaining * L.cohesion.cohesion * shapeII;
      const double cohesiveShear = slip[e] < 0.0 ? -shearMagnitude : shearMagnitude;
      const double overlapPressure = -opening[e] * L.cohesion.penalty / h[e];
      const double p = opening[e] < 0.0 ? overlapPressure : 0.0;
      const double pressure = p > 0.0 ? p : 0.0;
      const double path0 = old[kPath][e], stick0 = old[kStick][e];
      const double increment = slip[e] - old[kLastSlip][e];
      const double trial = stiffness[e] * (stick0 + increment);
      const double slipWeakened0 = path0 / L.criticalSlip;
      const double weakened0 = path0 < L.criticalSlip ? slipWeakened0 : 1.0;
      const double strength = (fs[e] - (fs[e] - L.dynamicFriction) * weakened0) * pressure;
      const bool sticks = (trial < 0.0 ? -trial : trial) <= strength;
      const double slidStick = (trial < 0.0 ? -strength : strength) / stiffness[e];
      const double slid = stick0 + increment - slidStick;
      const double slidPath = path0 + (slid < 0.0 ? -slid : slid);
      const double slipWeakened1 = slidPath / L.criticalSlip;
      const double weakened1 = slidPath < L.criticalSlip ? slipWeakened1 : 1.0;
      const double slidFriction =
          (fs[e] - (fs[e] - L.dynamicFriction) * weakened1) * pressure * (trial < 0.0 ? -1.0 : 1.0);
      const double friction = sticks ? trial : slidFriction;
      const double path1 = sticks ? path0 : slidPath;
      const double lastFriction = old[kLastFriction][e];
      const double before = lastFriction * friction >= 0.0 ? Kokkos::Experimental::fabs(lastFriction) : 0.0;
      const double start = before > strength ? before : strength;
      heat[e] = path1 > path0 ? w * (0.5 * (start + Kokkos::Experimental::fabs(friction)) * (path1 - path0)) : 0.0;
      const double sigma = cohesiveNormal - p;
      const double dOpening = opening[e] - old[kLastOpening][e];
      next[kDamage][e] = damage;
      next[kStick][e] = sticks ? stick0 + increment : slidStick;
      next[kPath][e] = path1 > path0 ? path1 : path0;
      next[kLastSlip][e] = slip[e];
      next[kLastOpening][e] = opening[e];
      next[kLastNormal][e] = sigma;
      next[kLastCohesiveShear][e] = cohesiveShear;
      next[kLastFriction][e] = friction;
      next[kWorkNormal][e] = old[kWorkNormal][e] + w * 0.5 * (old[kLastNormal][e] + sigma) * dOpening;
      next[kWorkCohesiveShear][e] =
          old[kWorkCohesiveShear][e] + w * 0.5 * (old[kLastCohesiveShear][e] + cohesiveShear) * increment;
      next[kWorkFriction][e] = old[kWorkFriction][e] + w * 0.5 * (lastFriction + friction) * increment;
      const double rate = increment / k.dt;
      next[kSlipRate][e] = k.dt > 0.0 ? rate : 0.0;
      // The traction resists opening and slip: it pulls A towards B and B back.
      const double shear = cohesiveShear + friction;
      force[0][e] = w * (sigma * nx[e] + shear * tx[e]);
      force[1][e] = w * (sigma * ny[e] + shear * ty[e]);
      force[2][e] = -force[0][e];
      force[3][e] = -force[1][e];
    }

    // Store: an interface left to the general path keeps its state, which that path starts from.
    for (int f = 0; f < kNumEndFields; ++f)
      for (int e = 0; e < E; ++e) s(q0 + e, f) = keep[e] ? old[f][e] : next[f][e];
    for (int e = 0; e < E; ++e) {  // the general path rewrites its own
      const int a = 4 * i0 + 2 * e;
      k.slot(a, 0) = force[0][e];
      k.slot(a, 1) = force[1][e];
      k.slot(a + 1, 0) = force[2][e];
      k.slot(a + 1, 1) = force[3][e];
    }
    // The records, written only when they change: friction heat, rupture time, the first weakening.
    for (int e = 0; e < E; ++e) {
      if (keep[e]) continue;
      const int q = q0 + e, i = i0 + e / 2;
      if (next[kPath][e] > old[kPath][e]) k.r(q, kDissipatedFriction) += heat[e];
      if (Kokkos::Experimental::fabs(next[kSlipRate][e]) > k.threshold && k.r(q, kRuptureTime) < 0.0)
        k.r(q, kRuptureTime) = k.time;
      if (old[kDamage][e] > 0.0 && k.times(i, kWeakeningTime) < 0.0) k.times(i, kWeakeningTime) = k.time;
    }
  }
};

}  // namespace fracas::interfaces
