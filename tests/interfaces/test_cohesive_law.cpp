// One interface driven along prescribed paths: the tractions follow the law of docs/physics.md, breaking in pure
// opening or pure slip takes the work G_IC or G_IIC asked for (the area under the whole curve, elastic branch
// included, at any h), D and D^T follow their formulas, and unloading then reloading follows the damaged curve.
// The tables' G (0.7 kJ = 8 MPa x 0.18 mm / 2, 5.0 kJ = 24.5 MPa x 0.41 mm / 2) are 720 J and 5022.5 J rounded.
#include "fracas/interfaces/CohesiveLaw.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fracas::interfaces;

namespace {

const CohesiveParameters table{8e6, 24.5e6, 720.0, 5022.5, 1000.0 * 75e9};

// Work of the traction along a straight path from 0 to `end` (opening, slip) in n steps (trapezoidal rule), split
// into the part done before and after softening starts.
struct Work {
  double elastic = 0.0, softening = 0.0;
  double total() const { return elastic + softening; }
};

Work workAlong(double h, double openingEnd, double slipEnd, int n, CohesiveState& state) {
  Work work;
  double previousN = 0.0, previousS = 0.0;
  for (int i = 1; i <= n; ++i) {
    const double o = openingEnd * i / n, s = slipEnd * i / n;
    const CohesiveTraction t = cohesiveTraction(table, h, o, s, state);
    const double dw = 0.5 * (t.normal + previousN) * openingEnd / n + 0.5 * (t.shear + previousS) * slipEnd / n;
    (state.damage > 0.0 ? work.softening : work.elastic) += dw;
    previousN = t.normal;
    previousS = t.shear;
  }
  return work;
}

}  // namespace

TEST(CohesiveLaw, PureOpeningPeaksAtTheTensileStrengthAndTakesGICToBreakAtAnyH) {
  for (double h : {79.5, 139.0, 300.0}) {
    const CohesiveMode I = tensileMode(table, h);
    const double elastic = 2.0 * h * table.tensileStrength / table.penalty;
    EXPECT_DOUBLE_EQ(I.elastic, elastic);
    CohesiveState state;
    // Initial stiffness p^c / h, peak C_I^p at delta^{c,e}.
    EXPECT_NEAR(cohesiveTraction(table, h, 1e-3 * elastic, 0.0, state).normal / (1e-3 * elastic),
                table.penalty / h, 1e-3 * table.penalty / h);
    EXPECT_DOUBLE_EQ(cohesiveTraction(table, h, elastic, 0.0, state).normal, table.tensileStrength);
    state = {};
    const Work work = workAlong(h, elastic + 1.2 * I.softening, 0.0, 200000, state);
    // The elastic branch stores 2/3 C delta^{c,e}; the softening branch takes the rest of G_IC.
    EXPECT_NEAR(work.elastic, 2.0 / 3.0 * table.tensileStrength * elastic, 1e-3 * table.tensileFractureEnergy);
    EXPECT_NEAR(work.total(), table.tensileFractureEnergy, 1e-3 * table.tensileFractureEnergy) << "h = " << h;
    EXPECT_DOUBLE_EQ(state.damage, 1.0);
    EXPECT_DOUBLE_EQ(state.damageType, 1.0);
    EXPECT_EQ(cohesiveTraction(table, h, 2.0 * elastic, 0.0, state).normal, 0.0) << "broken stays broken";
  }
}

TEST(CohesiveLaw, PureSlipPeaksAtTheCohesionAndTakesGIICToBreakAtAnyH) {
  for (double h : {79.5, 139.0, 300.0}) {
    const CohesiveMode II = shearMode(table, h);
    CohesiveState state;
    EXPECT_DOUBLE_EQ(std::abs(cohesiveTraction(table, h, 0.0, -II.elastic, state).shear), table.cohesion);
    state = {};
    const Work work = workAlong(h, 0.0, II.elastic + 1.1 * II.softening, 200000, state);
    EXPECT_NEAR(work.total(), table.shearFractureEnergy, 1e-3 * table.shearFractureEnergy) << "h = " << h;
    EXPECT_DOUBLE_EQ(state.damageType, 0.0);
  }
}

TEST(CohesiveLaw, AnElasticBranchAboveGBreaksAtThePeak) {
  // p^c = 10 E at h = 139 m: the elastic branch alone stores 4/3 C^2 h / p^c = 15.8 kJ/m^2 > G_IC. The law cannot
  // dissipate less than that: no softening, D = 1 just past the peak.
  const CohesiveParameters soft{8e6, 24.5e6, 720.0, 5022.5, 10.0 * 75e9};
  const double h = 139.0;
  const CohesiveMode I = tensileMode(soft, h);
  EXPECT_EQ(I.softening, 0.0);
  CohesiveState state;
  EXPECT_DOUBLE_EQ(cohesiveTraction(soft, h, I.elastic, 0.0, state).normal, soft.tensileStrength);
  EXPECT_EQ(state.damage, 0.0);
  EXPECT_EQ(cohesiveTraction(soft, h, 1.000001 * I.elastic, 0.0, state).normal, 0.0);
  EXPECT_EQ(state.damage, 1.0);
  EXPECT_EQ(state.damageType, 1.0);
}

TEST(CohesiveLaw, MixedModeDamageAndTypeFollowTheirFormulas) {
  const double h = 79.5;
  const CohesiveMode I = tensileMode(table, h), II = shearMode(table, h);
  const double o = I.elastic + 0.3 * I.softening, s = II.elastic + 0.4 * II.softening;
  CohesiveState state;
  const CohesiveTraction t = cohesiveTraction(table, h, o, s, state);
  const double expectedD = std::sqrt(0.3 * 0.3 + 0.4 * 0.4);
  EXPECT_NEAR(state.damage, expectedD, 1e-12);
  EXPECT_NEAR(state.damageType, 0.3 / expectedD, 1e-12);
  EXPECT_NEAR(t.normal, (1.0 - expectedD) * table.tensileStrength, 1e-6);
  EXPECT_NEAR(t.shear, (1.0 - expectedD) * table.cohesion, 1e-6);
}

TEST(CohesiveLaw, UnloadingAndReloadingFollowTheDamagedCurve) {
  const double h = 79.5;
  const CohesiveMode I = tensileMode(table, h);
  const double eI = I.elastic;
  CohesiveState state;
  cohesiveTraction(table, h, eI + 0.5 * I.softening, 0.0, state);  // D = 0.5
  ASSERT_NEAR(state.damage, 0.5, 1e-12);
  for (double x : {0.9, 0.5, 0.1, 0.5, 0.9}) {  // down and back up: no new damage, (1 - D) times the curve
    const CohesiveTraction t = cohesiveTraction(table, h, x * eI, 0.0, state);
    EXPECT_NEAR(t.normal, 0.5 * table.tensileStrength * x * (2.0 - x), 1e-6);
    EXPECT_NEAR(state.damage, 0.5, 1e-12);
  }
  // Back to where it was: the same traction as before unloading, then softening resumes.
  EXPECT_NEAR(cohesiveTraction(table, h, eI + 0.5 * I.softening, 0.0, state).normal, 0.5 * table.tensileStrength,
              1e-6);
  EXPECT_NEAR(cohesiveTraction(table, h, eI + 0.75 * I.softening, 0.0, state).normal, 0.25 * table.tensileStrength,
              1e-6);
}

TEST(CohesiveLaw, CompressionIsContactNotCohesion) {
  CohesiveState state;
  const double h = 79.5;
  EXPECT_EQ(cohesiveTraction(table, h, -1e-6, 0.0, state).normal, 0.0);
  EXPECT_NEAR(contactPressure(table.penalty, h, -1e-6), 1e-6 * table.penalty / h, 1e-9);
  EXPECT_EQ(contactPressure(table.penalty, h, 1e-6), 0.0);
}

TEST(CohesiveLaw, FrictionIsElasticThenSlipWeakensToTheDynamicLevel) {
  const FrictionParameters p{0.6, 0.2, 1e-3, 1000.0 * 75e9};
  const double h = 79.5;
  FrictionState state;
  const double pressure = 30e6;
  // Elastic: stiffness p^f / h.
  EXPECT_NEAR(frictionTraction(p, h, 1e-6, pressure, state), 1e-6 * p.penalty / h, 1e-3);
  // Beyond the peak: the traction follows f(D) sigma_n with D the slip path beyond the spring.
  double traction = 0.0, slip = 1e-6;
  double peak = 0.0;
  while (slip < 3e-3) {
    slip += 1e-7;
    traction = frictionTraction(p, h, slip, pressure, state);
    peak = std::max(peak, traction);
  }
  EXPECT_NEAR(peak, 0.6 * pressure, 1e-3 * pressure);
  EXPECT_NEAR(traction, 0.2 * pressure, 1e-9 * pressure);
  // Reversal: the spring unloads elastically before sliding back at the dynamic level.
  const double back = frictionTraction(p, h, slip - 1e-7, pressure, state);
  EXPECT_NEAR(back, traction - 1e-7 * p.penalty / h, 1e-3);
  EXPECT_NEAR(frictionTraction(p, h, slip - 1e-4, pressure, state), -0.2 * pressure, 1e-9 * pressure);
}
