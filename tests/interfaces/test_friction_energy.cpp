// The energy of one interface end's friction, kept as InterfaceKernel keeps it: friction heats by the integral
// of mu p over the slip path, and by what its elastic spring lets go when the pressure falls; the heat never
// decreases, and the trapezoidal work minus spring energy minus heat vanishes as the steps shrink.
#include "fracas/interfaces/CohesiveLaw.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

using namespace fracas::interfaces;

namespace {

// One end's friction, per unit area, kept as the kernel keeps it.
struct Friction {
  FrictionParameters p;
  double h;
  FrictionState state;
  double slip = 0.0, traction = 0.0, work = 0.0, heat = 0.0;

  void to(double s, double pressure) {
    const double path0 = state.path;
    const double t = frictionTraction(p, h, s, pressure, state);
    const double q = frictionHeat(p, path0, state.path, traction, t, pressure);
    ASSERT_GE(q, 0.0);
    heat += q;
    work += 0.5 * (traction + t) * (s - slip);
    slip = s;
    traction = t;
  }
  double stiffness() const { return p.penalty / h; }
  double stored() const { return 0.5 * stiffness() * state.stick * state.stick; }
  double residual() const { return work - stored() - heat; }
};

const FrictionParameters offFault{0.6, 0.2, 1e-3, 3e13};  // f_s, f_d, D_c, p^f of the planar scene's zone

}  // namespace

TEST(FrictionEnergy, SlidingUnderConstantPressureHeatsByTheIntegralOfMuP) {
  const double pressure = 33.3e6, h = 139.0;
  for (int n : {100, 10000}) {
    Friction f{offFault, h};
    const double end = 3e-3;  // three times D_c
    for (int i = 1; i <= n; ++i) f.to(end * i / n, pressure);
    // The path is the slip beyond the spring's stretch; over it mu falls linearly to f_d at D_c, then stays.
    const double path = f.state.path, dc = offFault.criticalSlip;
    ASSERT_GT(path, dc);
    const double expected = pressure * (0.5 * (offFault.staticFriction + offFault.dynamicFriction) * dc +
                                        offFault.dynamicFriction * (path - dc));
    // Exact but for the steps across the kinks (stick to slip, mu at D_c): O(slope change x p x step^2) each.
    const double step = end / n;
    const double kinks = 2.0 * (offFault.staticFriction - offFault.dynamicFriction) / dc * pressure * step * step;
    EXPECT_NEAR(f.heat, expected, kinks) << n << " steps";
    EXPECT_LT(std::abs(f.residual()), (n == 100 ? 1e-2 : 1e-4) * expected) << n << " steps";
  }
}

TEST(FrictionEnergy, APressureDropOrASeparationDissipatesWhatTheSpringLetsGo) {
  const double h = 139.0;
  for (double after : {10e6, 0.0}) {  // the pressure falls from 30 MPa to 10 MPa, or the faces separate
    Friction f{offFault, h};
    f.to(5e-6, 30e6);  // stuck
    const double held = f.stored();
    ASSERT_GT(held, 0.0);
    ASSERT_EQ(f.state.path, 0.0);
    f.to(5e-6, after);  // no slip: the traction falls to the new strength, the spring slides back
    EXPECT_NEAR(f.heat, held - f.stored(), 1e-9 * held) << "pressure " << after;
    EXPECT_NEAR(f.residual(), f.work - held, 1e-9 * held);
  }
}

TEST(FrictionEnergy, HistoriesOfSlipAndPressureConvergeToTheBalance) {
  // Slip back and forth under a pressure that rises, falls to zero (separation) and returns: the heat never
  // decreases, and work - stored - heat vanishes as the steps shrink.
  const double h = 139.0;
  std::vector<double> residuals;
  for (int n : {10, 100, 1000}) {
    Friction f{offFault, h};
    const int steps = 20 * n;
    double lastHeat = 0.0;
    for (int i = 1; i <= steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      const double slip = 2e-3 * std::sin(6.283185307179586 * 1.5 * t);
      const double pressure = std::max(0.0, 30e6 * std::cos(6.283185307179586 * t) + 10e6);
      f.to(slip, pressure);
      ASSERT_GE(f.heat, lastHeat);
      lastHeat = f.heat;
    }
    residuals.push_back(std::abs(f.residual()));
    std::cout << n << ": heat " << f.heat << " J/m^2, residual " << f.residual() << " J/m^2\n";
  }
  EXPECT_LT(residuals[1], residuals[0] / 5.0);
  EXPECT_LT(residuals[2], residuals[1] / 5.0);
}
