// Mesh realizations: a realization moves the nodes off the boundaries and lines, so it is another mesh with the
// same faults and sides, and its triangles stay valid; the same seed gives the same mesh, another seed another.
#include "MeshTestSupport.hpp"
#include "fracas/mesh/MeshBuilder.hpp"
#include "fracas/mesh/MeshQuality.hpp"

#include <gtest/gtest.h>

#include <set>

namespace fracas::test {
namespace {

MeshData realization(int seed) {
  auto list = rectangleList("generate", 6000.0, 4000.0, 400.0);
  list.set("Fine element size", 100.0);
  list.set("Realization", seed);
  addLine(list, "fault", {{1000, 2000}, {3000, 2300}, {5000, 2000}});
  return buildMesh(list, "");
}

// The points of a named edge set, as coordinates.
std::set<std::array<double, 2>> points(const MeshData& m, const std::vector<Edge>& edges) {
  std::set<std::array<double, 2>> out;
  for (const auto& e : edges)
    for (long long v : e) out.insert(m.nodes[v]);
  return out;
}

TEST(MeshRealization, OtherNodesSameFaultAndSidesValidTriangles) {
  const MeshData plain = realization(0), one = realization(1), again = realization(1), two = realization(2);
  ASSERT_EQ(one.nodes.size(), plain.nodes.size());
  ASSERT_EQ(two.nodes.size(), plain.nodes.size());
  EXPECT_EQ(one.nodes, again.nodes) << "a seed gives one mesh";
  EXPECT_EQ(points(one, one.lines.at("fault")), points(plain, plain.lines.at("fault")));
  EXPECT_EQ(points(two, two.lines.at("fault")), points(plain, plain.lines.at("fault")));
  for (const auto& [name, edges] : plain.boundaries)
    EXPECT_EQ(points(one, one.boundaries.at(name)), points(plain, edges)) << name;
  // Every node that is off the lines and sides moved in realization 1, and differently in realization 2.
  std::set<std::array<double, 2>> plainNodes(plain.nodes.begin(), plain.nodes.end());
  size_t moved = 0, same = 0;
  for (size_t v = 0; v < one.nodes.size(); ++v) {
    moved += plainNodes.count(one.nodes[v]) == 0;
    same += one.nodes[v] == two.nodes[v];
  }
  const size_t fixedNodes = points(plain, plain.lines.at("fault")).size() + [&] {
    std::set<std::array<double, 2>> sides;
    for (const auto& [name, edges] : plain.boundaries)
      for (const auto& p : points(plain, edges)) sides.insert(p);
    return sides.size();
  }();
  EXPECT_GT(moved, 0.9 * (plain.nodes.size() - fixedNodes)) << "of " << plain.nodes.size() - fixedNodes << " free";
  EXPECT_LT(same, fixedNodes + 0.1 * plain.nodes.size());
  // Still a mesh: buildMesh checked every triangle's orientation; the quality drops, but not to slivers.
  const MeshQuality q0 = checkMesh(plain), q1 = checkMesh(one);
  EXPECT_GT(q1.minQuality, 0.5 * q0.minQuality);
}

TEST(MeshRealization, OnlyForGeneratedMeshes) {
  auto list = rectangleList("structured", 1000.0, 1000.0, 100.0);
  list.set("Realization", 3);
  EXPECT_THROW(buildMesh(list, ""), InputError);
}

}  // namespace
}  // namespace fracas::test
