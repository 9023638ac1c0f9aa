// Prestress on a bent fault: at rest, every point inside a segment of a kinked fault carries sigma0 resolved on
// that segment's normal, tau0 = t . sigma0 . n and sigma_n = n . sigma0 . n, to 1e-10 of sigma_n, whichever
// method holds the fault (split nodes, penalty, or the interfaces of a damage zone around it).
#include "SceneText.hpp"
#include "fracas/faults/FaultModule.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fracas;
using test::list;
using test::param;
using test::text;

namespace {

// The 2 km depth stress of docs/physics.md (sigma_xx0, sigma_n, tau0 of the planar S = 1.0 case), given as
// a tensor so the test resolves it itself.
const InitialStress kStress{-17.93e6, -33.32e6, 13.33e6};

// A 10 degree bend at the origin: a 3 km main segment along +x, then 2.5 km rising at 10 degrees.
const double kBend = 10.0 * M_PI / 180.0;

std::string kinkedScene(const std::string& method, bool zone) {
  const double bx = 2500.0 * std::cos(kBend), by = 2500.0 * std::sin(kBend);
  std::ostringstream points;
  points.precision(17);
  points << "-3000, 0, 0, 0, " << bx << ", " << by;
  std::string body =
      list("Mesh", param("x min", -6000) + param("x max", 6000) + param("y min", -5000) + param("y max", 5000) +
                       param("Element size", 800) + param("Fine element size", 200) + param("Growth distance", 2000) +
                       list("Lines", list("fault", "<Parameter name=\"Points\" type=\"Array(double)\" value=\"{" +
                                                       points.str() + "}\"/>\n"))) +
      list("Initial Stress", param("Sxx", kStress.xx) + param("Syy", kStress.yy) + param("Sxy", kStress.xy)) +
      list("Faults", list("fault", method.empty() ? std::string() : text("Method", method))) +
      list("Time", param("End time", 1e9));
  if (zone)
    body += list("Damage Zone", text("Shape", "band") + param("Half width", 600) +
                                    list("Interface Law", param("Closeness to failure", 0.45)));
  return body;
}

void expectResolvedPrestress(const std::string& method, bool zone, const std::string& tag) {
  auto scene = test::sceneFromText(kinkedScene(method, zone), tag);
  auto& integrator = scene->integrator();
  integrator.initialize();
  const faults::FaultModule* fault = nullptr;
  for (const auto& m : integrator.modules())
    if (auto* f = dynamic_cast<const faults::FaultModule*>(m.get())) fault = f;
  ASSERT_NE(fault, nullptr);
  std::vector<double> values, rupture;
  fault->rootRecord(integrator.currentState(), values, rupture);  // collective
  if (scene->mesh().rank() != 0) return;

  const InitialStress& s0 = kStress;
  const auto& points = fault->points();
  ASSERT_EQ(values.size(), 4 * points.size());
  size_t checked = 0;
  double worst = 0.0;
  for (size_t k = 0; k < points.size(); ++k) {
    const auto& p = points[k].position;
    const bool onMain = std::abs(p[1]) < 1e-9 && p[0] < -1.0 && p[0] > -2999.0;
    const double along = std::hypot(p[0], p[1]);
    const bool onBend = p[0] > 1.0 && std::abs(std::atan2(p[1], p[0]) - kBend) < 1e-9 && along < 2499.0;
    if (!onMain && !onBend) continue;
    const double angle = onMain ? 0.0 : kBend;
    const double t[2] = {std::cos(angle), std::sin(angle)}, n[2] = {-t[1], t[0]};
    const auto traction = s0.traction(n[0], n[1]);
    const double tau0 = traction[0] * t[0] + traction[1] * t[1], sigmaN = traction[0] * n[0] + traction[1] * n[1];
    const double shear = values[4 * k + 2], normal = values[4 * k + 3];
    worst = std::max({worst, std::abs(shear - tau0) / std::abs(sigmaN), std::abs(normal - sigmaN) / std::abs(sigmaN)});
    ++checked;
  }
  std::cout << tag << ": " << checked << " points inside the two segments, worst relative difference " << worst
            << "\n";
  EXPECT_GT(checked, 20u);
  EXPECT_LT(worst, 1e-10);
}

}  // namespace

TEST(BentFaults, SplitNodesCarryTheResolvedPrestress) { expectResolvedPrestress("", false, "bent-split-nodes"); }
TEST(BentFaults, PenaltyCarriesTheResolvedPrestress) { expectResolvedPrestress("penalty", false, "bent-penalty"); }
TEST(BentFaults, ZoneInterfacesCarryTheResolvedPrestress) { expectResolvedPrestress("", true, "bent-zone"); }
