#include "fracas/VerletUpdates.hpp"

#include "fracas/CpuClones.hpp"

namespace fracas {
namespace {

// Plain restrict-qualified arrays: the form the vectoriser takes (it gives up on the same loops over members).
FRACAS_CPU_CLONES void drift(int begin, int end, double dt, double h, double* __restrict ux, double* __restrict uy,
                             double* __restrict vx, double* __restrict vy, const double* __restrict ax,
                             const double* __restrict ay) {
  for (int i = begin; i < end; ++i) {
    vx[i] += h * ax[i];
    ux[i] += dt * vx[i];
    vy[i] += h * ay[i];
    uy[i] += dt * vy[i];
  }
}

FRACAS_CPU_CLONES void dampedUpdate(int begin, int end, double h, double* __restrict vx, double* __restrict vy,
                                    double* __restrict ax, double* __restrict ay, const double* __restrict fx,
                                    const double* __restrict fy, const double* __restrict mass,
                                    const double* __restrict c) {
  for (int i = begin; i < end; ++i) {
    const double m = mass[i], cxx = c[3 * i], cyy = c[3 * i + 1], cxy = c[3 * i + 2];
    const double a11 = m + h * cxx, a22 = m + h * cyy, a12 = h * cxy;
    const double r1 = m * vx[i] + h * fx[i], r2 = m * vy[i] + h * fy[i];
    const double det = a11 * a22 - a12 * a12;
    const double vxNew = (a22 * r1 - a12 * r2) / det, vyNew = (a11 * r2 - a12 * r1) / det;
    vx[i] = vxNew;
    vy[i] = vyNew;
    ax[i] = (fx[i] - cxx * vxNew - cxy * vyNew) / m;
    ay[i] = (fy[i] - cxy * vxNew - cyy * vyNew) / m;
  }
}

FRACAS_CPU_CLONES void undampedUpdate(int begin, int end, double h, double* __restrict vx, double* __restrict vy,
                                      double* __restrict ax, double* __restrict ay, const double* __restrict fx,
                                      const double* __restrict fy, const double* __restrict mass) {
  for (int i = begin; i < end; ++i) {
    ax[i] = fx[i] / mass[i];
    vx[i] += h * ax[i];
    ay[i] = fy[i] / mass[i];
    vy[i] += h * ay[i];
  }
}

}  // namespace

void Drift::operator()(int begin, int end) const { drift(begin, end, dt, h, ux, uy, vx, vy, ax, ay); }

void VelocityUpdate::operator()(int begin, int end) const {
  if (dashpots)
    dampedUpdate(begin, end, h, vx, vy, ax, ay, fx, fy, mass, dashpots);
  else
    undampedUpdate(begin, end, h, vx, vy, ax, ay, fx, fy, mass);
}

}  // namespace fracas
