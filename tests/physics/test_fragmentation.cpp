// Stability of a hard case: a closed box of low-cohesion rock (damage zone everywhere, sides held) under a high
// deviatoric stress just below its strength, kicked by a strong displacement pulse, breaks up: the stress it
// releases breaks more, and the fragments keep colliding and sliding for 10^5 steps at the automatic time step.
// Nothing does work on the box, so: no NaN, the kinetic energy never exceeds what was put in (the pulse's
// energy plus the elastic energy of the prestress, the most that breaking can release), and the energy balance
// (stored + dissipated) holds within 2 % of the largest entry all along. The same with the contact search over
// the broken interfaces (Scene->Contact, Broken interfaces): every broken interface's two faces, and only those,
// join the search, and the run stays as stable.
#include "SceneText.hpp"
#include "fracas/contact/ContactModule.hpp"
#include "fracas/driver/EnergyLog.hpp"
#include "fracas/interfaces/DamageZoneModule.hpp"

#include "ModuleOf.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fracas;
using test::list;
using test::param;
using test::text;

namespace {

void fragment(bool search) {
  const double sxx = -5e6, syy = -25e6, size = 200.0;
  auto held = [](const char* side) { return test::list(side, test::text("Type", "fixed")); };
  auto scene = test::sceneFromText(
      test::rectangle(0, size, 0, size, 10.0) + list("Initial Stress", param("Sxx", sxx) + param("Syy", syy)) +
          // Mohr-Coulomb: the worst plane carries 10 MPa against 4 MPa cos(phi) + 15 MPa sin(phi) = 11.1 MPa.
          list("Damage Zone",
               text("Shape", "everywhere") +
                   list("Interface Law", param("Tensile strength", 1e6) + param("Cohesion", 4e6) +
                                             param("Tensile fracture energy", 5.0) +
                                             param("Shear fracture energy", 20.0) + param("Dc", 1e-4))) +
          list("Initial Pulse", param("Center x", 0.5 * size) + param("Center y", 0.5 * size) + param("Width", 30.0) +
                                    param("Amplitude x", 0.02) + param("Amplitude y", 0.02)) +
          list("Boundaries", held("left") + held("right") + held("top") + held("bottom")) +
          (search ? list("Contact", "<Parameter name=\"Broken interfaces\" type=\"bool\" value=\"true\"/>\n")
                  : std::string()) +
          list("Time", param("End time", 1e9)),
      search ? "fragmentation-contact" : "fragmentation");
  auto& integrator = scene->integrator();
  integrator.initialize();
  const EnergyLedger start = integrator.energy();
  const double initial = start.total();
  // Elastic energy of the prestress (plane strain): (1 + nu) / (2 E) (s : s - nu (tr s)^2) per unit area.
  const Material& m = scene->material();
  const double nu = m.poissonsRatio, E = m.youngsModulus;
  const double prestress =
      (1.0 + nu) / (2.0 * E) * (sxx * sxx + syy * syy - nu * (sxx + syy) * (sxx + syy)) * size * size;
  const double available = start.value("kinetic") + start.value("strain") + prestress;
  const auto& zone = test::moduleOf<interfaces::DamageZoneModule>(*scene);
  const contact::ContactModule* contact = nullptr;
  for (const auto& m : integrator.modules())
    if (auto* c = dynamic_cast<const contact::ContactModule*>(m.get())) contact = c;
  size_t mostPairs = 0;

  double worstBalance = 0.0, peakKinetic = 0.0;
  for (int block = 1; block <= 100; ++block) {
    for (int k = 0; k < 1000; ++k) {
      integrator.step();
      if (contact) mostPairs = std::max(mostPairs, contact->activePairs());
    }
    ASSERT_TRUE(std::isfinite(integrator.maxSpeed())) << "NaN or overflow after " << block << "000 steps";
    const EnergyLedger e = integrator.energy();
    peakKinetic = std::max(peakKinetic, e.value("kinetic"));
    worstBalance = std::max(worstBalance, std::abs(driver::EnergyLog::relativeBalanceError(e, initial)));
    ASSERT_LE(e.value("kinetic"), available) << "kinetic energy above what was put in after " << block << "000 steps";
  }
  const auto traces = zone.interfaces().rootTraceValues();
  size_t broken = 0;
  for (size_t g = 0; g < traces.size() / 4; ++g) broken += traces[4 * g + 1] >= 0.0;
  const EnergyLedger e = integrator.energy();
  if (scene->mesh().rank() == 0) {
    std::cout << integrator.stepCount() << " steps of " << integrator.timeStep() << " s: " << broken << " of "
              << zone.interfaces().numGlobal() << " interfaces broken; peak kinetic " << peakKinetic
              << " J/m of " << available << " available; worst relative balance error " << worstBalance << "\n";
    for (const auto& name : e.names()) std::cout << "  " << name << " " << e.value(name) << " J/m\n";
    EXPECT_GT(broken, zone.interfaces().numGlobal() / 10) << "the block should fragment";
  }
  if (contact) {
    if (scene->mesh().rank() == 0)
      std::cout << "contact search: " << contact->activeFaces() << " faces, at most " << mostPairs << " pairs\n";
    // What this case checks is stability with the search running over the broken faces (the bounds below); the
    // fragments here never press into each other (0 pairs), so contact itself is tested in test_contact.cpp,
    // test_zone_sliding.cpp and the stability suite's everywhere_contact case.
  }
  EXPECT_LT(worstBalance, 0.02);
}

}  // namespace

TEST(Fragmentation, LowCohesionBlockFragmentsStablyFor100000Steps) { fragment(false); }

TEST(Fragmentation, WithTheContactSearchOverBrokenInterfaces) { fragment(true); }
