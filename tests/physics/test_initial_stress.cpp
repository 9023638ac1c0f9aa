// The initial stress from depth against the oracle numbers of docs/physics.md, and the reference-state
// promise: a prestressed body with nothing to set it off stays at rest.
#include "SceneText.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fracas;

namespace {

// Principal stresses (most compressive first) of the in-plane tensor.
std::pair<double, double> principal(const InitialStress& s) {
  const double mean = 0.5 * (s.xx + s.yy), radius = std::hypot(0.5 * (s.xx - s.yy), s.xy);
  return {mean - radius, mean + radius};
}

}  // namespace

TEST(InitialStress, DepthTwoKilometresMatchesThePhysicsNotes) {
  // sigma_n 33.32, tau0 13.33 / 14.50, sigma_xx -17.93 / -16.57, sigma_1/2 -41.01/-10.24 and -41.69/-8.20 MPa.
  const struct {
    double s, tau, sxx, s1, s2;
  } cases[] = {{1.0, 13.33, -17.93, -41.01, -10.24}, {0.7, 14.50, -16.57, -41.69, -8.20}};
  for (const auto& c : cases) {
    const InitialStress s = stressFromDepth(2000.0, c.s, 60.0, 0.6, 0.2, 2700.0, 1000.0, 9.8);
    EXPECT_NEAR(s.yy / 1e6, -33.32, 0.005);
    EXPECT_NEAR(s.xy / 1e6, c.tau, 0.005);
    EXPECT_NEAR(s.xx / 1e6, c.sxx, 0.005);
    const auto [s1, s2] = principal(s);
    EXPECT_NEAR(s1 / 1e6, c.s1, 0.006);
    EXPECT_NEAR(s2 / 1e6, c.s2, 0.006);
    // sigma_1 makes psi = 60 degrees with the x axis; the formula gives the direction of sigma_2, 90 degrees off.
    const double sigma2Angle = 0.5 * std::atan2(2.0 * s.xy, s.xx - s.yy) * 180.0 / M_PI;
    EXPECT_NEAR(std::abs(sigma2Angle - 90.0), 60.0, 1e-9);
  }
}

TEST(InitialStress, PrestressedBodyWithNothingToSetItOffStaysAtRest) {
  const std::string scene =
      test::rectangle(-3000, 3000, -2000, 2000, 150, "generate") +
      "<ParameterList name=\"Initial Stress\"><Parameter name=\"Type\" type=\"string\" value=\"depth\"/>"
      "<Parameter name=\"Depth\" type=\"double\" value=\"10000\"/></ParameterList>"
      "<ParameterList name=\"Boundaries\"><ParameterList name=\"left\"><Parameter name=\"Type\" type=\"string\" "
      "value=\"absorbing\"/></ParameterList><ParameterList name=\"top\"><Parameter name=\"Type\" type=\"string\" "
      "value=\"traction\"/></ParameterList></ParameterList>"
      "<ParameterList name=\"Time\"><Parameter name=\"End time\" type=\"double\" value=\"1e9\"/></ParameterList>";
  auto s = test::sceneFromText(scene, "at-rest");
  const double peak = test::peakSpeedOver(*s, 5000);
  std::cout << "peak particle velocity " << peak << " m/s under a " << 1e-6 * 1700 * 9.8 * 1e4 << " MPa load\n";
  EXPECT_LT(peak, 1e-6);
}
