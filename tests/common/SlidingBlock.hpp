#pragma once
// The upper body of the block-sliding tests (the triangles above y = 0, sliding on a fault along it): its lumped
// nodal masses on rank 0's copy of the mesh, and its centre of mass along x, from which the tests get the
// friction the fault carries (applied load minus mass times acceleration).
#include "SceneText.hpp"

#include <vector>

namespace fracas::test {

struct UpperBody {
  std::vector<double> nodeMass;  // [kg/m], per mesh node
  double mass = 0.0;             // [kg/m]
};

inline UpperBody upperBody(driver::Scene& scene, double density) {
  const auto& nodes = scene.mesh().rootNodes();
  UpperBody body{std::vector<double>(nodes.size(), 0.0), 0.0};
  for (const auto& t : scene.mesh().rootTriangles()) {
    const auto &a = nodes[t[0]], &b = nodes[t[1]], &c = nodes[t[2]];
    if ((a[1] + b[1] + c[1]) / 3.0 <= 0.0) continue;
    const double area = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
    for (auto n : t) body.nodeMass[n] += density * area / 3.0;
    body.mass += density * area;
  }
  return body;
}

// Collective; meaningful on rank 0.
inline double centreX(driver::Scene& scene, const UpperBody& body) {
  const auto u = rootField(scene, "displacement");
  double x = 0.0;
  for (size_t i = 0; i < body.nodeMass.size(); ++i) x += body.nodeMass[i] * u[2 * i];
  return body.mass > 0.0 ? x / body.mass : 0.0;
}

}  // namespace fracas::test
