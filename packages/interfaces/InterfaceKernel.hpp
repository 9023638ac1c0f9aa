#pragma once
// The interface forces of InterfaceSet (CohesiveLaw.hpp at both ends of every edge), written once for every Kokkos
// execution space and needing nothing but Kokkos, so the portability tests build it against any Kokkos. Each
// interface writes only its own slots (4 i + 2 k + side) and its own state rows: no races, no atomics.
#include "fracas/interfaces/CohesiveLaw.hpp"

#include <Kokkos_Core.hpp>

namespace fracas::interfaces {

// What many interfaces share.
struct InterfaceLaw {
  bool cohesive = true;           // false: friction and contact only (a fault)
  CohesiveParameters cohesion{};  // cohesion.penalty is p^c, also the contact penalty when not cohesive
  double dynamicFriction = 0.0, criticalSlip = 1.0;
};

// Per end state, in two arrays so that the step streams only what it reads every time. EndField: read and
// written every step (the columns of the end state array).
enum EndField : int {
  kDamage, kStick, kPath, kLastSlip, kLastOpening, kLastNormal, kLastCohesiveShear, kLastFriction, kWorkNormal,
  kWorkCohesiveShear, kWorkFriction, kSlipRate, kNumEndFields
};
// EndRecordField: written only when they change, and read only then (the columns of the end record array).
enum EndRecordField : int {
  kDamageType, kDissipatedTensile, kDissipatedShear, kDissipatedFriction, kRuptureTime, kNumEndRecordFields
};
// Both together in one row per end (output, checkpoints): the state's columns, then the record's.
constexpr int kEndRowWidth = kNumEndFields + kNumEndRecordFields;
constexpr int endRowColumn(EndRecordField f) { return kNumEndFields + f; }
// The end state, column-major: each field of consecutive ends is one run in memory (InterfaceBlockKernel.hpp).
template <class MemSpace>
using EndStateView = Kokkos::View<double**, Kokkos::LayoutLeft, MemSpace>;
// Per interface state: first time an end weakened (D > 0), first time both ends were broken (D = 1).
enum InterfaceField : int { kWeakeningTime, kBreakTime, kNumInterfaceFields };

// What the law of an interface needs that depends only on its size: computed once at set-up, by the same
// expressions the law would evaluate every step (so the results are the same to the bit).
enum InterfaceConstant : int {
  kElasticI, kSofteningI, kElasticII, kSofteningII, kFrictionStiffness, kNumInterfaceConstants
};
// Column-major, so that each constant of consecutive interfaces is one run (InterfaceBlockKernel.hpp).
template <class MemSpace>
using InterfaceConstantsView = Kokkos::View<double* [kNumInterfaceConstants], Kokkos::LayoutLeft, MemSpace>;
KOKKOS_INLINE_FUNCTION void interfaceConstants(const InterfaceLaw& L, double h, double pf,
                                               double c[kNumInterfaceConstants]) {
  const CohesiveMode I = tensileMode(L.cohesion, h), II = shearMode(L.cohesion, h);
  c[kElasticI] = I.elastic;
  c[kSofteningI] = I.softening;
  c[kElasticII] = II.elastic;
  c[kSofteningII] = II.softening;
  c[kFrictionStiffness] = pf / h;
}

// The interfaces' view of the deformed mesh.
template <class MemSpace, class DisplacementView>
struct Geometry {
  Kokkos::View<const double* [2], MemSpace> X;
  DisplacementView u;  // overlap displacement
  Kokkos::View<int* [4], MemSpace> nodes;
  Kokkos::View<double*, MemSpace> offsetN, offsetT;

  // Unit normal (outward of A) and tangent of the current mid-line of the two sides.
  KOKKOS_INLINE_FUNCTION void frame(int i, double n[2], double t[2]) const {
    double d[2];
    for (int c = 0; c < 2; ++c)
      d[c] = X(nodes(i, 1), c) - X(nodes(i, 0), c) +
             0.5 * (u(nodes(i, 1), c) + u(nodes(i, 3), c) - u(nodes(i, 0), c) - u(nodes(i, 2), c));
    const double len = Kokkos::Experimental::sqrt(d[0] * d[0] + d[1] * d[1]);
    t[0] = d[0] / len;
    t[1] = d[1] / len;
    n[0] = t[1];
    n[1] = -t[0];
  }
  // Opening and slip of end k, offsets included.
  KOKKOS_INLINE_FUNCTION void relative(int i, int k, const double n[2], const double t[2], double& opening,
                                       double& slip) const {
    const int a = nodes(i, k), b = nodes(i, 2 + k);
    const double dx = u(b, 0) - u(a, 0), dy = u(b, 1) - u(a, 1);
    opening = dx * n[0] + dy * n[1] + offsetN(i);
    slip = dx * t[0] + dy * t[1] + offsetT(i);
  }
  // Distance between the two nodes of end k (they start at one point).
  KOKKOS_INLINE_FUNCTION double distance(int i, int k) const {
    const int a = nodes(i, k), b = nodes(i, 2 + k);
    const double dx = u(b, 0) - u(a, 0), dy = u(b, 1) - u(a, 1);
    return Kokkos::Experimental::sqrt(dx * dx + dy * dy);
  }
  // Whether the nodes of end k moved apart beyond its hand-over radius (> 0 only when the contact search covers
  // the set); an end without cohesion that is handed over is no longer a pair: the search carries its contact.
  // Callers ask only for ends without cohesion, so the radius is read only for those.
  KOKKOS_INLINE_FUNCTION bool handedOver(int i, int k, double radius) const {
    return radius > 0.0 && distance(i, k) > radius;
  }
};

// One evaluation of an interface, in any state: tractions at both ends into the slots, the state (damage,
// friction, work, dissipation, rupture and break times) advanced. Work is the trapezoidal rule of each end's
// tractions; dissipation is the law's own (cohesion psi0 dD, friction mu p d path), so quadrature errors stay out
// of it.
template <class MemSpace, class DisplacementView>
struct InterfaceForceKernel {
  Geometry<MemSpace, DisplacementView> geo;
  Kokkos::View<int*, MemSpace> law;               // per interface: index into table
  Kokkos::View<InterfaceLaw*, MemSpace> table;
  Kokkos::View<double*, MemSpace> length, pf;      // h [m], p^f [Pa]
  InterfaceConstantsView<MemSpace> constants;      // interfaceConstants of each
  Kokkos::View<double* [2], MemSpace> fs, handover;  // per end: f_s, hand-over radius [m] (0: never)
  EndStateView<MemSpace> s;                        // (2 i + k, EndField)
  Kokkos::View<double**, MemSpace> r;              // (2 i + k, EndRecordField)
  Kokkos::View<double**, MemSpace> times;          // (i, InterfaceField)
  Kokkos::View<double* [2], MemSpace> slot;        // 4 i + 2 k + side (0: A, 1: B)
  double time, dt, threshold;  // time of this evaluation, step, slip rate that marks rupture

  KOKKOS_INLINE_FUNCTION void operator()(const int i) const {
    double nrm[2], tan[2];
    geo.frame(i, nrm, tan);
    const InterfaceLaw L = table(law(i));
    const double h = length(i), w = 0.5 * h;
    const CohesiveMode I{L.cohesion.tensileStrength, constants(i, kElasticI), constants(i, kSofteningI)};
    const CohesiveMode II{L.cohesion.cohesion, constants(i, kElasticII), constants(i, kSofteningII)};
    bool broken = true;
    for (int k = 0; k < 2; ++k) {
      const int q = 2 * i + k;
      double opening, slip;
      geo.relative(i, k, nrm, tan, opening, slip);
      CohesiveState cs{s(q, kDamage), 0.0};  // the type is set where D grows, and only then stored
      const bool cohesionless = !L.cohesive || cs.damage >= 1.0;
      const bool released = cohesionless && geo.handedOver(i, k, handover(i, k));
      CohesiveTraction c{0.0, 0.0};
      if (L.cohesive && !released) {
        const double before = cs.damage;
        c = cohesiveTraction(I, II, opening, slip, cs);
        // The law's own dissipation, psi0 dD: what breaking costs, whatever the quadrature of the work.
        if (cs.damage > before) {
          const CohesiveEnergy d =
              cohesiveDissipation(I, II, s(q, kLastOpening), s(q, kLastSlip), opening, slip, before, cs.damage);
          r(q, kDissipatedTensile) += w * d.normal;
          r(q, kDissipatedShear) += w * d.shear;
          s(q, kDamage) = cs.damage;
          r(q, kDamageType) = cs.damageType;
        }
      }
      const double p = released ? 0.0 : contactPressure(L.cohesion.penalty, h, opening);
      const FrictionParameters fp{fs(i, k), L.dynamicFriction, L.criticalSlip, pf(i)};
      const double previousSlip = s(q, kLastSlip), path0 = s(q, kPath);
      FrictionState fst{released ? 0.0 : s(q, kStick), path0, previousSlip};
      double strength = 0.0;
      const double friction =
          released ? 0.0 : frictionTraction(fp, constants(i, kFrictionStiffness), slip, p, fst, strength);
      if (fst.path > path0) {
        r(q, kDissipatedFriction) += w * frictionHeat(strength, path0, fst.path, s(q, kLastFriction), friction);
        s(q, kPath) = fst.path;
      }
      const double sigma = c.normal - p;
      const double dSlip = slip - previousSlip, dOpening = opening - s(q, kLastOpening);
      s(q, kWorkNormal) += w * 0.5 * (s(q, kLastNormal) + sigma) * dOpening;
      s(q, kWorkCohesiveShear) += w * 0.5 * (s(q, kLastCohesiveShear) + c.shear) * dSlip;
      s(q, kWorkFriction) += w * 0.5 * (s(q, kLastFriction) + friction) * dSlip;
      const double rate = dt > 0.0 ? dSlip / dt : 0.0;
      s(q, kSlipRate) = rate;
      if (Kokkos::Experimental::fabs(rate) > threshold && r(q, kRuptureTime) < 0.0) r(q, kRuptureTime) = time;
      s(q, kStick) = fst.stick;
      s(q, kLastSlip) = slip;
      s(q, kLastOpening) = opening;
      s(q, kLastNormal) = sigma;
      s(q, kLastCohesiveShear) = c.shear;
      s(q, kLastFriction) = friction;
      if (cs.damage > 0.0 && times(i, kWeakeningTime) < 0.0) times(i, kWeakeningTime) = time;
      broken = broken && cs.damage >= 1.0;
      // The traction resists opening and slip: it pulls A towards B and B back.
      const double shear = c.shear + friction;
      for (int d = 0; d < 2; ++d) {
        const double f = w * (sigma * nrm[d] + shear * tan[d]);
        slot(4 * i + 2 * k, d) = f;
        slot(4 * i + 2 * k + 1, d) = -f;
      }
    }
    if (broken && times(i, kBreakTime) < 0.0) times(i, kBreakTime) = time;
  }

  // Every interface through this general path (InterfaceBlockKernel.hpp runs the same law faster).
  template <class ExecSpace>
  void runEach(int numInterfaces) const {
    Kokkos::parallel_for("fracas::interface_forces_each", Kokkos::RangePolicy<ExecSpace>(0, numInterfaces), *this);
  }
};

}  // namespace fracas::interfaces
