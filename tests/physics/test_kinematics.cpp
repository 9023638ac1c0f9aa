// Element kinematics against closed-form expectations: the patch test (a linear displacement field gives the
// exact constant strain in every element and no force on interior nodes) and frame indifference (a rigid
// translation plus a 30 degree rotation makes no stress and no force).
#include "ElasticPatch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace fracas;
using fracas::test::ElasticPatch;

namespace {

// Cauchy stress of a homogeneous deformation G, computed here independently of the element code:
// E = (G^T G - I)/2, S = lambda tr(E) I + 2 mu E, sigma = G S G^T / det G.
std::array<double, 3> expectedCauchy(const double (&G)[2][2], const Material& m) {
  const double C[2][2] = {{G[0][0] * G[0][0] + G[1][0] * G[1][0], G[0][0] * G[0][1] + G[1][0] * G[1][1]},
                          {G[0][1] * G[0][0] + G[1][1] * G[1][0], G[0][1] * G[0][1] + G[1][1] * G[1][1]}};
  const double E[2][2] = {{0.5 * (C[0][0] - 1), 0.5 * C[0][1]}, {0.5 * C[1][0], 0.5 * (C[1][1] - 1)}};
  const double tr = E[0][0] + E[1][1];
  double S[2][2];
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) S[i][j] = (i == j ? m.lameLambda() * tr : 0.0) + 2 * m.shearModulus() * E[i][j];
  double sigma[2][2] = {};
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k)
        for (int l = 0; l < 2; ++l) sigma[i][j] += G[i][k] * S[k][l] * G[j][l];
  const double J = G[0][0] * G[1][1] - G[0][1] * G[1][0];
  return {sigma[0][0] / J, sigma[1][1] / J, sigma[0][1] / J};
}

}  // namespace

TEST(Kinematics, PatchTestLinearFieldGivesExactConstantStressAndNoInteriorForce) {
  ElasticPatch patch;
  const double G[2][2] = {{1.0 + 2e-4, -3e-4}, {1.5e-4, 1.0 - 1e-4}};
  patch.impose(G, 0.3, -0.2);
  patch.computeForces();

  const auto expected = expectedCauchy(G, patch.material);
  const double scale = std::abs(expected[0]) + std::abs(expected[1]) + std::abs(expected[2]);
  const auto stress = patch.module->ownedCauchyStress(patch.u->getLocalViewDevice(Tpetra::Access::ReadOnly));
  ASSERT_GT(stress.size(), 0u);
  double worst = 0.0;
  for (size_t k = 0; k < stress.size(); ++k) worst = std::max(worst, std::abs(stress[k] - expected[k % 3]));
  EXPECT_LT(worst, 1e-9 * scale) << "stress differs from the homogeneous one";

  const auto [interior, boundary] = patch.maxForces();
  EXPECT_GT(boundary, 0.0);
  EXPECT_LT(interior, 1e-9 * boundary) << "interior nodes must be in equilibrium under a homogeneous stress";
}

TEST(Kinematics, RigidTranslationAndThirtyDegreeRotationMakeNoStress) {
  ElasticPatch patch;
  const double angle = M_PI / 6.0;
  const double R[2][2] = {{std::cos(angle), -std::sin(angle)}, {std::sin(angle), std::cos(angle)}};
  patch.impose(R, 150.0, -75.0);
  patch.computeForces();

  const auto stress = patch.module->ownedCauchyStress(patch.u->getLocalViewDevice(Tpetra::Access::ReadOnly));
  double worst = 0.0;
  for (double s : stress) worst = std::max(worst, std::abs(s));
  // Round-off only: E is of order 1e-16, times E = 75 GPa gives about 1e-5 Pa.
  EXPECT_LT(worst, 1e-3) << "a rigid motion produced stress (Pa)";

  // A small-strain (linearised) element would see strain 1 - cos 30 = 0.13 here: about 10 GPa of stress.
  const auto [interior, boundary] = patch.maxForces();
  EXPECT_LT(std::max(interior, boundary), 1e-3 * 90.0) << "a rigid motion produced nodal forces (N/m)";
}
