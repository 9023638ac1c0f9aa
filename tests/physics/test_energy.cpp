// Energy: an undamped body with free boundaries conserves its energy (central differences are symplectic, so
// the energy oscillates by O(dt^2) but does not drift), and absorbing boundaries let a wave out of the domain.
#include "SceneText.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using namespace fracas;

namespace {

double storedEnergy(const EnergyLedger& e) { return e.value("kinetic") + e.value("strain"); }

std::string boundaries(const std::string& type) {
  std::string s = "<ParameterList name=\"Boundaries\">";
  for (const char* side : {"left", "right", "bottom", "top"})
    s += std::string("<ParameterList name=\"") + side + "\"><Parameter name=\"Type\" type=\"string\" value=\"" + type +
         "\"/></ParameterList>";
  return s + "</ParameterList>";
}

std::string radialPulse(double x, double y, double width, double amplitude) {
  return "<ParameterList name=\"Initial Pulse\"><Parameter name=\"Center x\" type=\"double\" value=\"" +
         std::to_string(x) + "\"/><Parameter name=\"Center y\" type=\"double\" value=\"" + std::to_string(y) +
         "\"/><Parameter name=\"Width\" type=\"double\" value=\"" + std::to_string(width) +
         "\"/><Parameter name=\"Amplitude x\" type=\"double\" value=\"" + std::to_string(amplitude) +
         "\"/><Parameter name=\"Amplitude y\" type=\"double\" value=\"" + std::to_string(0.5 * amplitude) +
         "\"/></ParameterList>";
}

std::string timeSettings(double endTime, double safety) {
  return "<ParameterList name=\"Time\"><Parameter name=\"End time\" type=\"double\" value=\"" +
         std::to_string(endTime) + "\"/><Parameter name=\"Safety factor\" type=\"double\" value=\"" +
         std::to_string(safety) + "\"/></ParameterList>";
}

}  // namespace

TEST(Energy, UndampedFreeBodyDoesNotDriftOverTenThousandSteps) {
  // 2 km square, 100 m cells; the pulse bounces off the free sides for 10^4 steps. At 0.2 of the stable step
  // the O(dt^2) oscillation is small enough for the window means to resolve a drift of 1e-6.
  auto scene = test::sceneFromText(test::rectangle(0, 2000, 0, 2000, 100, "generate") +
                                          radialPulse(800, 1100, 300, 0.01) + boundaries("free") +
                                          timeSettings(1e9, 0.2),
                                      "drift");
  auto& integrator = scene->integrator();
  integrator.initialize();
  const double initial = storedEnergy(integrator.energy());
  const int steps = 10000, window = 2000;
  std::vector<double> energy;
  for (int s = 0; s < steps; ++s) {
    integrator.step();
    energy.push_back(storedEnergy(integrator.energy()));
  }
  // Drift: the change of the mean over the first and the last window (the bounded O(dt^2) oscillation of the
  // synchronous energy averages out, a secular drift does not).
  const double first = std::accumulate(energy.begin(), energy.begin() + window, 0.0) / window;
  const double last = std::accumulate(energy.end() - window, energy.end(), 0.0) / window;
  const double drift = std::abs(last - first) / initial;
  double oscillation = 0.0;
  for (double e : energy) oscillation = std::max(oscillation, std::abs(e - initial) / initial);
  std::cout << "relative drift " << drift << ", largest excursion " << oscillation << "\n";
  EXPECT_LT(drift, 1e-6);
  EXPECT_LT(oscillation, 1e-2) << "the energy is not even bounded";
}

TEST(Energy, AbsorbingBoundariesReflectAtLeastNinetyPercentLessThanFreeOnes) {
  // 8 km square, pulse in the middle. By t = 2.2 s the P wave has crossed the boundary and come back 3 km
  // and the S wave has reached the boundary and returned 3.3 km: what is left in the domain was reflected.
  auto remaining = [](const std::string& type) {
    auto scene = test::sceneFromText(test::rectangle(-4000, 4000, -4000, 4000, 100, "generate") +
                                            radialPulse(0, 0, 300, 0.01) + boundaries(type) +
                                            timeSettings(2.2, 0.7),
                                        "absorb-" + type);
    auto& integrator = scene->integrator();
    integrator.initialize();
    const double initial = storedEnergy(integrator.energy());
    while (integrator.stepCount() < scene->numSteps()) integrator.step();
    const auto e = integrator.energy();
    return std::pair{storedEnergy(e) / initial, e.value("absorbed at boundaries") / initial};
  };
  const auto [free, nothing] = remaining("free");
  const auto [absorbing, absorbed] = remaining("absorbing");
  std::cout << "energy left: free " << free << ", absorbing " << absorbing << " (absorbed " << absorbed << ")\n";
  EXPECT_NEAR(free, 1.0, 1e-2);  // conserved, up to the O(dt^2) oscillation of the synchronous energy
  EXPECT_LT(absorbing, 0.1 * free);
  // What left the domain was counted as absorbed: the balance closes (to the same O(dt^2) oscillation).
  EXPECT_NEAR(absorbing + absorbed, 1.0, 0.02);
}
