// The penalty fault (Method = penalty): a prestressed fault stays at rest, a block slid by more than three
// elements over the fault carries f_d times its normal load once weakened, and the quick S = 1.0 rupture arrives at
// +-10 R0 when the split-node method says it does.
#include "SceneText.hpp"
#include "SlidingBlock.hpp"
#include "fracas/faults/PenaltyFault.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

using namespace fracas;

namespace {

std::string param(const std::string& name, double value) {
  std::ostringstream out;
  out.precision(12);
  out << "<Parameter name=\"" << name << "\" type=\"double\" value=\"" << value << "\"/>\n";
  return out.str();
}

std::string text(const std::string& name, const std::string& value) {
  return "<Parameter name=\"" + name + "\" type=\"string\" value=\"" + value + "\"/>\n";
}

std::string list(const std::string& name, const std::string& body) {
  return "<ParameterList name=\"" + name + "\">\n" + body + "</ParameterList>\n";
}

std::string generatedMesh(double xmin, double xmax, double ymin, double ymax, double size, double fine,
                          double growth, const std::string& points) {
  return list("Mesh", text("Source", "generate") + param("x min", xmin) + param("x max", xmax) +
                          param("y min", ymin) + param("y max", ymax) + param("Element size", size) +
                          param("Fine element size", fine) + param("Growth distance", growth) +
                          list("Lines", list("fault", "<Parameter name=\"Points\" type=\"Array(double)\" value=\"{" +
                                                          points + "}\"/>\n")));
}

std::string absorbingSides() {
  std::string s;
  for (const char* side : {"left", "right", "bottom", "top"}) s += list(side, text("Type", "absorbing"));
  return list("Boundaries", s);
}

const faults::PenaltyFault& penaltyFault(driver::Scene& scene) {
  for (const auto& m : scene.integrator().modules())
    if (auto* f = dynamic_cast<const faults::PenaltyFault*>(m.get())) return *f;
  throw std::logic_error("the scene has no penalty fault");
}

bool isRoot() { return Tpetra::getDefaultComm()->getRank() == 0; }

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

TEST(PenaltyFault, PrestressedFaultWithoutNucleationStaysAtRest) {
  // A bent fault with interior tips (the reference tractions must balance the element prestress at the kink
  // too) under the 2 km depth stress, absorbing sides.
  auto scene = test::sceneFromText(
      generatedMesh(-3000, 3000, -2000, 2000, 400, 200, 600, "-2000, 0, 0, 0, 2000, 400") +
          list("Initial Stress", text("Type", "depth") + param("Depth", 2000) + param("S ratio", 1.0)) +
          list("Faults", list("fault", text("Method", "penalty"))) + absorbingSides() +
          list("Time", param("End time", 1e9)),
      "penalty-rest");
  auto& integrator = scene->integrator();
  const auto limit = integrator.stableTimeStep();
  if (isRoot()) std::cout << "stable dt " << limit.dt << " s: " << limit.reason << "\n";
  EXPECT_NE(limit.reason.find("penalty fault"), std::string::npos) << "the penalty should set the time step";
  const double peak = test::peakSpeedOver(*scene, 2000);
  if (isRoot()) std::cout << "peak speed over 2000 steps " << peak << " m/s\n";
  EXPECT_LT(peak, 1e-6);
  EXPECT_TRUE(integrator.allFinite());
}

TEST(PenaltyFault, SlidingBlockCarriesDynamicFrictionTimesNormalLoad) {
  // The upper half of a 1000 m x 300 m domain slides on a fault across it (ends on the outer boundary, split)
  // for more than three element lengths (h = 50 m): prestress sigma_yy = -10 MPa, sigma_xy = 2 MPa, and the top
  // traction adds 0.2 MPa: 2.2 MPa against f_s N = 2.1 MPa, then f_d N = 2 MPa once D_c = 1 m has slipped. The
  // bottom is fixed, the sides carry sigma0 . n. A small excess keeps the start gentle, and light stiffness
  // damping (beta = 3 ms: 5 % of critical at 5 Hz) keeps the undamped block from ringing: friction pumps its
  // vibrations (split nodes show it too in this geometry), and under a penalty 1000 E stiff they end in rattling
  // on the fault. The damping does not act on the rigid sliding.
  const double L = 1000, H = 150, h = 50, syy = -10e6, sxy = 2e6, extra = 0.2e6, fd = 0.2, rho = 2700;
  auto scene = test::sceneFromText(
      generatedMesh(0, L, -H, H, h, h, 3 * h, "0, 0, " + std::to_string(L) + ", 0") +
          list("Initial Stress", text("Type", "tensor") + param("Syy", syy) + param("Sxy", sxy)) +
          list("Faults", list("fault", text("Method", "penalty") + param("Static friction", 0.21) +
                                           param("Dynamic friction", fd) + param("Dc", 1.0))) +
          list("Boundaries", list("bottom", text("Type", "fixed")) +
                                 list("top", text("Type", "traction") + param("Traction x", extra))) +
          list("Elasticity", param("Stiffness damping", 3e-3)) + list("Time", param("End time", 27.0)),
      "penalty-slide");
  auto& integrator = scene->integrator();
  integrator.initialize();

  // The upper body (triangles above the fault), on rank 0.
  const auto& nodes = scene->mesh().rootNodes();
  const test::UpperBody body = test::upperBody(*scene, rho);
  auto centre = [&]() { return test::centreX(*scene, body); };
  // The centre of mass of the upper body at three equally spaced times after weakening:
  // a = (x2 - 2 x1 + x0) / tau^2, its friction = applied - M a (the side loads sigma0 . n cancel in x).
  const long steps = scene->numSteps(), first = steps / 5, span = (steps - first) / 2;
  std::vector<double> x;
  const auto start = std::chrono::steady_clock::now();
  for (long s = 1; s <= first + 2 * span; ++s) {
    integrator.step();
    if (s == first || s == first + span || s == first + 2 * span) x.push_back(centre());
  }
  const double wall = seconds(start);
  const double tau = span * integrator.timeStep();
  const double acceleration = (x[2] - 2.0 * x[1] + x[0]) / (tau * tau);
  const double friction = (sxy + extra) * L - body.mass * acceleration, expected = fd * -syy * L;

  // The fault's own account at the end: sum of shear over sum of normal traction on the plus nodes.
  const auto all = scene->mesh().gatherToRoot(Location::Node, 5,
                                              penaltyFault(*scene).ownedDiagnostics(integrator.currentState()));
  if (isRoot()) {
    double shear = 0.0, normal = 0.0, slipMin = INFINITY;
    for (size_t i = 0; i < all.size() / 5; ++i) {
      if (all[5 * i] == 0.0) continue;  // not a plus node
      shear += all[5 * i + 2];
      normal += all[5 * i + 3];
      if (std::abs(nodes[i][0] - 0.5 * L) < 0.25 * L) slipMin = std::min(slipMin, all[5 * i]);
    }
    std::cout << "dt " << integrator.timeStep() << " s, " << integrator.stepCount() << " steps in " << wall
              << " s; slip (middle half) >= " << slipMin << " m = " << slipMin / h << " elements\n"
              << "friction from the block's motion " << friction << " N/m, f_d N = " << expected << " N/m (ratio "
              << friction / expected << "); fault shear / normal traction " << shear / -normal << "\n";
    EXPECT_GT(slipMin, 3 * h);
    EXPECT_NEAR(friction / expected, 1.0, 0.01);
    EXPECT_NEAR(shear / -normal, fd, 0.01 * fd);
  }
  EXPECT_TRUE(integrator.allFinite());
}

namespace {

// input/planar_s1.0_quick.xml as it is in the source tree (found from this file's path), with the fault method
// and the end time replaced, built as a scene.
std::unique_ptr<driver::Scene> quickScene(const std::string& method, double endTime, const std::string& tag) {
  const auto root = std::filesystem::path(__FILE__).parent_path().parent_path().parent_path();
  std::ifstream in(root / "input" / "planar_s1.0_quick.xml");
  std::string scene((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::regex end("(<Parameter name=\"End time\" type=\"double\" value=\")[^\"]*\"");
  const size_t faults = scene.find("<ParameterList name=\"Faults\">");
  const size_t fault = scene.find("<ParameterList name=\"fault\">", faults);
  if (!std::regex_search(scene, end) || faults == std::string::npos || fault == std::string::npos)
    throw std::runtime_error("input/planar_s1.0_quick.xml has no Faults->fault or End time to replace");
  scene.insert(fault + std::string("<ParameterList name=\"fault\">").size(),
               "\n" + text("Method", method));
  scene = std::regex_replace(scene, end, "$01" + std::to_string(endTime) + "\"");
  auto comm = Tpetra::getDefaultComm();
  const std::string path = test::tempDirectory(tag) + "/scene.xml";
  if (comm->getRank() == 0) std::ofstream(path) << scene;
  comm->barrier();
  static const auto modules = driver::builtinModules();
  return std::make_unique<driver::Scene>(path, modules, comm);
}

// Rupture time at x on the fault (y = 0), linear between the plus nodes that ruptured; -1 if not reached.
// Collective; meaningful on rank 0.
double ruptureTimeAt(driver::Scene& scene, double x) {
  const auto t = test::rootField(scene, "fault fault rupture time");
  const auto& nodes = scene.mesh().rootNodes();
  std::vector<std::pair<double, double>> points;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] > 0.0 && std::abs(nodes[i][1]) < 1e-6) points.push_back({nodes[i][0], t[i]});
  std::sort(points.begin(), points.end());
  for (size_t k = 0; k + 1 < points.size(); ++k)
    if (points[k].first <= x && x <= points[k + 1].first)
      return points[k].second + (x - points[k].first) / (points[k + 1].first - points[k].first) *
                                    (points[k + 1].second - points[k].second);
  return -1.0;
}

}  // namespace

TEST(PenaltyFault, QuickPlanarRuptureTimesMatchSplitNodes) {
  // The quick scene as it is (40 x 20 km, ds = 230 m on the fault, R0 / ds = 5.2), run to 6.5 s instead of 7 s:
  // the rupture passes +-10 R0 at about 5.7 s.
  const double r0 = 1194.0, endTime = 6.5;
  double times[2][2] = {};
  const char* methods[] = {"split nodes", "penalty"};
  for (int m = 0; m < 2; ++m) {
    auto scene = quickScene(methods[m], endTime, std::string("penalty-quick-") + (m ? "p" : "s"));
    auto& integrator = scene->integrator();
    integrator.initialize();
    const auto start = std::chrono::steady_clock::now();
    while (integrator.stepCount() < scene->numSteps()) integrator.step();
    const double wall = seconds(start);
    for (int side = 0; side < 2; ++side) times[m][side] = ruptureTimeAt(*scene, (side ? 10.0 : -10.0) * r0);
    if (isRoot())
      std::cout << methods[m] << ": dt " << integrator.timeStep() << " s (stable "
                << scene->stableLimit().dt << " s), " << integrator.stepCount() << " steps, " << wall
                << " s wall; rupture at -10 R0 " << times[m][0] << " s, +10 R0 " << times[m][1] << " s\n";
    if (m == 1) {
      // No rattling on the fault: the normal traction stays near sigma_n = -33.3 MPa.
      const auto all = scene->mesh().gatherToRoot(Location::Node, 5,
                                                  penaltyFault(*scene).ownedDiagnostics(integrator.currentState()));
      double low = 0.0, high = -INFINITY;
      for (size_t i = 0; i < all.size() / 5; ++i)
        if (all[5 * i] != 0.0) low = std::min(low, all[5 * i + 3]), high = std::max(high, all[5 * i + 3]);
      if (isRoot()) {
        std::cout << "penalty normal traction at the end " << low / 1e6 << " .. " << high / 1e6 << " MPa\n";
        // Within 5 % of sigma_n at every paired node (measured -33.95 .. -32.77 MPa).
        EXPECT_LT(high, -0.95 * 33.32e6);
        EXPECT_GT(low, -1.05 * 33.32e6);
      }
    }
  }
  if (isRoot())
    for (int side = 0; side < 2; ++side) {
      ASSERT_GT(times[0][side], 0.0) << "the split-node rupture did not reach 10 R0";
      ASSERT_GT(times[1][side], 0.0) << "the penalty rupture did not reach 10 R0";
      EXPECT_NEAR(times[1][side] / times[0][side], 1.0, 0.02);
    }
}

TEST(PenaltyFault, CheckpointedStateResumesBitwise) {
  // Mid-rupture (nodes sliding, pairings moved), save every checkpoint field, restore them into a fresh scene and
  // go on: the fault's registered state (facing segment, stick point, slip path, friction work, rupture time)
  // must be all that the continuation needs.
  const long stop = 3000, end = 4000;
  auto run = [&](const std::vector<std::vector<double>>* restore, std::vector<std::vector<double>>* save) {
    auto scene = quickScene("penalty", 6.5, "penalty-restart");
    auto& integrator = scene->integrator();
    integrator.initialize();
    std::vector<const FieldEntry*> fields;
    for (const auto& f : scene->registry().fields())
      if (f.checkpoint && f.write) fields.push_back(&f);
    if (restore) {
      for (size_t k = 0; k < fields.size(); ++k) fields[k]->write((*restore)[k]);
      integrator.restored();
    }
    while (integrator.stepCount() < end) {
      integrator.step();
      if (save && integrator.stepCount() == stop)
        for (const auto* f : fields) {
          save->emplace_back();
          f->read(save->back());
        }
    }
    std::vector<double> state;
    for (const char* name : {"displacement", "velocity", "fault fault stick point", "fault fault slip path"}) {
      std::vector<double> values;
      scene->registry().find(name)->read(values);
      state.insert(state.end(), values.begin(), values.end());
    }
    return state;
  };
  std::vector<std::vector<double>> saved;
  const auto straight = run(nullptr, &saved);
  const auto resumed = run(&saved, nullptr);
  ASSERT_EQ(straight.size(), resumed.size());
  size_t differ = 0;
  for (size_t i = 0; i < straight.size(); ++i) differ += straight[i] != resumed[i];
  EXPECT_EQ(differ, 0u) << "of " << straight.size() << " values";
}
