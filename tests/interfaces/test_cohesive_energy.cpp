// The energy of one interface end, kept as InterfaceKernel keeps it (trapezoidal work of the tractions, the law's
// free energy (1 - D) psi0 and its dissipation psi0 dD), driven through every branch of the law at the step
// sizes a rupture gives (delta^{c,e} and more per step). The facts: the dissipation of each mode never
// decreases and stays within [0, G_iC] (the bound of docs/physics.md), a broken interface has dissipated the
// G_iC its scene asks for, elastic branches dissipate nothing, and work - stored - dissipated is the
// trapezoidal rule's error, which vanishes as the steps shrink.
#include "fracas/Errors.hpp"
#include "fracas/interfaces/CohesiveLaw.hpp"
#include "fracas/interfaces/DamageParameters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

using namespace fracas;
using namespace fracas::interfaces;

namespace {

// The off-fault law of input/planar_s1.0_damage_quick.xml (C_I^p = 8 MPa, C_II^p from d_MC = 0.45 and the 2 km
// stress, G_IC = 700, G_IIC = 5000 J/m^2, p^c = 1000 E), derived as the scene derives it.
CohesiveParameters planarLaw(double penaltyFactor = 1000.0) {
  Teuchos::ParameterList list;
  list.set("Tensile fracture energy", 700.0);
  list.set("Shear fracture energy", 5000.0);
  list.set("Penalty factor", penaltyFactor);
  const InitialStress stress = stressFromDepth(2000.0, 1.0, 60.0, 0.6, 0.2, 2700.0, 1000.0, 9.8);
  return parseDamageParameters(list, "Scene->Damage Zone->Interface Law", Material{}, stress).cohesion;
}

// One end, per unit area.
struct End {
  CohesiveParameters p;
  double h;
  double opening = 0.0, slip = 0.0;
  CohesiveState state;
  CohesiveTraction traction{0.0, 0.0};
  double work = 0.0;
  CohesiveEnergy dissipated;

  End(const CohesiveParameters& law, double size) : p(law), h(size) {}

  // One evaluation at (o, s); returns what it dissipated.
  CohesiveEnergy to(double o, double s) {
    const double before = state.damage;
    const CohesiveTraction t = cohesiveTraction(p, h, o, s, state);
    const CohesiveEnergy d = cohesiveDissipation(p, h, opening, slip, o, s, before, state.damage);
    work += 0.5 * (traction.normal + t.normal) * (o - opening) + 0.5 * (traction.shear + t.shear) * (s - slip);
    dissipated.normal += d.normal;
    dissipated.shear += d.shear;
    opening = o;
    slip = s;
    traction = t;
    return d;
  }
  // Straight to (o, s) in n equal steps.
  void along(double o, double s, int n) {
    const double o0 = opening, s0 = slip;
    for (int i = 1; i <= n; ++i) to(o0 + (o - o0) * i / n, s0 + (s - s0) * i / n);
  }
  double stored() const {
    const CohesiveEnergy e = cohesiveEnergy(p, h, opening, slip, state.damage);
    return e.normal + e.shear;
  }
  double residual() const { return work - stored() - dissipated.normal - dissipated.shear; }
};

// The most each mode can dissipate over a whole history [J/m^2]: G, or the elastic branch where it exceeds G.
double boundI(const End& e) {
  const CohesiveMode m = tensileMode(e.p, e.h);
  return std::max(e.p.tensileFractureEnergy, 2.0 / 3.0 * m.strength * m.elastic);
}
double boundII(const End& e) {
  const CohesiveMode m = shearMode(e.p, e.h);
  return std::max(e.p.shearFractureEnergy, 2.0 / 3.0 * m.strength * m.elastic);
}

}  // namespace

TEST(CohesiveEnergy, ABrokenInterfaceOfThePlanarSceneDissipatesTheGItAsksFor) {
  const CohesiveParameters law = planarLaw();
  for (double h : {139.0, 257.0}) {
    const CohesiveMode I = tensileMode(law, h), II = shearMode(law, h);
    // Pure opening in steps of delta^{c,e} (the step of a rupture once an interface weakens; the old split of the
    // trapezoidal work gave -39.5 J/m^2 after the first step and 820 of 858 J/m^2 at the end at h = 139 m).
    End opening(law, h);
    opening.to(I.elastic, 0.0);
    EXPECT_EQ(opening.dissipated.normal, 0.0) << "the elastic branch dissipates nothing";
    // The trapezoid of the concave branch falls short of its 2/3 C delta^{c,e} by 1/6 C delta^{c,e}.
    EXPECT_NEAR(opening.residual(), -I.strength * I.elastic / 6.0, 1e-9 * law.tensileFractureEnergy);
    while (opening.state.damage < 1.0) opening.to(opening.opening + I.elastic, 0.0);
    EXPECT_NEAR(opening.dissipated.normal, 700.0, 1e-9 * 700.0) << "h = " << h;
    EXPECT_EQ(opening.dissipated.shear, 0.0);
    EXPECT_NEAR(opening.stored(), 0.0, 1e-12);
    // Pure slip, backwards, in 10 steps to twice the failure slip: the last one overshoots D = 1.
    End slip(law, h);
    slip.along(0.0, -2.0 * (II.elastic + II.softening), 10);
    EXPECT_EQ(slip.state.damage, 1.0);
    EXPECT_NEAR(slip.dissipated.shear, 5000.0, 1e-9 * 5000.0) << "h = " << h;
    EXPECT_EQ(slip.dissipated.normal, 0.0);
  }
}

TEST(CohesiveEnergy, ElasticLoadingAndUnloadingDissipateNothingAndTheResidualConverges) {
  const CohesiveParameters law = planarLaw();
  const double h = 139.0;
  const CohesiveMode I = tensileMode(law, h), II = shearMode(law, h);
  // Legs in units of delta^{c,e}: out, into compression (contact's, not cohesion's) and reversed slip, back.
  const double legs[][2] = {{0.9, 0.7}, {-0.5, -0.95}, {0.0, 0.0}};
  // The trapezoidal rule's error on a step dx of the curve C (2x - x^2) is at most C delta^{c,e} dx^3 / 6.
  double error = 0.0, x[2] = {0.0, 0.0};
  for (const auto& leg : legs) {
    error += (I.strength * I.elastic * std::pow(std::abs(leg[0] - x[0]), 3) +
              II.strength * II.elastic * std::pow(std::abs(leg[1] - x[1]), 3)) / 6.0;
    x[0] = leg[0];
    x[1] = leg[1];
  }
  for (int n : {1, 10, 1000}) {
    End e(law, h);
    for (const auto& leg : legs) e.along(leg[0] * I.elastic, leg[1] * II.elastic, n);
    EXPECT_EQ(e.state.damage, 0.0);
    EXPECT_EQ(e.dissipated.normal + e.dissipated.shear, 0.0);
    EXPECT_NEAR(e.stored(), 0.0, 1e-12);
    // Back at the start: all the work was the trapezoidal rule's error, O(1 / n^2).
    EXPECT_LE(std::abs(e.residual()), error / (n * n)) << n << " steps per leg";
    EXPECT_GT(std::abs(e.residual()), 0.0);
  }
}

TEST(CohesiveEnergy, SofteningUnloadingReloadingAndBreakingInMixedModeStayWithinTheBounds) {
  const CohesiveParameters law = planarLaw();
  const double h = 139.0;
  const CohesiveMode I = tensileMode(law, h), II = shearMode(law, h);
  const double oF = I.elastic + I.softening, sF = II.elastic + II.softening;
  // Soften in opening to D = 0.4, unload through the flat range and the elastic branch into compression,
  // reload, then shear and open together to failure: at every step each mode's dissipation grows by >= 0.
  const double path[][2] = {{I.elastic + 0.4 * I.softening, 0.0}, {0.5 * I.elastic, 0.0}, {-I.elastic, 0.0},
                            {I.elastic + 0.4 * I.softening, 0.0}, {I.elastic + 0.5 * I.softening, 0.5 * II.elastic},
                            {0.2 * I.elastic, II.elastic + 0.6 * II.softening}, {0.0, -0.3 * sF},
                            {oF, sF}};
  std::vector<double> residuals;
  for (int n : {1, 10, 1000}) {
    End e(law, h);
    double lastI = 0.0, lastII = 0.0;
    for (const auto& p : path) {
      const double o0 = e.opening, s0 = e.slip;
      for (int i = 1; i <= n; ++i) {
        const CohesiveEnergy d = e.to(o0 + (p[0] - o0) * i / n, s0 + (p[1] - s0) * i / n);
        ASSERT_GE(d.normal, 0.0);
        ASSERT_GE(d.shear, 0.0);
      }
      EXPECT_GE(e.dissipated.normal, lastI);
      EXPECT_GE(e.dissipated.shear, lastII);
      lastI = e.dissipated.normal;
      lastII = e.dissipated.shear;
    }
    EXPECT_EQ(e.state.damage, 1.0);
    EXPECT_LE(e.dissipated.normal, law.tensileFractureEnergy) << n << " steps per leg";
    EXPECT_LE(e.dissipated.shear, law.shearFractureEnergy) << n << " steps per leg";
    // Broken: nothing stored; work = dissipated + the quadrature residual, which shrinks with the steps.
    EXPECT_NEAR(e.stored(), 0.0, 1e-12);
    residuals.push_back(std::abs(e.residual()));
    std::cout << n << " steps per leg: dissipated " << e.dissipated.normal << " + " << e.dissipated.shear
              << " J/m^2, residual " << e.residual() << " J/m^2\n";
  }
  // At least first order (kinks at delta^{c,e} and D = 1), and small once the steps resolve the curve.
  EXPECT_LT(residuals[2], residuals[1] / 10.0);
  EXPECT_LT(residuals[2], 1e-3 * law.tensileFractureEnergy);
}

TEST(CohesiveEnergy, OneStepPastFailureCountsTheCurveUpToFailureOnly) {
  const CohesiveParameters law = planarLaw();
  const double h = 139.0;
  const CohesiveMode I = tensileMode(law, h);
  End e(law, h);
  e.to(I.elastic, 0.0);
  e.to(5.0 * (I.elastic + I.softening), 0.0);  // from the peak to five times the failure opening
  EXPECT_EQ(e.state.damage, 1.0);
  // psi0 at the peak and at failure, averaged: (2/3 C d + 2/3 C d + C w) / 2 = G_IC; the work of the trapezoid,
  // (C + 0) / 2 over the whole step, is far from it, and the residual says by how much.
  EXPECT_NEAR(e.dissipated.normal, law.tensileFractureEnergy, 1e-9 * law.tensileFractureEnergy);
  EXPECT_NEAR(e.residual(), e.work - law.tensileFractureEnergy, 1e-9 * law.tensileFractureEnergy);
}

TEST(CohesiveEnergy, RandomHistoriesAtRuptureStepSizesStayWithinTheBounds) {
  // Penalty 1000 E (G above the elastic branch) and 10 E (brittle: the bound is the elastic branch itself).
  for (double factor : {1000.0, 10.0}) {
    const CohesiveParameters law = planarLaw(factor);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int history = 0; history < 200; ++history) {
      const double h = 80.0 + 200.0 * (0.5 + 0.5 * unit(random));
      End e(law, h);
      const CohesiveMode I = tensileMode(law, h), II = shearMode(law, h);
      const double oF = I.elastic + I.softening, sF = II.elastic + II.softening;
      for (int k = 0; k < 60 && e.state.damage < 1.0; ++k) {
        // Steps up to a third of the failure separation, biased to open.
        const double o = e.opening + oF * (0.1 + unit(random)) / 3.0, s = e.slip + sF * unit(random) / 3.0;
        const CohesiveEnergy d = e.to(o, s);
        ASSERT_GE(d.normal, 0.0);
        ASSERT_GE(d.shear, 0.0);
      }
      EXPECT_LE(e.dissipated.normal, boundI(e) * (1.0 + 1e-12)) << "factor " << factor << ", history " << history;
      EXPECT_LE(e.dissipated.shear, boundII(e) * (1.0 + 1e-12)) << "factor " << factor << ", history " << history;
    }
  }
}

TEST(CohesiveEnergy, ABrittleInterfaceDissipatesItsElasticBranch) {
  // p^c = 10 E: at h = 139 m the elastic branch stores 4/3 C^2 h / p^c = 15.8 kJ/m^2 in opening, far above
  // G_IC = 700 J/m^2; breaking at the peak dissipates exactly that branch.
  const CohesiveParameters law = planarLaw(10.0);
  const double h = 139.0;
  const CohesiveMode I = tensileMode(law, h);
  ASSERT_EQ(I.softening, 0.0);
  End e(law, h);
  e.along(3.0 * I.elastic, 0.0, 30);
  EXPECT_EQ(e.state.damage, 1.0);
  EXPECT_NEAR(e.dissipated.normal, 4.0 / 3.0 * law.tensileStrength * law.tensileStrength * h / law.penalty, 1e-6);
}
