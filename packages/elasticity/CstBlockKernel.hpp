#pragma once
// The element forces of CstKernel.hpp in blocks of sixteen elements, for the common case of stiffness damping in
// every element of the block: gather into per-element arrays, CstKernel.hpp's law on the arrays (vectorised:
// AVX-512, AVX2 or the baseline, CpuClones.hpp), store. A block with an undamped element and the last partial
// block go through CstForceKernel one element at a time. Both evaluate the same expressions in the same order, so
// the results are the same to the bit (tests/physics/test_cst_block.cpp).
#include "fracas/CpuClones.hpp"
#include "fracas/elasticity/CstKernel.hpp"

#include <type_traits>

namespace fracas::elasticity {

constexpr int kBlockElements = 16;

template <class ExecSpace, class MemSpace, class ConstNodalView>
struct BlockedCstForces {
  static constexpr int N = kBlockElements;
  static_assert(std::is_same_v<typename ConstNodalView::array_layout, Kokkos::LayoutLeft>,
                "consecutive blocks read the nodal columns as runs");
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

  // Only the blocks listed (multi-rate stepping: those holding an element of one rate).
  static void runBlocks(const CstForceKernel<ExecSpace, MemSpace, ConstNodalView>& kernel, int numElements,
                        const Kokkos::View<const int*, MemSpace>& blocks) {
    const BlockedCstForces forces{kernel, numElements};
    Kokkos::parallel_for(
        "fracas::cst_forces_listed", Kokkos::RangePolicy<ExecSpace>(0, blocks.extent(0)),
        KOKKOS_LAMBDA(const int i) { forces(blocks(i)); });
  }

 private:
  FRACAS_CPU_CLONES void dampedBlock(const int e0) const {
    // Per-element values with the element index last, so that each is one run over the block.
    double g[3][2][N], u[3][2][N], v[3][2][N], area[N], beta[N];
    const int block = e0 / N;
    const int n0 = k.blockFirstNode.extent(0) ? k.blockFirstNode(block) : -1;
    if (n0 >= 0) {  // the block's nodes are consecutive: runs of the nodal columns (vectorised)
      const double *ux = &k.u(0, 0), *uy = &k.u(0, 1), *vx = &k.v(0, 0), *vy = &k.v(0, 1);
      for (int j = 0; j < N; ++j)
        for (int a = 0; a < 3; ++a) {
          u[a][0][j] = ux[n0 + 3 * j + a];
          u[a][1][j] = uy[n0 + 3 * j + a];
          v[a][0][j] = vx[n0 + 3 * j + a];
          v[a][1][j] = vy[n0 + 3 * j + a];
        }
    } else {
      loadCornerValues(e0, u, v);
    }
    for (int j = 0; j < N; ++j) {  // runs of the element columns (vectorised)
      const int e = e0 + j;
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 2; ++c) g[a][c][j] = k.gradN(e, a, c);
      area[j] = k.area(e);
      beta[j] = damping(e);
    }
    // CstForceKernel's damped law on every element of the block (CstKernel.hpp's functions, inlined).
    double force[3][2][N], power[N];
    for (int j = 0; j < N; ++j) {
      double gj[3][2], uj[3][2], vj[3][2], F[2][2], Fdot[2][2], E[3], S[3], f[3][2];
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 2; ++c) {
          gj[a][c] = g[a][c][j];
          uj[a][c] = u[a][c][j];
          vj[a][c] = v[a][c][j];
        }
      cornerGradient(uj, gj, true, F);
      cornerGradient(vj, gj, false, Fdot);
      greenLagrange(F, E);
      referenceStateStress(k.constants, E, S);
      power[j] = addViscousStress(k.constants, F, Fdot, beta[j], area[j], S);
      elementCornerForces(F, S, gj, area[j], f);
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 2; ++c) force[a][c][j] = f[a][c];
    }
    for (int j = 0; j < N; ++j) k.viscousPower(e0 + j) = power[j];
    if (k.dissipation.extent(0))
      for (int j = 0; j < N; ++j) k.dissipation(e0 + j) += k.dissipationStep * power[j];
    const int t0 = k.blockFirstTarget.extent(0) ? k.blockFirstTarget(block) : -1;
    if (t0 >= 0) {  // every corner adds into its own node, and those are consecutive
      double *fx = &k.force(0, 0), *fy = &k.force(0, 1);
      for (int j = 0; j < N; ++j)
        for (int a = 0; a < 3; ++a) {
          fx[t0 + 3 * j + a] += force[a][0][j];
          fy[t0 + 3 * j + a] += force[a][1][j];
        }
      return;
    }
    for (int j = 0; j < N; ++j)
      for (int a = 0; a < 3; ++a) k.storeCorner(e0 + j, a, force[a][0][j], force[a][1][j]);
  }

  // The corner displacements and velocities of the block's elements through the node lists.
  KOKKOS_INLINE_FUNCTION void loadCornerValues(const int e0, double (&u)[3][2][N], double (&v)[3][2][N]) const {
    for (int j = 0; j < N; ++j) {
      const int e = e0 + j;
      int n[3];
      double uj[3][2], vj[3][2];
      for (int a = 0; a < 3; ++a) n[a] = k.elementNodes(e, a);
      cornerValues(n, k.u, uj);
      cornerValues(n, k.v, vj);
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 2; ++c) {
          u[a][c][j] = uj[a][c];
          v[a][c][j] = vj[a][c];
        }
    }
  }
};

}  // namespace fracas::elasticity
