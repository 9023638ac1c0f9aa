#pragma once
// The force of each contact pair (a slave node inside another body's triangle, against that triangle's face
// a -> b), written once for every Kokkos execution space: a normal penalty k |gap| on the penetration and an
// elastic friction spring of the same stiffness capped by f (-sigma_n) (CohesiveLaw's frictionTraction, slip
// weakening from f_s to f_d over D_c), acting on the slave and, opposite, on a and b by their linear weights.
// A slave is in at most one pair, so each pair writes only its own slave's state: no races, no atomics.
#include "fracas/interfaces/CohesiveLaw.hpp"

#include <Kokkos_Core.hpp>

namespace fracas::contact {

struct ContactFriction {
  double staticFriction, dynamicFriction, criticalSlip;
};

template <class MemSpace>
struct ContactPairKernel {
  // Per contact node: reference position, displacement now and at the last evaluation; a slave's share of its
  // faces' length, spring per unit length and penalty; its friction state (stick, slip path) and friction work.
  Kokkos::View<const double* [2], MemSpace> reference, displacement, previous;
  Kokkos::View<const double*, MemSpace> length, stiffness, penalty;
  Kokkos::View<double*, MemSpace> stick, path, work;
  // Per pair: slave, a, b (node indices); out: the force on the slave, its position on a -> b, spring energy.
  Kokkos::View<const int* [3], MemSpace> pairs;
  Kokkos::View<double* [2], MemSpace> force;
  Kokkos::View<double*, MemSpace> xi, energy;
  ContactFriction friction;
  double weight;  // of each pass (0.5: every body's nodes are slaves once)

  KOKKOS_INLINE_FUNCTION void operator()(const int p) const {
    const int q = pairs(p, 0), a = pairs(p, 1), b = pairs(p, 2);
    double xa[2], xb[2], xq[2];
    for (int d = 0; d < 2; ++d) {
      xa[d] = reference(a, d) + displacement(a, d);
      xb[d] = reference(b, d) + displacement(b, d);
      xq[d] = reference(q, d) + displacement(q, d);
    }
    const double dx = xb[0] - xa[0], dy = xb[1] - xa[1], len = Kokkos::Experimental::sqrt(dx * dx + dy * dy);
    const double t[2] = {dx / len, dy / len}, n[2] = {t[1], -t[0]};
    const double s = ((xq[0] - xa[0]) * t[0] + (xq[1] - xa[1]) * t[1]) / len;
    const double gap = (xq[0] - xa[0]) * n[0] + (xq[1] - xa[1]) * n[1];
    const double k = stiffness(q), h = penalty(q) / k, w = weight * length(q);
    const double pressure = -gap * k;
    // Tangential increment of the slave relative to the face point since the last evaluation.
    double increment = 0.0;
    for (int d = 0; d < 2; ++d) {
      const double du = (displacement(q, d) - previous(q, d)) -
                        ((1.0 - s) * (displacement(a, d) - previous(a, d)) + s * (displacement(b, d) - previous(b, d)));
      increment += du * t[d];
    }
    const interfaces::FrictionParameters fp{friction.staticFriction, friction.dynamicFriction, friction.criticalSlip,
                                            penalty(q)};
    interfaces::FrictionState fs{stick(q), path(q), 0.0};
    const double pathBefore = path(q);
    const double f = interfaces::frictionTraction(fp, h, increment, pressure, fs);
    work(q) += w * Kokkos::Experimental::fabs(f) * (fs.path - pathBefore);
    stick(q) = fs.stick;
    path(q) = fs.path;
    for (int d = 0; d < 2; ++d) force(p, d) = w * (pressure * n[d] - f * t[d]);
    xi(p) = s;
    energy(p) = w * (0.5 * k * gap * gap + 0.5 * k * fs.stick * fs.stick);
  }
};

template <class ExecSpace, class MemSpace>
void computeContactPairs(const ContactPairKernel<MemSpace>& kernel, int numPairs) {
  Kokkos::parallel_for("fracas::contact_pairs", Kokkos::RangePolicy<ExecSpace>(0, numPairs), kernel);
}

}  // namespace fracas::contact
