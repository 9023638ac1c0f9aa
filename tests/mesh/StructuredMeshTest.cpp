// Source = structured: counts, area, orientation, checkerboard diagonals and ordered boundaries.
#include "MeshTestSupport.hpp"
#include "fracas/mesh/MeshBuilder.hpp"

#include <gtest/gtest.h>

namespace fracas::test {
namespace {

TEST(StructuredMesh, CountsAreaAndOrientationMatchTheGrid) {
  auto list = rectangleList("structured", 3.0, 2.0, 0.5);  // 6 x 4 cells
  const MeshData mesh = buildMesh(list, "");
  EXPECT_EQ(mesh.triangles.size(), 2u * 6 * 4);
  EXPECT_EQ(mesh.nodes.size(), 7u * 5);
  EXPECT_NEAR(totalArea(mesh), 6.0, 1e-12);
  EXPECT_TRUE(allCounterClockwise(mesh));
  EXPECT_TRUE(everyNodeUsed(mesh));
}

TEST(StructuredMesh, CellCountIsRoundedAndAtLeastOne) {
  auto list = rectangleList("structured", 3.0, 2.0, 0.45);  // 6.67 -> 7 and 4.44 -> 4 cells
  EXPECT_EQ(buildMesh(list, "").triangles.size(), 2u * 7 * 4);
  auto coarse = rectangleList("structured", 3.0, 2.0, 100.0);  // one cell
  const MeshData one = buildMesh(coarse, "");
  EXPECT_EQ(one.triangles.size(), 2u);
  EXPECT_NEAR(totalArea(one), 6.0, 1e-12);
}

TEST(StructuredMesh, DiagonalsAlternateLikeACheckerboard) {
  auto list = rectangleList("structured", 4.0, 4.0, 1.0);
  const MeshData mesh = buildMesh(list, "");
  // A cell's diagonal is the hypotenuse of both its triangles: it runs either / (up-right) or \ (up-left).
  int rising = 0, falling = 0;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const auto &p = mesh.nodes[t[k]], &q = mesh.nodes[t[(k + 1) % 3]];
      const double dx = q[0] - p[0], dy = q[1] - p[1];
      if (std::abs(dx) > 1e-12 && std::abs(dy) > 1e-12) (dx * dy > 0 ? rising : falling)++;
    }
  }
  EXPECT_EQ(rising, 16);  // 8 cells, both triangles see the diagonal
  EXPECT_EQ(falling, 16);
}

TEST(StructuredMesh, BoundariesAreOrderedAlongEachSideAndSumToThePerimeter) {
  auto list = rectangleList("structured", 3.0, 2.0, 0.5);
  const MeshData mesh = buildMesh(list, "");
  ASSERT_EQ(mesh.boundaries.size(), 4u);
  const std::map<std::string, std::pair<int, double>> sides = {
      {"bottom", {1, 0.0}}, {"top", {1, 2.0}}, {"left", {0, 0.0}}, {"right", {0, 3.0}}};
  double perimeter = 0;
  for (const auto& [name, fixed] : sides) {
    const auto& edges = mesh.boundaries.at(name);
    const int constant = fixed.first, along = 1 - constant;
    EXPECT_TRUE(connectedInOrder(edges)) << name;
    for (const auto& e : edges) {
      EXPECT_DOUBLE_EQ(mesh.nodes[e[0]][constant], fixed.second) << name;
      EXPECT_DOUBLE_EQ(mesh.nodes[e[1]][constant], fixed.second) << name;
      EXPECT_GT(mesh.nodes[e[1]][along], mesh.nodes[e[0]][along]) << name << " runs in increasing coordinate";
      EXPECT_EQ(trianglesOnEdge(mesh, e), 1) << name;
    }
    perimeter += totalLength(mesh, edges);
  }
  EXPECT_NEAR(perimeter, 10.0, 1e-12);
  EXPECT_EQ(mesh.boundaries.at("bottom").size(), 6u);
  EXPECT_EQ(mesh.boundaries.at("left").size(), 4u);
  EXPECT_TRUE(mesh.lines.empty());
}

}  // namespace
}  // namespace fracas::test
