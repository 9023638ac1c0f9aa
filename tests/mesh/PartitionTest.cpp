// partitionElements: every element in a part, no part empty, balanced, repeatable; a damage zone (elements
// without shared nodes, joined by interfaces) is cut along a line, not scattered.
#include "MeshTestSupport.hpp"
#include "fracas/mesh/DamageZoneSplit.hpp"
#include "fracas/mesh/MeshBuilder.hpp"
#include "fracas/mesh/Partition.hpp"

#include <gtest/gtest.h>

namespace fracas::test {
namespace {

MeshData gridMesh() {
  auto list = rectangleList("structured", 3.0, 2.0, 0.05);  // 60 x 40 cells, 4800 triangles
  return buildMesh(list, "");
}

TEST(Partition, PartsAreNonEmptyBalancedAndRepeatable) {
  const MeshData mesh = gridMesh();
  for (int parts : {2, 4}) {
    const std::vector<int> part = partitionElements(mesh, parts);
    ASSERT_EQ(part.size(), mesh.triangles.size());
    std::vector<long long> sizes(parts, 0);
    for (int p : part) {
      ASSERT_GE(p, 0);
      ASSERT_LT(p, parts);
      ++sizes[p];
    }
    const double mean = static_cast<double>(mesh.triangles.size()) / parts;
    for (int p = 0; p < parts; ++p) {
      EXPECT_GT(sizes[p], 0) << "part " << p;
      EXPECT_LT(std::abs(sizes[p] - mean), 0.2 * mean) << "part " << p << " of " << parts;
    }
    EXPECT_EQ(partitionElements(mesh, parts), part) << "same mesh, same partition";
  }
}

TEST(Partition, GeneratedMeshIsBalancedToo) {
  auto list = rectangleList("generate", 10.0, 10.0, 0.5);
  list.set("Fine element size", 0.1);
  addLine(list, "f", {{2.0, 5.0}, {8.0, 5.0}});
  const MeshData mesh = buildMesh(list, "");
  const std::vector<int> part = partitionElements(mesh, 4);
  std::vector<long long> sizes(4, 0);
  for (int p : part) ++sizes.at(p);
  for (long long s : sizes) EXPECT_LT(std::abs(s - mesh.triangles.size() / 4.0), 0.2 * mesh.triangles.size() / 4.0);
}

TEST(Partition, DamageZoneIsCutAlongALine) {
  // 60 x 40 cells, every inner edge an interface (7 100): a straight cut crosses 40 to 60 cells, about a hundred
  // interfaces; a partition blind to the interfaces cuts thousands.
  MeshData mesh = gridMesh();
  mesh.interfaces = splitDamageZone(mesh, [](double, double) { return true; }).interfaces;
  ASSERT_GT(mesh.interfaces.size(), 7000u);
  for (int parts : {2, 4}) {
    const std::vector<int> part = partitionElements(mesh, parts);
    size_t cut = 0;
    for (const auto& edge : mesh.interfaces) cut += part[edge.elementA] != part[edge.elementB];
    EXPECT_LT(cut, 150u * (parts - 1)) << parts << " parts";
    std::vector<long long> work(parts, 0);
    for (const auto& edge : mesh.interfaces) ++work[part[edge.elementA]];
    for (long long w : work) EXPECT_LT(std::abs(w - static_cast<double>(mesh.interfaces.size()) / parts), 0.1 * mesh.interfaces.size() / parts);
  }
}

TEST(Partition, OnePartNeedsNoMetis) {
  const MeshData mesh = gridMesh();
  EXPECT_EQ(partitionElements(mesh, 1), std::vector<int>(mesh.triangles.size(), 0));
}

TEST(Partition, MorePartsThanElementsIsAnInputError) {
  MeshData mesh;
  mesh.nodes = {{0, 0}, {1, 0}, {0, 1}};
  mesh.triangles = {{0, 1, 2}};
  EXPECT_THROW(partitionElements(mesh, 2), InputError);
}

}  // namespace
}  // namespace fracas::test
