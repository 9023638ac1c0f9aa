// The damage zone as a material: a strip with every edge a cohesive interface, loaded slowly, must start to
// break when the applied stress reaches the interface strength the law was given: C_I^p in uniaxial tension,
// C_II^p + f_s sigma_n in shear under confinement (Mohr-Coulomb, docs/physics.md), within 2 %.
#include "SceneText.hpp"
#include "fracas/interfaces/DamageZoneModule.hpp"

#include "ModuleOf.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fracas;
using test::list;
using test::param;
using test::text;

namespace {

const interfaces::DamageZoneModule& zoneOf(const driver::Scene& scene) {
  return test::moduleOf<interfaces::DamageZoneModule>(scene);
}

// Steps until some interface starts to weaken (or the end) and returns that time, -1 if none did.
double firstWeakening(driver::Scene& scene) {
  auto& integrator = scene.integrator();
  integrator.initialize();
  const auto& zone = zoneOf(scene);
  double first = -1.0;
  while (integrator.stepCount() < scene.numSteps() && first < 0.0) {
    for (int k = 0; k < 50; ++k) integrator.step();
    const auto traces = zone.interfaces().rootTraceValues();  // collective
    double t = -1.0;
    size_t where = 0;
    for (size_t g = 0; g < traces.size() / 4; ++g)
      if (traces[4 * g] >= 0.0 && (t < 0.0 || traces[4 * g] < t)) {
        t = traces[4 * g];
        where = g;
      }
    if (t >= 0.0 && !traces.empty()) {
      const auto& a = zone.interfaces().endPoint(where, 0);
      const auto& b = zone.interfaces().endPoint(where, 1);
      std::cout << "first weakened interface: (" << a[0] << ", " << a[1] << ") - (" << b[0] << ", " << b[1] << ")\n";
    }
    Teuchos::broadcast(*scene.mesh().comm(), 0, &t);
    first = t;
  }
  return first;
}

// The applied stress (ramped to `peak` over `rampTime`) when the first interface starts to weaken.
double appliedAtFirstWeakening(driver::Scene& scene, double peak, double rampTime, const std::string& what,
                               double expected) {
  const double t = firstWeakening(scene);
  EXPECT_GE(t, 0.0) << what << ": nothing broke up to the peak load";
  const double applied = peak * t / rampTime;
  std::cout << what << ": first weakening at t = " << t << " s, applied stress " << applied / 1e6
            << " MPa against the strength " << expected / 1e6 << " MPa\n";
  return applied;
}

// A low penalty (10 E) keeps the step large; the strength does not depend on it. Light damping of the slow
// loading's elastic vibrations.
std::string zoneEverywhere(const std::string& law) {
  return list("Damage Zone", text("Shape", "everywhere") +
                                 list("Interface Law", law + param("Penalty factor", 10.0)));
}

std::string damping() { return list("Elasticity", param("Mass damping", 300.0) + param("Stiffness damping", 2e-5)); }

}  // namespace

TEST(ZoneStrength, StripInUniaxialTensionBreaksAtTheTensileStrength) {
  const double strength = 8e6, rampTime = 0.2, peak = 2.0 * strength;
  auto scene = test::sceneFromText(
      test::rectangle(0, 10, 0, 4, 1.0) +
          zoneEverywhere(param("Tensile strength", strength) + param("Cohesion", 1e9)) + damping() +
          list("Boundaries", list("left", text("Type", "fixed") + text("Fixed components", "x")) +
                                 list("right", text("Type", "traction") + param("Traction x", peak) +
                                                   param("Ramp time", rampTime))) +
          list("Time", param("End time", rampTime)),
      "zone-tension");
  EXPECT_NEAR(appliedAtFirstWeakening(*scene, peak, rampTime, "tension", strength) / strength, 1.0, 0.02);
}

TEST(ZoneStrength, ConfinedShearFailsAtCohesionPlusFriction) {
  // Pure shear on top of an isotropic confinement sigma_n, by balanced tractions on all four sides (no support, so
  // the stress stays uniform up to the corners): the horizontal and vertical edges carry tau with -sigma_n across
  // them; a tensile strength far above keeps the diagonals (normal stress -sigma_n +- tau) intact.
  const double confinement = 10e6, cohesion = 10e6, fs = 0.6, expected = cohesion + fs * confinement;
  const double rampTime = 0.2, peak = 2.0 * expected;
  auto ramped = [&](const char* component, double value) {
    return text("Type", "traction") + param(component, value) + param("Ramp time", rampTime);
  };
  auto scene = test::sceneFromText(
      test::rectangle(0, 6, 0, 6, 1.0) +
          list("Initial Stress", param("Sxx", -confinement) + param("Syy", -confinement)) +
          zoneEverywhere(param("Tensile strength", 1e12) + param("Cohesion", cohesion) +
                         param("Static friction", fs)) +
          damping() +
          list("Boundaries", list("bottom", ramped("Traction x", -peak)) + list("top", ramped("Traction x", peak)) +
                                 list("right", ramped("Traction y", peak)) + list("left", ramped("Traction y", -peak))) +
          list("Time", param("End time", rampTime)),
      "zone-shear");
  EXPECT_NEAR(appliedAtFirstWeakening(*scene, peak, rampTime, "confined shear", expected) / expected, 1.0, 0.02);
}

TEST(ZoneStrength, PrestressedZoneStaysAtRest) {
  // The interfaces carry the initial stress by offsets of their opening and slip: a zone under a deviatoric stress
  // (compression across most edges, tension across some, friction springs capped on others) must not move. The
  // elements alone would push about c_s sigma / mu ~ 1 m/s into the nodes if the offsets were missing.
  for (const auto& [name, stress] :
       std::vector<std::pair<std::string, std::string>>{
           {"depth", text("Type", "depth") + param("Depth", 2000) + param("S ratio", 1.0)},
           {"tension across x", param("Sxx", 3e6) + param("Syy", -20e6) + param("Sxy", 2e6)}}) {
    auto scene = test::sceneFromText(
        test::rectangle(0, 400, 0, 300, 50.0, "generate") + list("Initial Stress", stress) +
            list("Damage Zone", text("Shape", "everywhere") +
                                    list("Interface Law", param("Tensile strength", 8e6) +
                                                              param("Closeness to failure", 0.45))) +
            list("Time", param("End time", 1e9)),
        "zone-rest");
    const double peak = test::peakSpeedOver(*scene, 3000);
    std::cout << name << ": peak speed over 3000 steps " << peak << " m/s\n";
    EXPECT_LT(peak, 1e-9) << name;
  }
}
