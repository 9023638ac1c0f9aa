// The off-fault cohesion energies are the law's own psi0 dD, so whatever the scene does to its interfaces each
// one's tensile and shear cohesion energy lies in [0, h G] (h max(G, 4/3 C^2 h / p^c) where the elastic branch
// alone exceeds G, docs/physics.md), while stored + dissipated (quadrature residual included) - input stays
// constant. On the scenes of the review that found the old split out of these bounds (tensile cohesion
// -6.6e8 J/m in the first, 18x and 26x the sum of h G in the last): a box fragmenting under a strong pulse with
// the contact search, and the quick planar damage scene as it is and with p^c = 10 E.
#include "SceneText.hpp"
#include "fracas/driver/EnergyLog.hpp"
#include "fracas/interfaces/DamageZoneModule.hpp"

#include "ModuleOf.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

using namespace fracas;
using test::list;
using test::param;
using test::text;

namespace {

const interfaces::DamageZoneModule& zoneOf(const driver::Scene& scene) {
  return test::moduleOf<interfaces::DamageZoneModule>(scene);
}

// Runs the scene to its end and checks every interface against its bound and the ledger against the sums.
void checkBounds(driver::Scene& scene, const std::string& what) {
  auto& integrator = scene.integrator();
  integrator.initialize();
  const double initial = integrator.energy().total();
  double worstBalance = 0.0;
  while (integrator.stepCount() < scene.numSteps()) {
    integrator.step();
    if (integrator.stepCount() % 500 == 0)
      worstBalance = std::max(worstBalance,
                              std::abs(driver::EnergyLog::relativeBalanceError(integrator.energy(), initial)));
  }
  const EnergyLedger e = integrator.energy();
  worstBalance = std::max(worstBalance, std::abs(driver::EnergyLog::relativeBalanceError(e, initial)));
  const auto& set = zoneOf(scene).interfaces();
  const interfaces::CohesiveParameters& law = zoneOf(scene).parameters().cohesion;
  const auto dissipated = set.rootCohesionDissipation();  // collective
  const auto traces = set.rootTraceValues();
  if (scene.mesh().rank() != 0) return;
  auto bound = [&](double strength, double g, double h) {
    return h * std::max(g, 4.0 / 3.0 * strength * strength * h / law.penalty);
  };
  double tensile = 0.0, shear = 0.0, boundI = 0.0, boundII = 0.0;
  size_t weakened = 0, broken = 0, above = 0;
  for (size_t g = 0; g < set.numGlobal(); ++g) {
    const double h = set.edgeLength(g), dI = dissipated[2 * g], dII = dissipated[2 * g + 1];
    const double bI = bound(law.tensileStrength, law.tensileFractureEnergy, h);
    const double bII = bound(law.cohesion, law.shearFractureEnergy, h);
    EXPECT_GE(dI, 0.0) << what << ": interface " << g;
    EXPECT_GE(dII, 0.0) << what << ": interface " << g;
    EXPECT_LE(dI, bI * (1.0 + 1e-12)) << what << ": interface " << g;
    EXPECT_LE(dII, bII * (1.0 + 1e-12)) << what << ": interface " << g;
    if (dI + dII > 0.0) EXPECT_GE(traces[4 * g], 0.0) << what << ": dissipation without weakening at " << g;
    tensile += dI;
    shear += dII;
    if (traces[4 * g] < 0.0) continue;
    ++weakened;
    broken += traces[4 * g + 1] >= 0.0;
    above += h * law.tensileFractureEnergy < bI || h * law.shearFractureEnergy < bII;
    boundI += bI;
    boundII += bII;
  }
  std::cout << what << ": " << weakened << " interfaces weakened, " << broken << " broken (" << above
            << " where an elastic branch exceeds G); cohesion tensile " << tensile << " of at most " << boundI
            << " J/m, shear " << shear << " of at most " << boundII << " J/m; worst relative balance error "
            << worstBalance << "\n";
  for (const auto& name : e.names()) std::cout << "  " << name << " " << e.value(name) << " J/m\n";
  EXPECT_GT(broken, 0u) << what << ": the scene should break interfaces";
  EXPECT_NEAR(e.value("off-fault cohesion tensile"), tensile, 1e-9 * boundI);
  EXPECT_NEAR(e.value("off-fault cohesion shear"), shear, 1e-9 * boundII);
  EXPECT_GE(e.value("off-fault friction"), 0.0);
  EXPECT_LT(worstBalance, 1e-3);
}

}  // namespace

TEST(CohesionEnergy, AFragmentingBoxWithContactSearchStaysWithinTheBounds) {
  // Box +-1000 m, h = 80 m, damage everywhere, C_I^p 1 MPa, C_II^p 2 MPa, G_IC 10, G_IIC 50 J/m^2, a 0.5 m pulse
  // of width 250 m: nearly every interface breaks, and broken faces collide through the contact search.
  auto scene = test::sceneFromText(
      test::rectangle(-1000, 1000, -1000, 1000, 80.0) +
          list("Damage Zone", text("Shape", "everywhere") +
                                  list("Interface Law", param("Tensile strength", 1e6) + param("Cohesion", 2e6) +
                                                            param("Tensile fracture energy", 10.0) +
                                                            param("Shear fracture energy", 50.0))) +
          list("Contact", "<Parameter name=\"Broken interfaces\" type=\"bool\" value=\"true\"/>\n") +
          list("Initial Pulse", param("Center x", 0.0) + param("Center y", 0.0) + param("Width", 250.0) +
                                    param("Amplitude x", 0.5) + param("Amplitude y", 0.5)) +
          list("Time", param("End time", 1.0)),
      "cohesion-energy-box");
  checkBounds(*scene, "fragmenting box");
}

namespace {

// input/planar_s1.0_damage_quick.xml as it is in the source tree, with `extra` added to its Interface Law.
std::unique_ptr<driver::Scene> quickDamageScene(const std::string& extra, const std::string& tag) {
  const auto root = std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
  std::ifstream in(root / "input" / "planar_s1.0_damage_quick.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string anchor = "<ParameterList name=\"Interface Law\">";
  const size_t at = xml.find(anchor);
  if (at == std::string::npos) throw std::runtime_error("input/planar_s1.0_damage_quick.xml has no Interface Law");
  xml.insert(at + anchor.size(), "\n" + extra);
  auto comm = Tpetra::getDefaultComm();
  const std::string path = test::tempDirectory(tag) + "/scene.xml";
  if (comm->getRank() == 0) std::ofstream(path) << xml;
  comm->barrier();
  static const auto modules = driver::builtinModules();
  return std::make_unique<driver::Scene>(path, modules, comm);
}

}  // namespace

TEST(CohesionEnergy, TheQuickPlanarDamageSceneStaysWithinTheBounds) {
  auto scene = quickDamageScene("", "cohesion-energy-planar");
  checkBounds(*scene, "quick planar scene");
}

TEST(CohesionEnergy, TheQuickPlanarDamageSceneWithALowPenaltyStaysWithinTheBounds) {
  // 'Penalty factor' 10: the elastic branch of every interface stores more than G (delta^{c,e} = 100 x the
  // default's), so each breaks at its peak.
  auto scene = quickDamageScene(param("Penalty factor", 10.0), "cohesion-energy-planar-pf10");
  checkBounds(*scene, "quick planar scene, p^c = 10 E");
}
