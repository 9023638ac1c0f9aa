// Plane P and S waves in a strip: their arrival speeds must be within 1% of c_p = 5773.5 m/s and
// c_s = 3333.3 m/s (docs/physics.md), measured between two receivers from the time of the pulse peak.
#include "SceneText.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fracas;

namespace {

// Runs a plane pulse along x (amplitude along `component`) in a 12 km x 400 m strip whose top and bottom hold
// the other component fixed (so the plane wave is exact), and returns the speed between x = 5 km and 9 km.
double measuredSpeed(int component, const std::string& tag) {
  const char* amplitude = component == 0 ? "Amplitude x" : "Amplitude y";
  const char* fixed = component == 0 ? "y" : "x";
  const std::string side = std::string("<ParameterList name=\"%s\"><Parameter name=\"Type\" type=\"string\" "
                                       "value=\"fixed\"/><Parameter name=\"Fixed components\" type=\"string\" "
                                       "value=\"") + fixed + "\"/></ParameterList>\n";
  auto sideNamed = [&](const std::string& name) {
    std::string s = side;
    s.replace(s.find("%s"), 2, name);
    return s;
  };
  auto scene = test::sceneFromText(
      test::rectangle(0, 12000, 0, 400, 20) +
          "<ParameterList name=\"Initial Pulse\"><Parameter name=\"Shape\" type=\"string\" value=\"plane x\"/>"
          "<Parameter name=\"Center x\" type=\"double\" value=\"3000\"/>"
          "<Parameter name=\"Width\" type=\"double\" value=\"200\"/>"
          "<Parameter name=\"" + std::string(amplitude) + "\" type=\"double\" value=\"0.001\"/></ParameterList>"
          "<ParameterList name=\"Boundaries\">" + sideNamed("top") + sideNamed("bottom") +
          "<ParameterList name=\"left\"><Parameter name=\"Type\" type=\"string\" value=\"absorbing\"/></ParameterList>"
          "<ParameterList name=\"right\"><Parameter name=\"Type\" type=\"string\" value=\"absorbing\"/></ParameterList>"
          "</ParameterList>"
          "<ParameterList name=\"Time\"><Parameter name=\"End time\" type=\"double\" value=\"2.0\"/>"
          "<Parameter name=\"Safety factor\" type=\"double\" value=\"0.5\"/></ParameterList>",
      tag);
  auto& integrator = scene->integrator();
  integrator.initialize();

  // Receivers: the nodes nearest to (5000, 200) and (9000, 200).
  const auto& nodes = scene->mesh().rootNodes();
  auto nearest = [&](double x, double y) {
    size_t best = 0;
    for (size_t i = 0; i < nodes.size(); ++i)
      if (std::hypot(nodes[i][0] - x, nodes[i][1] - y) < std::hypot(nodes[best][0] - x, nodes[best][1] - y)) best = i;
    return best;
  };
  const size_t r1 = nearest(5000, 200), r2 = nearest(9000, 200);
  const double d = nodes[r2][0] - nodes[r1][0];

  // Peak time of u_component at each receiver, refined by a parabola through the three samples around it.
  struct Peak {
    double best = -1, t = 0, previous = 0, beforePrevious = 0, tPrevious = 0;
    double refined = 0;
  } p1, p2;
  auto track = [&](Peak& p, double value, double t, double dt) {
    if (value > p.best) {
      p.best = value;
      p.t = t;
    }
    if (p.t == p.tPrevious && value < p.previous) {  // `previous` was the maximum: fit through its neighbours
      const double a = p.beforePrevious, b = p.previous, c = value;
      p.refined = p.tPrevious + 0.5 * dt * (a - c) / (a - 2 * b + c);
    }
    p.beforePrevious = p.previous;
    p.previous = value;
    p.tPrevious = t;
  };
  const double dt = integrator.timeStep();
  for (long s = 0; s < scene->numSteps(); ++s) {
    integrator.step();
    const auto u = test::rootField(*scene, "displacement");
    track(p1, u[2 * r1 + component], integrator.time(), dt);
    track(p2, u[2 * r2 + component], integrator.time(), dt);
  }
  return d / (p2.refined - p1.refined);
}

}  // namespace

TEST(Waves, PlanePWaveTravelsAtCp) {
  const double c = measuredSpeed(0, "pwave");
  EXPECT_NEAR(c, 5773.5, 0.01 * 5773.5);
  std::cout << "measured c_p = " << c << " m/s (expected 5773.5)\n";
}

TEST(Waves, PlaneSWaveTravelsAtCs) {
  const double c = measuredSpeed(1, "swave");
  EXPECT_NEAR(c, 3333.3, 0.01 * 3333.3);
  std::cout << "measured c_s = " << c << " m/s (expected 3333.3)\n";
}
