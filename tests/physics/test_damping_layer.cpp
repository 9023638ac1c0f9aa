// Stiffness damping in a layer along the mesh lines (Elasticity->Stiffness damping half width): elements whose
// centroid lies outside the layer dissipate no damping energy, elements inside do, and the stable step is set by
// the damped elements of the layer only (here it lies between the damped-everywhere and the undamped steps).
#include "SceneText.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace fracas;

namespace {

const double halfWidth = 300.0;

std::string layerScene(double beta, double width) {
  auto d = [](const char* name, double v) { return test::param(name, v); };
  return "<ParameterList name=\"Mesh\">" + d("x min", -2000) + d("x max", 2000) + d("y min", -1500) +
         d("y max", 1500) + d("Element size", 250) + d("Fine element size", 100) + d("Growth distance", 800) +
         "<ParameterList name=\"Lines\"><ParameterList name=\"fault\">"
         "<Parameter name=\"Points\" type=\"Array(double)\" value=\"{-1500, 0, 1500, 0}\"/></ParameterList>"
         "</ParameterList></ParameterList>" +
         test::list("Elasticity", d("Stiffness damping", beta) + d("Stiffness damping half width", width)) +
         test::list("Initial Pulse", d("Center x", 0) + d("Center y", 600) + d("Width", 1500) +
                                         d("Amplitude x", 0.01) + d("Amplitude y", 0.005)) +
         test::list("Time", d("End time", 1e9));
}

// Distance from the centroid of owned element k to the line y = 0, -1500 <= x <= 1500.
std::vector<double> ownedCentroidDistances(const driver::Scene& scene) {
  const auto& mesh = scene.mesh();
  const auto owned = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.ownedElements());
  const auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.elementNodes());
  const auto X = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), mesh.coordinates());
  std::vector<double> distance;
  for (size_t k = 0; k < owned.extent(0); ++k) {
    double c[2] = {0.0, 0.0};
    for (int a = 0; a < 3; ++a)
      for (int d = 0; d < 2; ++d) c[d] += X(nodes(owned(k), a), d) / 3.0;
    const double dx = std::max(0.0, std::abs(c[0]) - 1500.0);
    distance.push_back(std::hypot(dx, c[1]));
  }
  return distance;
}

}  // namespace

TEST(DampingLayer, ElementsOutsideTheLayerDissipateNothing) {
  const double beta = 2e-3;
  auto scene = test::sceneFromText(layerScene(beta, halfWidth), "damping-layer");
  auto& integrator = scene->integrator();
  integrator.initialize();
  for (int s = 0; s < 200; ++s) integrator.step();
  std::vector<double> dissipation;
  scene->registry().find("stiffness damping dissipation")->read(dissipation);
  const auto distance = ownedCentroidDistances(*scene);
  ASSERT_EQ(dissipation.size(), distance.size());
  int inside = 0, outside = 0, insideDissipating = 0;
  for (size_t k = 0; k < distance.size(); ++k) {
    // a hair off the layer's edge either way: the layer's own test of the same centroid decides there
    if (std::abs(distance[k] - halfWidth) < 1e-6) continue;
    if (distance[k] > halfWidth) {
      ++outside;
      EXPECT_EQ(dissipation[k], 0.0) << "element " << k << " at " << distance[k] << " m from the line";
    } else {
      ++inside;
      insideDissipating += dissipation[k] > 0.0;
    }
  }
  EXPECT_GT(outside, 0);
  EXPECT_GT(inside, 0);
  EXPECT_EQ(insideDissipating, inside);
  EXPECT_GT(integrator.energy().value("stiffness damping"), 0.0);

  // The step: shortened by the damping, but only as much as the layer's elements need.
  const double layerStep = integrator.stableTimeStep().dt;
  const double everywhere = test::sceneFromText(layerScene(beta, 0.0), "damping-everywhere")
                                ->integrator().stableTimeStep().dt;
  const double undamped = test::sceneFromText(layerScene(0.0, 0.0), "damping-none")->integrator().stableTimeStep().dt;
  std::cout << "stable step: undamped " << undamped << " s, layer " << layerStep << " s, everywhere " << everywhere
            << " s\n";
  EXPECT_LT(layerStep, undamped);
  EXPECT_LE(everywhere, layerStep);
}

TEST(DampingLayer, NeedsMeshLines) {
  const std::string scene = test::rectangle(0, 1000, 0, 1000, 100, "generate") +
                            test::list("Elasticity", test::param("Stiffness damping", 1e-3) +
                                                         test::param("Stiffness damping half width", 100));
  EXPECT_THROW(test::sceneFromText(scene, "damping-layer-no-lines"), InputError);
}
