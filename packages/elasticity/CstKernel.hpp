#pragma once
// Constant-strain-triangle forces, written once for every Kokkos execution space.
//
// Total Lagrangian, St Venant-Kirchhoff: F = I + grad u, E = (F^T F - I) / 2, S = S0 + lambda tr(E) I + 2 mu E
// (+ beta times the same of dE/dt for stiffness-proportional damping), P = F S, f_a = -A P grad N_a. A rigid
// rotation gives E = 0 exactly, so it makes no stress; for small strains this is linear elasticity. S0 is the
// initial stress, the reference state. Each element writes its three corner forces to its own slots, and the nodes
// gather them in a fixed order (no atomics); a corner whose node no other element touches adds into that node
// directly (DirectCorners.hpp), the same to the bit. So results do not depend on the backend or the thread count.
#include <Kokkos_Core.hpp>

namespace fracas::elasticity {

struct ElasticConstants {
  double lambda, mu;
  double s0xx, s0yy, s0xy;  // initial (2nd Piola-Kirchhoff = Cauchy at rest) stress
  double stiffnessDamping;  // beta [s]
};

// Shape-function gradients per element, corner and direction; column-major, so that each component of consecutive
// elements is one run (CstBlockKernel.hpp loads them as vectors).
template <class MemSpace>
using GradientView = Kokkos::View<double* [3][2], Kokkos::LayoutLeft, MemSpace>;

// Shape-function gradients and area of each element in the reference configuration.
template <class MemSpace>
struct ElementGeometry {
  GradientView<MemSpace> gradN;
  Kokkos::View<double*, MemSpace> area;
};

// Green-Lagrange strain and deformation gradient of one element.
struct ElementStrain {
  double F[2][2];
  double E[3];  // xx, yy, xy (tensor component, not engineering)
};

// Node ids and shape-function gradients of element e.
template <class Nodes, class Gradients>
KOKKOS_INLINE_FUNCTION void loadElement(int e, const Nodes& nodes, const Gradients& gradN, int (&n)[3],
                                        double (&g)[3][2]) {
  for (int a = 0; a < 3; ++a) {
    n[a] = nodes(e, a);
    g[a][0] = gradN(e, a, 0);
    g[a][1] = gradN(e, a, 1);
  }
}

// G = (I if `identity`) + sum_a w_a (x) grad N_a of corner values w[a][i], summed over the corners in order: F from
// the displacements, dF/dt from the velocities.
KOKKOS_INLINE_FUNCTION void cornerGradient(const double (&w)[3][2], const double (&g)[3][2], bool identity,
                                           double (&G)[2][2]) {
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) {
      double f = (identity && i == j) ? 1.0 : 0.0;
      for (int a = 0; a < 3; ++a) f += w[a][i] * g[a][j];
      G[i][j] = f;
    }
}
// The values of a nodal field at the corners n.
template <class NodalView>
KOKKOS_INLINE_FUNCTION void cornerValues(const int (&n)[3], const NodalView& field, double (&w)[3][2]) {
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < 2; ++i) w[a][i] = field(n[a], i);
}
// E = (F^T F - I) / 2.
KOKKOS_INLINE_FUNCTION void greenLagrange(const double (&F)[2][2], double (&E)[3]) {
  E[0] = 0.5 * (F[0][0] * F[0][0] + F[1][0] * F[1][0] - 1.0);
  E[1] = 0.5 * (F[0][1] * F[0][1] + F[1][1] * F[1][1] - 1.0);
  E[2] = 0.5 * (F[0][0] * F[0][1] + F[1][0] * F[1][1]);
}
template <class NodalView>
KOKKOS_INLINE_FUNCTION ElementStrain elementStrain(const double (&g)[3][2], const int (&n)[3], const NodalView& u) {
  ElementStrain s;
  double w[3][2];
  cornerValues(n, u, w);
  cornerGradient(w, g, true, s.F);
  greenLagrange(s.F, s.E);
  return s;
}

KOKKOS_INLINE_FUNCTION void hookeStress(const ElasticConstants& c, const double (&E)[3], double (&S)[3]) {
  const double trace = E[0] + E[1];
  S[0] = c.lambda * trace + 2.0 * c.mu * E[0];
  S[1] = c.lambda * trace + 2.0 * c.mu * E[1];
  S[2] = 2.0 * c.mu * E[2];
}

// S = S0 + lambda tr(E) I + 2 mu E: the elastic 2nd Piola-Kirchhoff stress on top of the reference state.
KOKKOS_INLINE_FUNCTION void referenceStateStress(const ElasticConstants& c, const double (&E)[3], double (&S)[3]) {
  hookeStress(c, E, S);
  S[0] += c.s0xx;
  S[1] += c.s0yy;
  S[2] += c.s0xy;
}

// P = F S (S symmetric, stored xx, yy, xy).
KOKKOS_INLINE_FUNCTION void firstPiola(const double (&F)[2][2], const double (&S)[3], double (&P)[2][2]) {
  P[0][0] = F[0][0] * S[0] + F[0][1] * S[2];
  P[0][1] = F[0][0] * S[2] + F[0][1] * S[1];
  P[1][0] = F[1][0] * S[0] + F[1][1] * S[2];
  P[1][1] = F[1][0] * S[2] + F[1][1] * S[1];
}

// Stiffness damping: S += beta (lambda tr(Edot) I + 2 mu Edot), Edot = sym(F^T dF/dt); returns the viscous power
// of the element (area A) [W/m].
KOKKOS_INLINE_FUNCTION double addViscousStress(const ElasticConstants& c, const double (&F)[2][2],
                                               const double (&Fdot)[2][2], double beta, double A, double (&S)[3]) {
  const double Edot[3] = {F[0][0] * Fdot[0][0] + F[1][0] * Fdot[1][0], F[0][1] * Fdot[0][1] + F[1][1] * Fdot[1][1],
                          0.5 * (F[0][0] * Fdot[0][1] + F[1][0] * Fdot[1][1] + Fdot[0][0] * F[0][1] +
                                 Fdot[1][0] * F[1][1])};
  double Sv[3];
  hookeStress(c, Edot, Sv);
  for (int k = 0; k < 3; ++k) S[k] += beta * Sv[k];
  return A * beta * (Sv[0] * Edot[0] + Sv[1] * Edot[1] + 2.0 * Sv[2] * Edot[2]);
}
// f_a = -A P grad N_a, P = F S.
KOKKOS_INLINE_FUNCTION void elementCornerForces(const double (&F)[2][2], const double (&S)[3], const double (&g)[3][2],
                                                double A, double (&f)[3][2]) {
  double P[2][2];
  firstPiola(F, S, P);
  for (int a = 0; a < 3; ++a) {
    f[a][0] = -A * (P[0][0] * g[a][0] + P[0][1] * g[a][1]);
    f[a][1] = -A * (P[1][0] * g[a][0] + P[1][1] * g[a][1]);
  }
}

template <class ExecSpace, class MemSpace, class ConstNodalView>
struct CstForceKernel {
  using Slots = Kokkos::View<double* [2], MemSpace>;
  Kokkos::View<const int* [3], MemSpace> elementNodes;
  Kokkos::View<const double* [3][2], Kokkos::LayoutLeft, MemSpace> gradN;
  Kokkos::View<const double*, MemSpace> area;
  ConstNodalView u, v;  // v used only with stiffness damping
  ElasticConstants constants;
  Slots cornerForces;   // slot 3 e + corner
  Kokkos::View<double*, MemSpace> viscousPower;  // per element, written with stiffness damping only
  // Per element beta [s] where the damping acts only in a layer (Elasticity->Stiffness damping half width);
  // empty: constants.stiffnessDamping in every element.
  Kokkos::View<const double*, MemSpace> elementDamping = {};
  // Per corner 3 e + a: the owned node whose force the corner adds into directly (its node has no other
  // corner, DirectCorners.hpp), or -1 for its slot; empty: every corner to its slot.
  Kokkos::View<const int*, MemSpace> cornerTarget = {};
  Kokkos::View<double**, Kokkos::LayoutLeft, MemSpace> force = {};  // owned nodal forces, with cornerTarget
  // Per block of the blocked kernel (CstBlockKernel.hpp): n0 where element j of the block has the nodes
  // n0 + 3 j + a (a damage zone's elements, their nodes numbered by first use), else -1; the same for the
  // corners' direct targets. Empty: no block is taken as consecutive.
  Kokkos::View<const int*, MemSpace> blockFirstNode = {}, blockFirstTarget = {};
  // Where set (one rank, single rate): each damped element also adds dissipationStep times its viscous power to
  // dissipation(e), the sum the module would otherwise make in a pass of its own after the step.
  Kokkos::View<double*, MemSpace> dissipation = {};
  double dissipationStep = 0.0;

  KOKKOS_INLINE_FUNCTION void storeCorner(const int e, const int a, const double fx, const double fy) const {
    const int node = cornerTarget.extent(0) ? cornerTarget(3 * e + a) : -1;
    if (node >= 0) {
      force(node, 0) += fx;
      force(node, 1) += fy;
    } else {
      cornerForces(3 * e + a, 0) = fx;
      cornerForces(3 * e + a, 1) = fy;
    }
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int e) const {
    double g[3][2];
    int n[3];
    loadElement(e, elementNodes, gradN, n, g);
    const ElementStrain s = elementStrain(g, n, u);
    double S[3];
    referenceStateStress(constants, s.E, S);
    const double beta = elementDamping.extent(0) ? elementDamping(e) : constants.stiffnessDamping;
    if (beta > 0.0) {
      double w[3][2], Fdot[2][2];
      cornerValues(n, v, w);
      cornerGradient(w, g, false, Fdot);
      const double power = addViscousStress(constants, s.F, Fdot, beta, area(e), S);
      viscousPower(e) = power;
      if (dissipation.extent(0)) dissipation(e) += dissipationStep * power;
    }
    double f[3][2];
    elementCornerForces(s.F, S, g, area(e), f);
    for (int a = 0; a < 3; ++a) storeCorner(e, a, f[a][0], f[a][1]);
  }

  void run(int numElements) const {
    Kokkos::parallel_for("fracas::cst_forces", Kokkos::RangePolicy<ExecSpace>(0, numElements), *this);
  }
};

}  // namespace fracas::elasticity
