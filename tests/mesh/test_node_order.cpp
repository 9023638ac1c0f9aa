// The memory order of the mesh. Elements along a space-filling curve: the same triangles, each next to its
// neighbours in memory. Nodes by first use: the mesh is the same mesh (every triangle, boundary, line, tie and
// interface names the same points as before), and the nodes now come in the order the elements first use them.
#include "MeshTestSupport.hpp"
#include "fracas/mesh/DamageZoneSplit.hpp"
#include "fracas/mesh/MeshBuilder.hpp"
#include "fracas/mesh/MeshOrder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace fracas::test {
namespace {

// A structured mesh with a damage band around y = 1000 m (its node copies appended at the end of the node list)
// and a tie, as a fault split would add.
MeshData zoneMesh() {
  auto list = rectangleList("structured", 2000.0, 2000.0, 100.0);
  MeshData mesh = buildMesh(list, "");
  const DamageZone zone = splitDamageZone(mesh, [](double, double y) { return std::abs(y - 1000.0) < 300.0; });
  mesh.interfaces = zone.interfaces;
  mesh.tiedNodes.push_back({mesh.triangles.back()[0], mesh.triangles.front()[1]});
  mesh.lines["diagonal"].push_back({mesh.triangles[7][0], mesh.triangles[7][1]});
  return mesh;
}

Point at(const MeshData& m, long long v) { return m.nodes.at(v); }

TEST(NodeOrder, EveryListNamesTheSamePointsAndNodesComeInFirstUse) {
  const MeshData before = zoneMesh();
  MeshData after = before;
  renumberNodesByFirstUse(after);
  ASSERT_EQ(after.nodes.size(), before.nodes.size());
  ASSERT_EQ(after.triangles.size(), before.triangles.size());
  ASSERT_FALSE(before.interfaces.empty());
  long long next = 0;
  bool reordered = false;
  for (size_t t = 0; t < before.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(at(after, after.triangles[t][k]), at(before, before.triangles[t][k]));
      const long long v = after.triangles[t][k];
      EXPECT_LE(v, next) << "node " << v << " first used after node " << next - 1;
      if (v == next) ++next;
      reordered = reordered || v != before.triangles[t][k];
    }
  EXPECT_TRUE(reordered) << "the zone's copies should have moved forward";
  for (const auto& [name, edges] : before.boundaries)
    for (size_t e = 0; e < edges.size(); ++e)
      for (int k = 0; k < 2; ++k) EXPECT_EQ(at(after, after.boundaries.at(name)[e][k]), at(before, edges[e][k]));
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(at(after, after.lines.at("diagonal")[0][k]), at(before, before.lines.at("diagonal")[0][k]));
    EXPECT_EQ(at(after, after.tiedNodes[0][k]), at(before, before.tiedNodes[0][k]));
  }
  for (size_t i = 0; i < before.interfaces.size(); ++i)
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(at(after, after.interfaces[i].nodesA[k]), at(before, before.interfaces[i].nodesA[k]));
      EXPECT_EQ(at(after, after.interfaces[i].nodesB[k]), at(before, before.interfaces[i].nodesB[k]));
      // The copies stay distinct nodes: the two sides of an interface are never merged.
      EXPECT_NE(after.interfaces[i].nodesA[k], after.interfaces[i].nodesB[k]);
    }
}

MeshData generated() {
  auto list = rectangleList("generate", 10000.0, 10000.0, 200.0);
  return buildMesh(list, "");
}

// Mean distance between the centroids of consecutive triangles, over the mean edge length.
double stride(const MeshData& m) {
  double step = 0.0, edge = 0.0;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    if (t > 0) step += distance(centroid(m, t), centroid(m, t - 1));
    const auto& a = m.nodes[m.triangles[t][0]];
    const auto& b = m.nodes[m.triangles[t][1]];
    edge += std::hypot(a[0] - b[0], a[1] - b[1]);
  }
  return (step / (m.triangles.size() - 1)) / (edge / m.triangles.size());
}

TEST(ElementOrder, TheSameTrianglesEachNextToItsNeighbours) {
  MeshData mesh = generated();  // buildMesh orders a generated mesh already
  auto sorted = [](std::vector<std::array<long long, 3>> t) {
    std::sort(t.begin(), t.end());
    return t;
  };
  const auto before = mesh.triangles;
  std::reverse(mesh.triangles.begin(), mesh.triangles.end());
  orderElementsAlongCurve(mesh);
  EXPECT_EQ(sorted(mesh.triangles), sorted(before)) << "the same triangles, orientation kept";
  EXPECT_EQ(mesh.triangles, before) << "the order depends on the triangles, not on the order they came in";
  // A Morton curve jumps only at the borders of its quadrants: consecutive triangles lie about an edge apart.
  // (A random order of this 10 km square would put them 5 km = 25 edges apart.)
  EXPECT_LT(stride(mesh), 2.0);
}

// The share of the first half of the order whose centroids lie beyond the middle of axis c.
double firstHalfBeyondMiddle(const MeshData& m, int c) {
  double low = 1e300, high = -1e300;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    low = std::min(low, centroid(m, t)[c]);
    high = std::max(high, centroid(m, t)[c]);
  }
  const size_t half = m.triangles.size() / 2;
  size_t beyond = 0;
  for (size_t t = 0; t < half; ++t) beyond += centroid(m, t)[c] > 0.5 * (low + high);
  return static_cast<double>(beyond) / static_cast<double>(half);
}

// The curve's first cut crosses the axis along which the elements spread: a thread's half of the order is the
// compact half, on one side of the short cut, whichever way the domain lies.
TEST(ElementOrder, TheFirstCutCrossesTheLongerAxis) {
  auto wide = rectangleList("generate", 10000.0, 4000.0, 200.0);
  auto tall = rectangleList("generate", 4000.0, 10000.0, 200.0);
  const MeshData across = buildMesh(wide, ""), up = buildMesh(tall, "");
  EXPECT_LT(firstHalfBeyondMiddle(across, 0), 0.02);
  EXPECT_GT(firstHalfBeyondMiddle(across, 1), 0.3) << "the first half of a wide domain spans its height";
  EXPECT_LT(firstHalfBeyondMiddle(up, 1), 0.02);
  EXPECT_GT(firstHalfBeyondMiddle(up, 0), 0.3) << "the first half of a tall domain spans its width";
}

}  // namespace
}  // namespace fracas::test
