// Source = generate: embedded lines followed exactly by mesh edges, sizes near and far, boundaries.
#include "MeshTestSupport.hpp"
#include "fracas/mesh/MeshBuilder.hpp"
#include "fracas/mesh/MeshQuality.hpp"

#include <gtest/gtest.h>

namespace fracas::test {
namespace {

const std::vector<Point> fault = {{2.0, 3.0}, {5.0, 5.0}, {8.0, 4.0}};  // two segments

Teuchos::ParameterList faultList() {
  auto list = rectangleList("generate", 10.0, 10.0, 1.0);
  list.set("Fine element size", 0.1);
  list.set("Growth distance", 2.0);
  addLine(list, "fault", fault);
  return list;
}

void expectFollowsPolyline(const MeshData& mesh, const std::vector<Edge>& edges, const std::vector<Point>& line) {
  ASSERT_FALSE(edges.empty());
  EXPECT_TRUE(connectedInOrder(edges));
  EXPECT_LT(distance(mesh.nodes[edges.front()[0]], line.front()), 1e-12);
  EXPECT_LT(distance(mesh.nodes[edges.back()[1]], line.back()), 1e-12);
  for (const auto& e : edges) {
    EXPECT_LT(distanceToPolyline(mesh.nodes[e[0]], line), 1e-9);
    EXPECT_LT(distanceToPolyline(mesh.nodes[e[1]], line), 1e-9);
    EXPECT_EQ(trianglesOnEdge(mesh, e), 2) << "an interior line has a triangle on each side";
  }
  EXPECT_NEAR(totalLength(mesh, edges), polylineLength(line), 1e-9 * polylineLength(line));
}

TEST(GeneratedMesh, EdgesFollowAnEmbeddedPolylineFromFirstToLastPoint) {
  auto list = faultList();
  const MeshData mesh = buildMesh(list, "");
  ASSERT_EQ(mesh.lines.count("fault"), 1u);
  expectFollowsPolyline(mesh, mesh.lines.at("fault"), fault);
  // The interior vertex of the polyline is a mesh node.
  bool cornerIsNode = false;
  for (const auto& e : mesh.lines.at("fault")) cornerIsNode |= distance(mesh.nodes[e[1]], fault[1]) < 1e-12;
  EXPECT_TRUE(cornerIsNode);
}

TEST(GeneratedMesh, ElementsAreFineNearTheLineAndCoarseFarAway) {
  auto list = faultList();
  const MeshData mesh = buildMesh(list, "");
  for (const auto& e : mesh.lines.at("fault")) {
    EXPECT_GT(edgeLength(mesh, e), 0.05);
    EXPECT_LT(edgeLength(mesh, e), 0.2);
  }
  // Far from the line (beyond the growth distance), the mean edge is about the element size.
  double sum = 0;
  int count = 0;
  for (const auto& t : mesh.triangles) {
    const Point c = {(mesh.nodes[t[0]][0] + mesh.nodes[t[1]][0] + mesh.nodes[t[2]][0]) / 3,
                     (mesh.nodes[t[0]][1] + mesh.nodes[t[1]][1] + mesh.nodes[t[2]][1]) / 3};
    if (distanceToPolyline(c, fault) < 3.0) continue;
    for (int k = 0; k < 3; ++k) sum += distance(mesh.nodes[t[k]], mesh.nodes[t[(k + 1) % 3]]);
    count += 3;
  }
  ASSERT_GT(count, 0);
  EXPECT_GT(sum / count, 0.5);
  EXPECT_LT(sum / count, 2.0);
}

TEST(GeneratedMesh, MeshIsValidCountsAreConsistentAndBoundariesSumToThePerimeter) {
  auto list = faultList();
  const MeshData mesh = buildMesh(list, "");
  EXPECT_NEAR(totalArea(mesh), 100.0, 1e-9);
  EXPECT_TRUE(allCounterClockwise(mesh));
  EXPECT_TRUE(everyNodeUsed(mesh));
  EXPECT_GT(checkMesh(mesh).minQuality, 0.3);
  double perimeter = 0;
  ASSERT_EQ(mesh.boundaries.size(), 4u);
  for (const auto& [name, edges] : mesh.boundaries) {
    EXPECT_TRUE(connectedInOrder(edges)) << name;
    const int along = (name == "bottom" || name == "top") ? 0 : 1;
    for (const auto& e : edges) {
      EXPECT_GT(mesh.nodes[e[1]][along], mesh.nodes[e[0]][along]) << name;
      EXPECT_EQ(trianglesOnEdge(mesh, e), 1) << name;
    }
    perimeter += totalLength(mesh, edges);
  }
  EXPECT_NEAR(perimeter, 40.0, 1e-9);
  EXPECT_NEAR(mesh.nodes[mesh.boundaries.at("bottom").front()[0]][0], 0.0, 1e-12);
  EXPECT_NEAR(mesh.nodes[mesh.boundaries.at("top").back()[1]][0], 10.0, 1e-12);
}

TEST(GeneratedMesh, SameInputGivesTheSameMesh) {
  auto first = faultList(), second = faultList();
  const MeshData a = buildMesh(first, ""), b = buildMesh(second, "");
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.lines, b.lines);
  EXPECT_EQ(a.boundaries, b.boundaries);
}

TEST(GeneratedMesh, WithoutLinesTheSizeIsUniform) {
  auto list = rectangleList("generate", 10.0, 5.0, 0.5);
  const MeshData mesh = buildMesh(list, "");
  EXPECT_NEAR(totalArea(mesh), 50.0, 1e-9);
  const MeshQuality q = checkMesh(mesh);
  EXPECT_GT(q.minEdge, 0.25);
  EXPECT_LT(q.maxEdge, 1.0);
  // Equilateral triangles of edge 0.5 would number 50 / (sqrt(3)/4 * 0.25) = 462.
  EXPECT_GT(mesh.triangles.size(), 462u / 2);
  EXPECT_LT(mesh.triangles.size(), 462u * 2);
}

TEST(GeneratedMesh, LineMayTouchTheBoundary) {
  auto list = rectangleList("generate", 10.0, 10.0, 1.0);
  list.set("Fine element size", 0.25);
  const std::vector<Point> line = {{0.0, 5.0}, {6.0, 5.0}, {10.0, 10.0}};  // left side to top-right corner
  addLine(list, "edge", line);
  const MeshData mesh = buildMesh(list, "");
  const auto& edges = mesh.lines.at("edge");
  EXPECT_TRUE(connectedInOrder(edges));
  EXPECT_NEAR(totalLength(mesh, edges), polylineLength(line), 1e-9);
  for (const auto& e : edges) {
    EXPECT_LT(distanceToPolyline(mesh.nodes[e[0]], line), 1e-9);
    EXPECT_LT(distanceToPolyline(mesh.nodes[e[1]], line), 1e-9);
  }
  // The line's first node is on the left boundary, which still runs bottom to top in one piece.
  const auto& left = mesh.boundaries.at("left");
  EXPECT_TRUE(connectedInOrder(left));
  bool shared = false;
  for (const auto& e : left) shared |= e[1] == edges.front()[0];
  EXPECT_TRUE(shared);
  EXPECT_NEAR(totalLength(mesh, left), 10.0, 1e-9);
  EXPECT_NEAR(totalArea(mesh), 100.0, 1e-9);
}

TEST(GeneratedMesh, CrossingLinesShareTheNodeWhereTheyCross) {
  auto list = rectangleList("generate", 10.0, 10.0, 1.0);
  list.set("Fine element size", 0.3);
  const std::vector<Point> a = {{2.0, 2.0}, {8.0, 8.0}}, b = {{2.0, 8.0}, {8.0, 2.0}};
  addLine(list, "a", a);
  addLine(list, "b", b);
  const MeshData mesh = buildMesh(list, "");
  for (const auto& [name, points] : {std::pair{"a", a}, std::pair{"b", b}}) {
    const auto& edges = mesh.lines.at(name);
    EXPECT_TRUE(connectedInOrder(edges)) << name;
    EXPECT_NEAR(totalLength(mesh, edges), polylineLength(points), 1e-9) << name;
    bool throughCrossing = false;
    for (const auto& e : edges) throughCrossing |= distance(mesh.nodes[e[1]], {5.0, 5.0}) < 1e-12;
    EXPECT_TRUE(throughCrossing) << name;
  }
}

}  // namespace
}  // namespace fracas::test
