#pragma once
// The second half of the velocity-Verlet step over a range of owned nodes, for ExplicitIntegrator: with nodal
// dashpots C, (m I + h C) v_new = m v + h f and a = (f - C v_new) / m (h = dt / 2); without, a = f / m and
// v += h a. Written over raw columns so that the compiler vectorises it (four nodes per AVX2 instruction, through
// CpuClones.hpp); the expressions are those of the scalar loop it replaced, so the results are the same to the bit.
#include "fracas/Module.hpp"

namespace fracas {

struct VelocityUpdate {
  double *vx, *vy, *ax, *ay;
  const double *fx, *fy, *mass;
  const double* dashpots;  // (cxx, cyy, cxy) per node; null: none
  double h;

  VelocityUpdate(NodalView v, NodalView a, ConstNodalView f, Kokkos::View<const double*, MemSpace> m,
                 Kokkos::View<const double* [3], MemSpace> c, bool damped, double halfStep)
      : vx(v.data()), vy(v.data() + v.stride(1)), ax(a.data()), ay(a.data() + a.stride(1)), fx(f.data()),
        fy(f.data() + f.stride(1)), mass(m.data()), dashpots(damped ? c.data() : nullptr), h(halfStep) {}

  // Nodes begin to end - 1.
  void operator()(int begin, int end) const;
};

}  // namespace fracas
