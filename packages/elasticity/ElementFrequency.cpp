#include "fracas/elasticity/ElementFrequency.hpp"

#include <algorithm>
#include <cmath>

namespace fracas::elasticity {

double largestSymmetricEigenvalue(double* a, int n) {
  for (int sweep = 0; sweep < 50; ++sweep) {
    double off = 0.0, diag = 0.0;
    for (int p = 0; p < n; ++p)
      for (int q = 0; q < n; ++q) (p == q ? diag : off) += a[p * n + q] * a[p * n + q];
    if (off <= 1e-30 * diag) break;
    for (int p = 0; p < n - 1; ++p)
      for (int q = p + 1; q < n; ++q) {
        const double apq = a[p * n + q];
        if (apq == 0.0) continue;
        const double theta = (a[q * n + q] - a[p * n + p]) / (2.0 * apq);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < n; ++k) {  // columns p, q
          const double akp = a[k * n + p], akq = a[k * n + q];
          a[k * n + p] = c * akp - s * akq;
          a[k * n + q] = s * akp + c * akq;
        }
        for (int k = 0; k < n; ++k) {  // rows p, q
          const double apk = a[p * n + k], aqk = a[q * n + k];
          a[p * n + k] = c * apk - s * aqk;
          a[q * n + k] = s * apk + c * aqk;
        }
      }
  }
  double largest = a[0];
  for (int i = 1; i < n; ++i) largest = std::max(largest, a[i * n + i]);
  return largest;
}

double maxElementOmegaSquared(const double (&g)[3][2], double area, double lambda, double mu, double density) {
  // B maps the 6 nodal displacements to (eps_xx, eps_yy, gamma_xy).
  double B[3][6] = {};
  for (int a = 0; a < 3; ++a) {
    B[0][2 * a] = g[a][0];
    B[1][2 * a + 1] = g[a][1];
    B[2][2 * a] = g[a][1];
    B[2][2 * a + 1] = g[a][0];
  }
  const double D[3][3] = {{lambda + 2 * mu, lambda, 0}, {lambda, lambda + 2 * mu, 0}, {0, 0, mu}};
  double K[36];
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      double k = 0.0;
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) k += B[p][i] * D[p][q] * B[q][j];
      K[i * 6 + j] = area * k;
    }
  const double nodalMass = density * area / 3.0;
  return largestSymmetricEigenvalue(K, 6) / nodalMass;
}

}  // namespace fracas::elasticity
