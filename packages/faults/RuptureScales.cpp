#include "fracas/faults/RuptureScales.hpp"

#include <cmath>

namespace fracas::faults {

RuptureScales ruptureScales(double mu, double nu, double fs, double fd, double dc, double sigmaN, double tau0) {
  const double tauP = fs * sigmaN, tauR = fd * sigmaN;
  RuptureScales s;
  s.processZone = 9.0 * M_PI / (32.0 * (1.0 - nu)) * mu * dc / ((fs - fd) * sigmaN);
  s.nucleationLength = 2.0 * mu * dc * (tauP - tauR) / (M_PI * (tau0 - tauR) * (tau0 - tauR));
  s.sRatio = (tauP - tau0) / (tau0 - tauR);
  const double sCritical = 1.77;
  s.transitionLength = s.sRatio < sCritical ? 9.8 * std::pow(sCritical - s.sRatio, -3.0) * (1.0 + nu) / M_PI *
                                                  (tauP - tauR) / ((tau0 - tauR) * (tau0 - tauR)) * mu * dc
                                            : INFINITY;
  return s;
}

double rayleighRatio(double nu) {
  // (2 - x^2)^2 = 4 sqrt(1 - x^2) sqrt(1 - k^2 x^2), x = c_R / c_s, k = c_s / c_p; bisection on (0, 1).
  const double k2 = (1.0 - 2.0 * nu) / (2.0 * (1.0 - nu));
  auto f = [&](double x) {
    const double x2 = x * x;
    return (2.0 - x2) * (2.0 - x2) - 4.0 * std::sqrt(1.0 - x2) * std::sqrt(1.0 - k2 * x2);
  };
  double lo = 0.5, hi = 0.9999;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace fracas::faults
