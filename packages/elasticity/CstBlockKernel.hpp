#pragma once
// The element forces of CstKernel.hpp in blocks of eight elements, for the common case of stiffness damping in
// every element of the block: gather into per-element arrays, the law on the arrays (vectorised: AVX2 or the
// baseline, CpuClones.hpp), store. A block with an undamped element and the last partial block go through
// CstForceKernel one element at a time. Both evaluate the same expressions in the same order, so the results are
// the same to the bit (tests/physics/test_cst_block.cpp).
#include "fracas/CpuClones.hpp"
#include "fracas/elasticity/CstKernel.hpp"

namespace fracas::elasticity {

constexpr int kBlockElements = 8;

template <class ExecSpace, class MemSpace, class ConstNodalView>
struct BlockedCstForces {
  static constexpr int N = kBlockElements;
  CstForceKernel<ExecSpace, MemSpace, ConstNodalView> k;
  int count;  // elements

  KOKKOS_INLINE_FUNCTION double damping(const int e) const {
    return k.elementDamping.extent(0) ? k.elementDamping(e) : k.constants.stiffnessDamping;
  }

  KOKKOS_INLINE_FUNCTION void operator()(const int block) const {
    const int e0 = N * block;
    bool damped = e0 + N <= count;
    for (int j = 0; j < N && damped; ++j) damped = damping(e0 + j) > 0.0;
    if (damped) {
      dampedBlock(e0);
      return;
    }
    for (int e = e0; e < e0 + N && e < count; ++e) k(e);
  }

  static void run(const CstForceKernel<ExecSpace, MemSpace, ConstNodalView>& kernel, int numElements) {
    Kokkos::parallel_for("fracas::cst_forces", Kokkos::RangePolicy<ExecSpace>(0, (numElements + N - 1) / N),
                         BlockedCstForces{kernel, numElements});
  }

 private:
  FRACAS_CPU_CLONES void dampedBlock(const int e0) const {
    double g[3][2][N], ux[3][N], uy[3][N], vx[3][N], vy[3][N], area[N], beta[N];
    for (int j = 0; j < N; ++j) {
      const int e = e0 + j;
      for (int a = 0; a < 3; ++a) {
        const int n = k.elementNodes(e, a);
        g[a][0][j] = k.gradN(e, a, 0);
        g[a][1][j] = k.gradN(e, a, 1);
        ux[a][j] = k.u(n, 0);
        uy[a][j] = k.u(n, 1);
        vx[a][j] = k.v(n, 0);
        vy[a][j] = k.v(n, 1);
      }
      area[j] = k.area(e);
      beta[j] = damping(e);
    }
    const ElasticConstants& c = k.constants;
    double force[3][2][N], power[N];
    for (int j = 0; j < N; ++j) {
      // F = I + grad u and dF/dt = grad v, summed over the corners in order (elementStrain).
      const double F00 = 1.0 + ux[0][j] * g[0][0][j] + ux[1][j] * g[1][0][j] + ux[2][j] * g[2][0][j];
      const double F01 = 0.0 + ux[0][j] * g[0][1][j] + ux[1][j] * g[1][1][j] + ux[2][j] * g[2][1][j];
      const double F10 = 0.0 + uy[0][j] * g[0][0][j] + uy[1][j] * g[1][0][j] + uy[2][j] * g[2][0][j];
      const double F11 = 1.0 + uy[0][j] * g[0][1][j] + uy[1][j] * g[1][1][j] + uy[2][j] * g[2][1][j];
      const double D00 = 0.0 + vx[0][j] * g[0][0][j] + vx[1][j] * g[1][0][j] + vx[2][j] * g[2][0][j];
      const double D01 = 0.0 + vx[0][j] * g[0][1][j] + vx[1][j] * g[1][1][j] + vx[2][j] * g[2][1][j];
      const double D10 = 0.0 + vy[0][j] * g[0][0][j] + vy[1][j] * g[1][0][j] + vy[2][j] * g[2][0][j];
      const double D11 = 0.0 + vy[0][j] * g[0][1][j] + vy[1][j] * g[1][1][j] + vy[2][j] * g[2][1][j];
      const double E[3] = {0.5 * (F00 * F00 + F10 * F10 - 1.0), 0.5 * (F01 * F01 + F11 * F11 - 1.0),
                           0.5 * (F00 * F01 + F10 * F11)};
      const double Edot[3] = {F00 * D00 + F10 * D10, F01 * D01 + F11 * D11,
                              0.5 * (F00 * D01 + F10 * D11 + D00 * F01 + D10 * F11)};
      double S[3], Sv[3];
      referenceStateStress(c, E, S);
      hookeStress(c, Edot, Sv);
      for (int m = 0; m < 3; ++m) S[m] += beta[j] * Sv[m];
      power[j] = area[j] * beta[j] * (Sv[0] * Edot[0] + Sv[1] * Edot[1] + 2.0 * Sv[2] * Edot[2]);
      const double P00 = F00 * S[0] + F01 * S[2], P01 = F00 * S[2] + F01 * S[1];
      const double P10 = F10 * S[0] + F11 * S[2], P11 = F10 * S[2] + F11 * S[1];
      for (int a = 0; a < 3; ++a) {
        force[a][0][j] = -area[j] * (P00 * g[a][0][j] + P01 * g[a][1][j]);
        force[a][1][j] = -area[j] * (P10 * g[a][0][j] + P11 * g[a][1][j]);
      }
    }
    for (int j = 0; j < N; ++j) {
      k.viscousPower(e0 + j) = power[j];
      for (int a = 0; a < 3; ++a) {
        k.cornerForces(3 * (e0 + j) + a, 0) = force[a][0][j];
        k.cornerForces(3 * (e0 + j) + a, 1) = force[a][1][j];
      }
    }
  }
};

}  // namespace fracas::elasticity
