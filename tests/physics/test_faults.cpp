// Faults by the traction-at-split-nodes method against independent expectations: a prestressed fault with
// nothing to set it off stays at rest, and a static crack with a uniform stress drop has the slip of the
// plane-strain elastic solution 2 (1 - nu) dtau / mu sqrt(a^2 - x^2).
#include "SceneText.hpp"
#include "fracas/faults/SplitNodeFault.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fracas;

namespace {

std::string faultScene(double halfDomain, double coarse, double fine, double growth, const std::string& points,
                       const std::string& stress, const std::string& fault, const std::string& extra) {
  auto d = [](const char* name, double v) {
    return std::string("<Parameter name=\"") + name + "\" type=\"double\" value=\"" + std::to_string(v) + "\"/>";
  };
  return "<ParameterList name=\"Mesh\">" + d("x min", -halfDomain) + d("x max", halfDomain) +
         d("y min", -halfDomain) + d("y max", halfDomain) + d("Element size", coarse) + d("Fine element size", fine) +
         d("Growth distance", growth) + "<ParameterList name=\"Lines\"><ParameterList name=\"fault\">"
         "<Parameter name=\"Points\" type=\"Array(double)\" value=\"{" + points + "}\"/></ParameterList></ParameterList>"
         "</ParameterList>" + stress + "<ParameterList name=\"Faults\"><ParameterList name=\"fault\">" + fault +
         "</ParameterList></ParameterList>" + extra;
}

// Slip along the fault (x, slip) on rank 0, in fault order.
std::vector<std::pair<double, double>> faultSlip(driver::Scene& scene) {
  for (const auto& m : scene.integrator().modules())
    if (auto* fault = dynamic_cast<const faults::FaultModule*>(m.get())) {
      const auto owned = fault->ownedDiagnostics(scene.integrator().currentState());
      const auto all = scene.mesh().gatherToRoot(Location::Node, faults::FaultModule::diagnosticColumns, owned);
      std::vector<std::pair<double, double>> slip;
      const auto& nodes = scene.mesh().rootNodes();
      for (size_t i = 0; i < nodes.size(); ++i)
        if (all[5 * i + 1] != 0.0 || all[5 * i] != 0.0 || all[5 * i + 3] != 0.0)  // plus nodes carry values
          slip.push_back({nodes[i][0], all[5 * i]});
      std::sort(slip.begin(), slip.end());
      return slip;
    }
  return {};
}

}  // namespace

TEST(Faults, PrestressedFaultWithoutNucleationStaysAtRest) {
  auto scene = test::sceneFromText(
      faultScene(6000, 600, 200, 2000, "-4000, 0, 4000, 0",
                 "<ParameterList name=\"Initial Stress\"><Parameter name=\"Type\" type=\"string\" value=\"depth\"/>"
                 "<Parameter name=\"S ratio\" type=\"double\" value=\"0.7\"/></ParameterList>",
                 "", "<ParameterList name=\"Time\"><Parameter name=\"End time\" type=\"double\" value=\"1e9\"/>"
                     "</ParameterList>"),
      "fault-at-rest");
  const double peak = test::peakSpeedOver(*scene, 5000);
  std::cout << "peak particle velocity " << peak << " m/s\n";
  EXPECT_LT(peak, 1e-6);
}

TEST(Faults, StaticCrackSlipMatchesTheElasticSolution) {
  // A crack of half-length a = 1012.5 m whose friction drops from tau0/sigma_n = 0.4 to 0.36 (dtau = 2 MPa under
  // sigma_n = 50 MPa), locked elsewhere, in a 16 km square with fixed sides. The patch reaches half a segment
  // (ds = 25 m) beyond the nodes at +-1000 m, so those nodes slip with their whole tributary length and the locked
  // ones start at +-1025 m. Heavy mass damping makes the relaxation quasi-static: with light damping the dynamic
  // overshoot of slip would be frozen in by friction.
  const double a = 1012.5, sigmaN = 50e6, tau0 = 20e6, dtau = 2e6;
  const double fd = (tau0 - dtau) / sigmaN;
  const std::string fault =
      "<Parameter name=\"Static friction\" type=\"double\" value=\"10\"/>"
      "<Parameter name=\"Dynamic friction\" type=\"double\" value=\"" + std::to_string(fd) + "\"/>"
      "<Parameter name=\"Dc\" type=\"double\" value=\"1e-6\"/>"
      "<ParameterList name=\"Nucleation\"><Parameter name=\"Length\" type=\"double\" value=\"2025\"/>"
      "<Parameter name=\"Shape\" type=\"string\" value=\"abrupt\"/>"
      "<Parameter name=\"Peak friction\" type=\"double\" value=\"" + std::to_string(fd) + "\"/></ParameterList>";
  std::string fixed = "<ParameterList name=\"Boundaries\">";
  for (const char* side : {"left", "right", "bottom", "top"})
    fixed += std::string("<ParameterList name=\"") + side +
             "\"><Parameter name=\"Type\" type=\"string\" value=\"fixed\"/></ParameterList>";
  fixed += "</ParameterList>";
  auto scene = test::sceneFromText(
      faultScene(8000, 800, 25, 3000, "-3000, 0, -1000, 0, 1000, 0, 3000, 0",
                 "<ParameterList name=\"Initial Stress\"><Parameter name=\"Sxx\" type=\"double\" value=\"-50e6\"/>"
                 "<Parameter name=\"Syy\" type=\"double\" value=\"-50e6\"/>"
                 "<Parameter name=\"Sxy\" type=\"double\" value=\"20e6\"/></ParameterList>",
                 fault,
                 fixed + "<ParameterList name=\"Elasticity\"><Parameter name=\"Mass damping\" type=\"double\" "
                         "value=\"20\"/></ParameterList><ParameterList name=\"Time\"><Parameter name=\"End time\" "
                         "type=\"double\" value=\"30\"/></ParameterList>"),
      "static-crack");
  auto& integrator = scene->integrator();
  integrator.initialize();
  while (integrator.stepCount() < scene->numSteps()) integrator.step();
  const auto slip = faultSlip(*scene);
  if (scene->mesh().rank() != 0) return;
  const Material material;
  const double scale = 2.0 * (1.0 - material.poissonsRatio) * dtau / material.shearModulus();
  auto slipAt = [&](double x) {
    for (size_t k = 0; k + 1 < slip.size(); ++k)
      if (slip[k].first <= x && x <= slip[k + 1].first) {
        const double w = (x - slip[k].first) / (slip[k + 1].first - slip[k].first);
        return (1 - w) * slip[k].second + w * slip[k + 1].second;
      }
    return std::nan("");
  };
  for (double x : {0.0, 0.5 * a, -0.5 * a, 0.8 * a}) {
    const double expected = scale * std::sqrt(a * a - x * x);
    std::cout << "x = " << x << " m: slip " << slipAt(x) << " m, elastic solution " << expected << " m\n";
    EXPECT_NEAR(slipAt(x), expected, (x == 0.0 ? 0.03 : 0.05) * expected);
  }
  EXPECT_LT(std::abs(slipAt(1.5 * a)), 1e-3 * scale * a) << "slip outside the crack";
}
