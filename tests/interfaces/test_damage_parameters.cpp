// The damage-zone parameters derived as the paper does, against the oracle numbers of docs/physics.md
// (C_II^p = 24.51 / 28.43 MPa for the planar 2 km scenes with d_MC = 0.45; the paper's softening lengths
// 0.41 / 0.35 mm from G_IIC = 5 kJ/m^2 as in the tables, which the law reaches as h / p^c -> 0), and the errors
// for negative derived cohesion and bad friction.
#include "fracas/Errors.hpp"
#include "fracas/interfaces/DamageParameters.hpp"

#include <gtest/gtest.h>

using namespace fracas;
using namespace fracas::interfaces;

namespace {
DamageParameters derived(double sRatio, Teuchos::ParameterList list = Teuchos::ParameterList()) {
  const InitialStress stress = stressFromDepth(2000.0, sRatio, 60.0, 0.6, 0.2, 2700.0, 1000.0, 9.8);
  return parseDamageParameters(list, "Scene->Damage Zone", Material{}, stress);
}
}  // namespace

TEST(DamageParameters, CohesionAndSofteningFromTheTablesInputs) {
  const DamageParameters s1 = derived(1.0), s07 = derived(0.7);
  EXPECT_NEAR(s1.cohesion.cohesion / 1e6, 24.51, 0.01);
  EXPECT_NEAR(s07.cohesion.cohesion / 1e6, 28.43, 0.01);
  EXPECT_DOUBLE_EQ(s1.cohesion.shearFractureEnergy, 5000.0);
  EXPECT_DOUBLE_EQ(s1.cohesion.tensileFractureEnergy, 700.0);
  EXPECT_NEAR(shearMode(s1.cohesion, 0.0).softening * 1e3, 0.41, 0.005);
  EXPECT_NEAR(shearMode(s07.cohesion, 0.0).softening * 1e3, 0.35, 0.005);
  EXPECT_NEAR(tensileMode(s1.cohesion, 0.0).softening * 1e3, 0.175, 0.001);  // 2 x 700 / 8 MPa (the table: 0.18)
  EXPECT_DOUBLE_EQ(s1.cohesion.penalty, 1000.0 * 75e9);
}

TEST(DamageParameters, DirectValuesWin) {
  Teuchos::ParameterList list;
  list.set("Cohesion", 20e6);
  list.set("Shear softening", 0.5e-3);
  const DamageParameters p = derived(1.0, list);
  EXPECT_DOUBLE_EQ(p.cohesion.cohesion, 20e6);
  EXPECT_DOUBLE_EQ(p.cohesion.shearFractureEnergy, 0.5 * 20e6 * 0.5e-3);  // the paper's G = C w / 2
  EXPECT_DOUBLE_EQ(shearMode(p.cohesion, 0.0).softening, 0.5e-3);
}

TEST(DamageParameters, NegativeDerivedCohesionNamesItsInputs) {
  // Close to failure with d_MC near 1 under a high mean compression gives C_II^p < 0.
  Teuchos::ParameterList list;
  list.set("Closeness to failure", 1.0);
  list.set("Static friction", 2.0);
  try {
    derived(1.0, list);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("not positive"), std::string::npos) << what;
    EXPECT_NE(what.find("'Closeness to failure'"), std::string::npos) << what;
    EXPECT_NE(what.find("'Static friction'"), std::string::npos) << what;
  }
}

TEST(DamageParameters, BadFrictionIsRefused) {
  Teuchos::ParameterList list;
  list.set("Dynamic friction", 0.8);
  EXPECT_THROW(derived(1.0, list), InputError);
  Teuchos::ParameterList zero;
  zero.set("Dc", 0.0);
  EXPECT_THROW(derived(1.0, zero), InputError);
}
