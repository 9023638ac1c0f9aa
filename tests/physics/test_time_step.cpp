// Honest time-step limits. The stable step is 2 / omega_max; Fracas bounds omega_max from above element by
// element. Here omega_max is measured independently (power iteration on M^-1 K of the assembled mesh), and the
// bound must lie above it without being wasteful; a run forced 25% above the measured limit must blow up and be
// caught, and one at the computed step must stay bounded.
#include "ElasticPatch.hpp"
#include "SceneText.hpp"

#include <gtest/gtest.h>

#include <iomanip>
#include <random>
#include <sstream>

using namespace fracas;

namespace {

const double elementSize = 90.0;

const std::string mesh =
    "<ParameterList name=\"Mesh\"><Parameter name=\"Source\" type=\"string\" value=\"generate\"/>"
    "<Parameter name=\"x min\" type=\"double\" value=\"-500\"/><Parameter name=\"x max\" type=\"double\" value=\"700\"/>"
    "<Parameter name=\"y min\" type=\"double\" value=\"-300\"/><Parameter name=\"y max\" type=\"double\" value=\"400\"/>"
    "<Parameter name=\"Element size\" type=\"double\" value=\"90\"/></ParameterList>"
    "<ParameterList name=\"Initial Pulse\"><Parameter name=\"Width\" type=\"double\" value=\"200\"/>"
    "<Parameter name=\"Amplitude x\" type=\"double\" value=\"0.001\"/></ParameterList>";

// Largest eigenvalue of M^-1 K (free boundaries) by power iteration; K x is minus the elastic force of a tiny
// displacement x (linear regime). Returns a lower estimate of omega_max^2 (a Rayleigh quotient).
double measuredOmegaSquared() {
  test::ElasticPatch patch(elementSize);
  const LO n = patch.mesh->numOwnedNodes();
  Kokkos::View<double*, MemSpace> mass("mass", n);
  patch.module->addLumpedMass(mass);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::vector<double> x(2 * n);
  for (auto& v : x) v = uniform(random);
  const double epsilon = 1e-9;
  double lambda = 0.0;
  for (int iteration = 0; iteration < 3000; ++iteration) {
    {
      auto u = patch.u->getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (LO i = 0; i < n; ++i)
        for (int d = 0; d < 2; ++d) u(i, d) = epsilon * x[2 * i + d];
    }
    patch.computeForces();
    auto f = patch.f->getLocalViewHost(Tpetra::Access::ReadOnly);
    double xMy = 0.0, xMx = 0.0, norm = 0.0;
    std::vector<double> y(2 * n);
    for (LO i = 0; i < n; ++i)
      for (int d = 0; d < 2; ++d) {
        y[2 * i + d] = -f(i, d) / (epsilon * mass(i));
        xMy += x[2 * i + d] * mass(i) * y[2 * i + d];
        xMx += x[2 * i + d] * mass(i) * x[2 * i + d];
        norm += y[2 * i + d] * y[2 * i + d];
      }
    lambda = xMy / xMx;
    for (LO k = 0; k < 2 * n; ++k) x[k] = y[k] / std::sqrt(norm);
  }
  return lambda;
}

std::string timeStep(double dt, bool force) {
  std::ostringstream value;
  value << std::setprecision(17) << dt;
  return "<ParameterList name=\"Time\"><Parameter name=\"End time\" type=\"double\" value=\"1e6\"/>"
         "<Parameter name=\"Time step\" type=\"double\" value=\"" + value.str() + "\"/>"
         "<Parameter name=\"Force time step\" type=\"bool\" value=\"" + (force ? "true" : "false") + "\"/></ParameterList>";
}

}  // namespace

TEST(TimeStep, ComputedLimitIsBelowTheMeasuredOneAndNotWasteful) {
  const double measuredLimit = 2.0 / std::sqrt(measuredOmegaSquared());
  auto scene = test::sceneFromText(mesh, "dt-limit");
  const double computed = scene->integrator().stableTimeStep().dt;
  std::cout << "computed stable step " << computed << " s, measured limit " << measuredLimit << " s\n";
  EXPECT_LE(computed, measuredLimit);
  EXPECT_GT(computed, 0.5 * measuredLimit) << "the bound is needlessly conservative";
}

TEST(TimeStep, ForcedStepAboveTheLimitBlowsUpAndIsCaughtWhileTheComputedStepStaysBounded) {
  const double measuredLimit = 2.0 / std::sqrt(measuredOmegaSquared());
  auto run = [&](double dt, bool force, const std::string& tag) {
    auto scene = test::sceneFromText(mesh + timeStep(dt, force), tag);
    auto& integrator = scene->integrator();
    integrator.initialize();
    const double initial = integrator.energy().total();
    for (int s = 0; s < 3000 && integrator.allFinite(); ++s) integrator.step();
    return std::pair{integrator.allFinite(), integrator.allFinite() ? integrator.energy().total() / initial : 0.0};
  };
  const auto [unstableFinite, unstableGrowth] = run(1.25 * measuredLimit, true, "dt-forced");
  EXPECT_TRUE(!unstableFinite || unstableGrowth > 1e6) << "a step 25% above the limit did not blow up";

  auto computedScene = test::sceneFromText(mesh, "dt-computed");
  const double computed = computedScene->integrator().stableTimeStep().dt;
  const auto [stableFinite, stableRatio] = run(computed, false, "dt-stable");
  EXPECT_TRUE(stableFinite);
  // Bounded: at the full computed step the synchronous energy oscillates by a few percent, it does not grow.
  EXPECT_NEAR(stableRatio, 1.0, 0.1);

  EXPECT_THROW(test::sceneFromText(mesh + timeStep(1.01 * computed, false), "dt-refused"), fracas::InputError);
}
