#include "fracas/VerletUpdates.hpp"

#include "fracas/CpuClones.hpp"

#include <algorithm>
#include <cstring>

namespace fracas {
namespace {

// One node's damped update: (m I + h C) v_new = m v + h f, a = (f - C v_new) / m.
inline void dampedNode(double m, const double* c, double h, double vx, double vy, double fx, double fy, double& vxNew,
                       double& vyNew, double& axNew, double& ayNew) {
  const double cxx = c[0], cyy = c[1], cxy = c[2];
  const double a11 = m + h * cxx, a22 = m + h * cyy, a12 = h * cxy;
  const double r1 = m * vx + h * fx, r2 = m * vy + h * fy;
  const double det = a11 * a22 - a12 * a12;
  vxNew = (a22 * r1 - a12 * r2) / det;
  vyNew = (a11 * r2 - a12 * r1) / det;
  axNew = (fx - cxx * vxNew - cxy * vyNew) / m;
  ayNew = (fy - cxy * vxNew - cyy * vyNew) / m;
}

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

// The same where kicked[i] != 0; elsewhere only u += dt v.
FRACAS_CPU_CLONES void partialDrift(int begin, int end, double dt, double h, double* __restrict ux,
                                    double* __restrict uy, double* __restrict vx, double* __restrict vy,
                                    const double* __restrict ax, const double* __restrict ay,
                                    const unsigned char* __restrict kicked) {
  for (int i = begin; i < end; ++i) {
    vx[i] = kicked[i] ? vx[i] + h * ax[i] : vx[i];
    ux[i] += dt * vx[i];
    vy[i] = kicked[i] ? vy[i] + h * ay[i] : vy[i];
    uy[i] += dt * vy[i];
  }
}

FRACAS_CPU_CLONES void partialKick(int begin, int end, double h, double* __restrict vx, double* __restrict vy,
                                   const double* __restrict ax, const double* __restrict ay,
                                   const unsigned char* __restrict rate, unsigned char which) {
  for (int i = begin; i < end; ++i) {
    vx[i] = rate[i] == which ? vx[i] + h * ax[i] : vx[i];
    vy[i] = rate[i] == which ? vy[i] + h * ay[i] : vy[i];
  }
}

// The full updates (every node) read f and leave it at zero, in the same pass: the next step's sums start from it.
FRACAS_CPU_CLONES void dampedUpdate(int begin, int end, double h, double* __restrict vx, double* __restrict vy,
                                    double* __restrict ax, double* __restrict ay, double* __restrict fx,
                                    double* __restrict fy, const double* __restrict mass,
                                    const double* __restrict c) {
  for (int i = begin; i < end; ++i) {
    dampedNode(mass[i], c + 3 * i, h, vx[i], vy[i], fx[i], fy[i], vx[i], vy[i], ax[i], ay[i]);
    fx[i] = 0.0;
    fy[i] = 0.0;
  }
}

// The damped update where no node of the range has a dashpot: the formula with zeros for C (IEEE arithmetic does
// not drop a product with zero, so the bits are those of the general loop), without loading C.
FRACAS_CPU_CLONES void zeroDashpotUpdate(int begin, int end, double h, double* __restrict vx, double* __restrict vy,
                                         double* __restrict ax, double* __restrict ay, double* __restrict fx,
                                         double* __restrict fy, const double* __restrict mass) {
  constexpr double none[3] = {0.0, 0.0, 0.0};
  for (int i = begin; i < end; ++i) {
    dampedNode(mass[i], none, h, vx[i], vy[i], fx[i], fy[i], vx[i], vy[i], ax[i], ay[i]);
    fx[i] = 0.0;
    fy[i] = 0.0;
  }
}

FRACAS_CPU_CLONES void undampedUpdate(int begin, int end, double h, double* __restrict vx, double* __restrict vy,
                                      double* __restrict ax, double* __restrict ay, double* __restrict fx,
                                      double* __restrict fy, const double* __restrict mass) {
  for (int i = begin; i < end; ++i) {
    ax[i] = fx[i] / mass[i];
    vx[i] += h * ax[i];
    ay[i] = fy[i] / mass[i];
    vy[i] += h * ay[i];
    fx[i] = 0.0;
    fy[i] = 0.0;
  }
}

// The two updates for the nodes with rate[i] == which only (multi-rate stepping); the others keep v and a.
FRACAS_CPU_CLONES void partialDampedUpdate(int begin, int end, double h, double* __restrict vx, double* __restrict vy,
                                           double* __restrict ax, double* __restrict ay, const double* __restrict fx,
                                           const double* __restrict fy, const double* __restrict mass,
                                           const double* __restrict c, const unsigned char* __restrict rate,
                                           unsigned char which) {
  for (int i = begin; i < end; ++i) {
    double vxNew, vyNew, axNew, ayNew;
    dampedNode(mass[i], c + 3 * i, h, vx[i], vy[i], fx[i], fy[i], vxNew, vyNew, axNew, ayNew);
    const bool mine = rate[i] == which;
    vx[i] = mine ? vxNew : vx[i];
    vy[i] = mine ? vyNew : vy[i];
    ax[i] = mine ? axNew : ax[i];
    ay[i] = mine ? ayNew : ay[i];
  }
}

FRACAS_CPU_CLONES void partialUndampedUpdate(int begin, int end, double h, double* __restrict vx,
                                             double* __restrict vy, double* __restrict ax, double* __restrict ay,
                                             const double* __restrict fx, const double* __restrict fy,
                                             const double* __restrict mass, const unsigned char* __restrict rate,
                                             unsigned char which) {
  for (int i = begin; i < end; ++i) {
    const bool mine = rate[i] == which;
    const double axNew = fx[i] / mass[i], ayNew = fy[i] / mass[i];
    ax[i] = mine ? axNew : ax[i];
    vx[i] = mine ? vx[i] + h * axNew : vx[i];
    ay[i] = mine ? ayNew : ay[i];
    vy[i] = mine ? vy[i] + h * ayNew : vy[i];
  }
}

}  // namespace

void Drift::operator()(int begin, int end) const {
  if (kicked)
    partialDrift(begin, end, dt, h, ux, uy, vx, vy, ax, ay, kicked);
  else
    drift(begin, end, dt, h, ux, uy, vx, vy, ax, ay);
}

void ClearForces::operator()(int begin, int end) const {
  std::memset(fx + begin, 0, sizeof(double) * (end - begin));
  std::memset(fy + begin, 0, sizeof(double) * (end - begin));
}

void Kick::operator()(int begin, int end) const { partialKick(begin, end, h, vx, vy, ax, ay, rate, which); }

// The listed nodes of the range first, from v and f as they are, into a buffer; then every node with zero
// dashpots (which leaves f at zero); then the listed nodes' results over those. A range with more listed nodes
// than the buffer holds takes the general loop.
void VelocityUpdate::sparselyDampedUpdate(int begin, int end) const {
  constexpr int kBuffer = 64;
  const int* first = std::lower_bound(dampedNodes, dampedNodes + numDamped, begin);
  const int* last = std::lower_bound(first, dampedNodes + numDamped, end);
  const int listed = static_cast<int>(last - first);
  if (listed > kBuffer) {
    dampedUpdate(begin, end, h, vx, vy, ax, ay, fx, fy, mass, dashpots);
    return;
  }
  double result[kBuffer][4];
  for (int j = 0; j < listed; ++j) {
    const int i = first[j];
    dampedNode(mass[i], dashpots + 3 * i, h, vx[i], vy[i], fx[i], fy[i], result[j][0], result[j][1], result[j][2],
               result[j][3]);
  }
  zeroDashpotUpdate(begin, end, h, vx, vy, ax, ay, fx, fy, mass);
  for (int j = 0; j < listed; ++j) {
    const int i = first[j];
    vx[i] = result[j][0];
    vy[i] = result[j][1];
    ax[i] = result[j][2];
    ay[i] = result[j][3];
  }
}

void VelocityUpdate::operator()(int begin, int end) const {
  if (rate && dashpots)
    partialDampedUpdate(begin, end, h, vx, vy, ax, ay, fx, fy, mass, dashpots, rate, which);
  else if (rate)
    partialUndampedUpdate(begin, end, h, vx, vy, ax, ay, fx, fy, mass, rate, which);
  else if (dashpots && dampedNodes)
    sparselyDampedUpdate(begin, end);
  else if (dashpots)
    dampedUpdate(begin, end, h, vx, vy, ax, ay, fx, fy, mass, dashpots);
  else
    undampedUpdate(begin, end, h, vx, vy, ax, ay, fx, fy, mass);
}

}  // namespace fracas
