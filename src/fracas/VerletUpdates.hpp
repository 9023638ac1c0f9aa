#pragma once
// The nodal passes of ExplicitIntegrator's velocity-Verlet step over a range of owned nodes. Written over raw
// columns so that the compiler vectorises them (four nodes per AVX2 instruction, eight per AVX-512, through
// CpuClones.hpp); the expressions are those of the scalar loops they replaced, so the results are the same to the
// bit. The partial forms of multi-rate stepping select by a per-node flag; GCC vectorises the partial drift and
// kick, not the partial velocity updates ("control flow in loop").
#include "fracas/Module.hpp"

namespace fracas {

// Multi-rate stepping passes a per-node rate (1 fast, 0 slow, ExplicitIntegrator.hpp) to the partial forms.
// The first half: v += h a, then u += dt v (h = dt / 2); with `kicked`, the kick only where kicked[i] != 0.
struct Drift {
  double *ux, *uy, *vx, *vy;
  const double *ax, *ay;
  double dt, h;
  const unsigned char* kicked;

  Drift(NodalView u, NodalView v, ConstNodalView a, double step, const unsigned char* kickedNodes = nullptr)
      : ux(u.data()), uy(u.data() + u.stride(1)), vx(v.data()), vy(v.data() + v.stride(1)), ax(a.data()),
        ay(a.data() + a.stride(1)), dt(step), h(0.5 * step), kicked(kickedNodes) {}

  // Nodes begin to end - 1.
  void operator()(int begin, int end) const;
};

// f = 0 before the forces are summed: memset on each column's range (Tpetra's fill is a slower loop on OpenMP).
struct ClearForces {
  double *fx, *fy;

  explicit ClearForces(NodalView f) : fx(f.data()), fy(f.data() + f.stride(1)) {}

  void operator()(int begin, int end) const;
};

// v += h a for the nodes with rate[i] == which.
struct Kick {
  double *vx, *vy;
  const double *ax, *ay;
  double h;
  const unsigned char* rate;
  unsigned char which;

  Kick(NodalView v, ConstNodalView a, double halfStep, const unsigned char* rates, unsigned char whichRate)
      : vx(v.data()), vy(v.data() + v.stride(1)), ax(a.data()), ay(a.data() + a.stride(1)), h(halfStep),
        rate(rates), which(whichRate) {}

  void operator()(int begin, int end) const;
};

// The second half, after the forces: with nodal dashpots C, (m I + h C) v_new = m v + h f and
// a = (f - C v_new) / m; without, a = f / m and v += h a. Without `rate`, every node, and f is left at zero (the
// next step's sums start from it, with no clearing pass of their own); with `rate`, only the nodes with
// rate[i] == which, and f as it was (multi-rate stepping clears its own). Where `dampedNodes` lists the few nodes
// that carry dashpots, the others take the damped formula with zero dashpots written in (the same operations, so
// the same bits) and do not read theirs.
struct VelocityUpdate {
  double *vx, *vy, *ax, *ay;
  double *fx, *fy;
  const double* mass;
  const double* dashpots;  // (cxx, cyy, cxy) per node; null: none
  double h;
  const unsigned char* rate;
  unsigned char which;
  // Full updates only: the nodes with dashpots, ascending (null: read every node's); a range that holds many of
  // them reads every node's too.
  const int* dampedNodes = nullptr;
  int numDamped = 0;

  VelocityUpdate(NodalView v, NodalView a, NodalView f, Kokkos::View<const double*, MemSpace> m,
                 Kokkos::View<const double* [3], MemSpace> c, bool hasDashpots, double halfStep,
                 const unsigned char* rates = nullptr, unsigned char whichRate = 0)
      : vx(v.data()), vy(v.data() + v.stride(1)), ax(a.data()), ay(a.data() + a.stride(1)), fx(f.data()),
        fy(f.data() + f.stride(1)), mass(m.data()), dashpots(hasDashpots ? c.data() : nullptr), h(halfStep),
        rate(rates), which(whichRate) {}

  // Nodes begin to end - 1.
  void operator()(int begin, int end) const;

 private:
  void sparselyDampedUpdate(int begin, int end) const;
};

}  // namespace fracas
