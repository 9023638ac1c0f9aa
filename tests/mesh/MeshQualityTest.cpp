// checkMesh: statistics of known triangles, and bad elements named.
#include "MeshTestSupport.hpp"
#include "fracas/mesh/MeshQuality.hpp"

#include <gtest/gtest.h>

namespace fracas::test {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(MeshQuality, StatisticsOfTwoRightTriangles) {
  MeshData mesh;
  mesh.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  const MeshQuality q = checkMesh(mesh);
  EXPECT_EQ(q.elements, 2);
  EXPECT_EQ(q.nodes, 4);
  EXPECT_NEAR(q.area, 1.0, 1e-15);
  EXPECT_NEAR(q.minQuality, std::sqrt(3.0) / 2, 1e-15);  // 4 sqrt(3) (1/2) / (1 + 1 + 2)
  EXPECT_NEAR(q.minEdge, 1.0, 1e-15);
  EXPECT_NEAR(q.maxEdge, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(q.minAltitude, std::sqrt(0.5), 1e-15);  // from the right angle to the hypotenuse
}

TEST(MeshQuality, EquilateralTriangleHasQualityOne) {
  MeshData mesh;
  mesh.nodes = {{0, 0}, {2, 0}, {1, std::sqrt(3.0)}};
  mesh.triangles = {{0, 1, 2}};
  EXPECT_NEAR(checkMesh(mesh).minQuality, 1.0, 1e-14);
  EXPECT_NEAR(checkMesh(mesh).minAltitude, std::sqrt(3.0), 1e-14);
}

TEST(MeshQuality, InvertedTriangleIsNamedWithItsCoordinates) {
  MeshData mesh;
  mesh.nodes = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.triangles = {{0, 1, 2}, {0, 3, 2}};  // the second is clockwise
  const std::string message = inputErrorMessage([&] { checkMesh(mesh); });
  EXPECT_TRUE(contains(message, "element 1")) << message;
  EXPECT_TRUE(contains(message, "inverted")) << message;
  EXPECT_TRUE(contains(message, "(0, 1)")) << message;
  EXPECT_TRUE(contains(message, "1 inverted")) << message;
}

TEST(MeshQuality, DegenerateTrianglesAreCounted) {
  MeshData mesh;
  mesh.nodes = {{0, 0}, {1, 0}, {2, 0}, {0, 1}};
  mesh.triangles = {{0, 1, 3}, {0, 1, 2}, {1, 1, 3}};  // collinear, then a repeated node
  const std::string message = inputErrorMessage([&] { checkMesh(mesh); });
  EXPECT_TRUE(contains(message, "element 1")) << message;
  EXPECT_TRUE(contains(message, "degenerate")) << message;
  EXPECT_TRUE(contains(message, "2 degenerate")) << message;
}

TEST(MeshQuality, MissingNodeAndEmptyMeshAreRejected) {
  MeshData mesh;
  mesh.nodes = {{0, 0}, {1, 0}, {0, 1}};
  mesh.triangles = {{0, 1, 5}};
  EXPECT_TRUE(contains(inputErrorMessage([&] { checkMesh(mesh); }), "node 5"));
  EXPECT_TRUE(contains(inputErrorMessage([&] { checkMesh(MeshData{}); }), "no triangles"));
}

}  // namespace
}  // namespace fracas::test
