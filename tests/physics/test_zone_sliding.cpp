// Large sliding inside a damage zone: a fault inside the zone keeps fixed node pairs, which hold only while the
// two sides are within half an element; with Scene->Contact 'Broken interfaces' the pairs hand over to the
// contact search beyond that. The upper half of a 1000 m x 300 m domain slides on such a fault for more than
// three element lengths, as the penalty fault's sliding test (test_penalty_fault) does: once weakened it must
// carry f_d times its normal load (within 1 %), with the energy budget closed, at 1 and 2 ranks alike.
#include "SceneText.hpp"
#include "SlidingBlock.hpp"
#include "fracas/contact/ContactModule.hpp"
#include "fracas/driver/EnergyLog.hpp"
#include "fracas/EnergyLedger.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fracas;
using test::list;
using test::param;
using test::text;

namespace {

std::string flag(const std::string& name, bool value) {
  return "<Parameter name=\"" + name + "\" type=\"bool\" value=\"" + (value ? "true" : "false") + "\"/>\n";
}

bool isRoot() { return Tpetra::getDefaultComm()->getRank() == 0; }

const contact::ContactModule& contactModule(driver::Scene& scene) {
  for (const auto& m : scene.integrator().modules())
    if (auto* c = dynamic_cast<const contact::ContactModule*>(m.get())) return *c;
  throw std::logic_error("the scene has no contact module");
}

}  // namespace

TEST(ZoneSliding, FaultInsideZoneSlidesThreeElementsWithDynamicFrictionTimesNormalLoad) {
  // Prestress sigma_yy = -10 MPa, sigma_xy = 2 MPa, plus 0.2 MPa on top: 2.2 MPa against f_s N = 2.1 MPa; f_d N =
  // 2 MPa once D_c = 1 m has slipped (the search's friction is f_d from the start: the pairs hand over only after
  // 25 m). The zone (one element either side of the fault) is strong: only the fault's faces join the search.
  const double L = 1000, H = 150, h = 50, syy = -10e6, sxy = 2e6, extra = 0.2e6, fd = 0.2, rho = 2700;
  const std::string mesh =
      list("Mesh", text("Source", "generate") + param("x min", 0) + param("x max", L) + param("y min", -H) +
                       param("y max", H) + param("Element size", h) + param("Fine element size", h) +
                       param("Growth distance", 3 * h) +
                       list("Lines", list("fault", "<Parameter name=\"Points\" type=\"Array(double)\" value=\"{0, 0, " +
                                                       std::to_string(L) + ", 0}\"/>\n")));
  auto scene = test::sceneFromText(
      mesh + list("Initial Stress", text("Type", "tensor") + param("Syy", syy) + param("Sxy", sxy)) +
          list("Damage Zone", text("Shape", "band") + param("Half width", h) +
                                  list("Interface Law", param("Tensile strength", 1e9) + param("Cohesion", 1e9))) +
          list("Faults", list("fault", text("Method", "penalty") + param("Static friction", 0.21) +
                                           param("Dynamic friction", fd) + param("Dc", 1.0))) +
          list("Contact", flag("Broken interfaces", true) + param("Static friction", fd) +
                              param("Dynamic friction", fd)) +
          list("Boundaries", list("bottom", text("Type", "fixed")) +
                                 list("top", text("Type", "traction") + param("Traction x", extra))) +
          list("Elasticity", param("Stiffness damping", 3e-3)) + list("Time", param("End time", 27.0)),
      "zone-slide");
  auto& integrator = scene->integrator();
  integrator.initialize();
  const double initialEnergy = integrator.energy().total();

  const test::UpperBody body = test::upperBody(*scene, rho);
  auto centre = [&]() { return test::centreX(*scene, body); };
  const long steps = scene->numSteps(), first = steps / 5, span = (steps - first) / 2;
  std::vector<double> x;
  size_t maxPairs = 0;
  for (long s = 1; s <= first + 2 * span; ++s) {
    integrator.step();
    maxPairs = std::max(maxPairs, contactModule(*scene).activePairs());
    if (s == first || s == first + span || s == first + 2 * span) x.push_back(centre());
  }
  const double tau = span * integrator.timeStep();
  const double acceleration = (x[2] - 2.0 * x[1] + x[0]) / (tau * tau);
  const double friction = (sxy + extra) * L - body.mass * acceleration, expected = fd * -syy * L;
  const double balance = driver::EnergyLog::relativeBalanceError(integrator.energy(), initialEnergy);
  if (isRoot()) {
    std::cout << "dt " << integrator.timeStep() << " s, " << integrator.stepCount() << " steps; block moved "
              << x[2] << " m = " << x[2] / h << " elements; faces in the search "
              << contactModule(*scene).activeFaces() << ", most pairs " << maxPairs << "\n"
              << "friction from the block's motion " << friction << " N/m, f_d N = " << expected << " N/m (ratio "
              << friction / expected << "); energy balance error " << balance << "\n";
    EXPECT_GT(x[2], 3 * h);
    EXPECT_NEAR(friction / expected, 1.0, 0.01);
    EXPECT_GT(maxPairs, 0u);
    EXPECT_LT(std::abs(balance), 1e-2);
  }
  EXPECT_TRUE(integrator.allFinite());
}
