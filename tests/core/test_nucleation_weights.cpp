// The nucleation patch's weights: the weighted tributary lengths add up to the patch length exactly, wherever
// the nodes fall, and the patch centre is the projection of the given point on the fault.
#include "fracas/faults/NucleationWeights.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace fracas::faults {
namespace {

// Fault nodes along a line through `origin` in direction `angle`, at the given along-fault positions, each
// carrying half the distance to its neighbours and, at the ends, half the distance to a tip `tipGap` beyond.
std::vector<FaultNode> nodesAt(const std::vector<double>& along, double angle, double tipGap) {
  std::vector<FaultNode> nodes;
  const double c = std::cos(angle), s = std::sin(angle);
  for (size_t k = 0; k < along.size(); ++k) {
    const double left = k > 0 ? along[k] - along[k - 1] : tipGap;
    const double right = k + 1 < along.size() ? along[k + 1] - along[k] : tipGap;
    nodes.push_back({0, 0, {along[k] * c, along[k] * s}, along[k], {-s, c}, {c, s}, 0.5 * (left + right)});
  }
  return nodes;
}

double weightedLength(const std::vector<FaultNode>& nodes, const std::vector<double>& weights) {
  double sum = 0.0;
  for (size_t k = 0; k < nodes.size(); ++k) sum += weights[k] * nodes[k].length;
  return sum;
}

TEST(NucleationWeights, TheWeightedLengthIsThePatchLengthOnAnyMesh) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> along{100.0};
    while (along.back() < 5000.0) along.push_back(along.back() + 40.0 + 200.0 * unit(random));  // uneven spacing
    const auto nodes = nodesAt(along, 0.3, 70.0);
    for (const bool tapered : {false, true}) {
      NucleationPatch patch;
      patch.enabled = true;
      patch.tapered = tapered;
      patch.length = 500.0 + 1500.0 * unit(random);
      patch.taperWidth = 0.1 * patch.length + 300.0 * unit(random);
      const double centre = 1500.0 + 2000.0 * unit(random);
      const auto weights = nucleationWeights(nodes, patch, centre);
      EXPECT_NEAR(weightedLength(nodes, weights), patch.length, 1e-6 * patch.length)
          << (tapered ? "tapered" : "abrupt") << " patch of " << patch.length << " m at " << centre;
      for (double w : weights) EXPECT_TRUE(w >= 0.0 && w <= 1.0) << w;
    }
  }
}

TEST(NucleationWeights, AnAbruptPatchWeighsEachNodeByItsShareInside) {
  // Nodes every 100 m; a patch [375, 625] covers the node at 500 whole and a quarter of those at 400 and 600
  // (their stretches [350, 450] and [550, 650] reach 75 m into it).
  const auto nodes = nodesAt({100, 200, 300, 400, 500, 600, 700, 800}, 0.0, 100.0);
  NucleationPatch patch;
  patch.enabled = true;
  patch.tapered = false;
  patch.length = 250.0;
  const auto w = nucleationWeights(nodes, patch, 500.0);
  const std::vector<double> expected{0, 0, 0, 0.75, 1, 0.75, 0, 0};
  for (size_t k = 0; k < w.size(); ++k) EXPECT_DOUBLE_EQ(w[k], expected[k]) << "node " << k;
}

TEST(NucleationWeights, TheCentreIsTheProjectionOnTheFault) {
  const auto nodes = nodesAt({0, 100, 200, 300}, 0.5, 100.0);
  // 130 m along the fault, 40 m off it on the normal's side.
  const double x = 130.0 * std::cos(0.5) - 40.0 * std::sin(0.5), y = 130.0 * std::sin(0.5) + 40.0 * std::cos(0.5);
  const PointOnFault p = projectOnFault(nodes, x, y);
  EXPECT_NEAR(p.along, 130.0, 1e-9);
  EXPECT_NEAR(p.distance, 40.0, 1e-9);
}

}  // namespace
}  // namespace fracas::faults
