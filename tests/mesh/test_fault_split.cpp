// Splitting a generated mesh along an embedded line: duplicates on the minus (right-hand) side, tips joined,
// ends on the boundary split, boundaries following their triangles. Sides are checked from coordinates.
#include "MeshTestSupport.hpp"
#include "fracas/mesh/FaultSplit.hpp"
#include "fracas/mesh/MeshBuilder.hpp"

#include <gtest/gtest.h>

#include <map>
#include <numeric>
#include <set>

namespace fracas::test {
namespace {

const double xMin = -2000, xMax = 2000, yMin = -1500, yMax = 1500;  // 4000 m x 3000 m

MeshData meshWithLine(const std::vector<Point>& points) {
  Teuchos::ParameterList list("Mesh");
  list.set("Source", std::string("generate"));
  list.set("x min", xMin);
  list.set("x max", xMax);
  list.set("y min", yMin);
  list.set("y max", yMax);
  list.set("Element size", 500.0);
  list.set("Fine element size", 100.0);
  addLine(list, "fault", points);
  return buildMesh(list, "");
}

// The line's nodes in order, from its edges (each starts where the previous ends).
std::vector<long long> nodesAlong(const std::vector<Edge>& edges) {
  std::vector<long long> nodes = {edges.front()[0]};
  for (const auto& e : edges) nodes.push_back(e[1]);
  return nodes;
}

Point centroid(const MeshData& m, const std::array<long long, 3>& t) {
  return {(m.nodes[t[0]][0] + m.nodes[t[1]][0] + m.nodes[t[2]][0]) / 3,
          (m.nodes[t[0]][1] + m.nodes[t[1]][1] + m.nodes[t[2]][1]) / 3};
}

bool holds(const std::array<long long, 3>& t, long long n) { return t[0] == n || t[1] == n || t[2] == n; }

double cross(const Point& u, const Point& v) { return u[0] * v[1] - u[1] * v[0]; }

Point minus(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1]}; }

// Groups of triangles connected through shared sides (same node ids): a cut mesh falls apart here.
int sideConnectedPieces(const MeshData& m) {
  std::vector<size_t> parent(m.triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::map<Edge, size_t> firstOnSide;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const long long a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
      const auto [it, fresh] = firstOnSide.insert({{std::min(a, b), std::max(a, b)}, t});
      if (!fresh) parent[root(t)] = root(it->second);
    }
  }
  std::set<size_t> roots;
  for (size_t t = 0; t < m.triangles.size(); ++t) roots.insert(root(t));
  return static_cast<int>(roots.size());
}

// Facts every split keeps: same triangles with the same areas (so CCW and total area), duplicates where the
// originals are, new nodes appended in line order, the line itself unchanged.
void expectGeometryKept(const MeshData& before, const MeshData& after, const SplitLine& s) {
  ASSERT_EQ(after.triangles.size(), before.triangles.size());
  for (size_t t = 0; t < after.triangles.size(); ++t) {
    EXPECT_DOUBLE_EQ(signedArea(after, after.triangles[t]), signedArea(before, before.triangles[t])) << t;
  }
  EXPECT_TRUE(allCounterClockwise(after));
  EXPECT_NEAR(totalArea(after), (xMax - xMin) * (yMax - yMin), 1e-6);
  EXPECT_TRUE(everyNodeUsed(after));
  long long next = static_cast<long long>(before.nodes.size());
  for (size_t i = 0; i < s.plus.size(); ++i) {
    EXPECT_EQ(after.nodes[s.minus[i]], after.nodes[s.plus[i]]) << i;
    if (s.minus[i] != s.plus[i]) EXPECT_EQ(s.minus[i], next++) << i;
  }
  EXPECT_EQ(static_cast<long long>(after.nodes.size()), next);
  EXPECT_EQ(after.lines.at("fault"), before.lines.at("fault"));
}

TEST(FaultSplit, StraightLineSplitsInteriorNodesAndKeepsTheTipsJoined) {
  MeshData mesh = meshWithLine({{-1000, 0}, {1000, 0}});
  const MeshData before = mesh;
  const std::vector<long long> line = nodesAlong(before.lines.at("fault"));
  ASSERT_GT(line.size(), 10u);

  const SplitLine s = splitAlongLine(mesh, "fault");
  EXPECT_EQ(s.plus, line);
  ASSERT_EQ(s.minus.size(), line.size());
  EXPECT_EQ(mesh.nodes.size(), before.nodes.size() + line.size() - 2);
  EXPECT_EQ(s.minus.front(), s.plus.front());
  EXPECT_EQ(s.minus.back(), s.plus.back());
  for (size_t i = 1; i + 1 < line.size(); ++i) EXPECT_NE(s.minus[i], s.plus[i]) << i;
  expectGeometryKept(before, mesh, s);

  // Below the line (right of its +x direction) only minus ids, above only plus ids.
  const std::set<long long> plusIds(s.plus.begin() + 1, s.plus.end() - 1);
  const std::set<long long> minusIds(s.minus.begin() + 1, s.minus.end() - 1);
  int below = 0, above = 0;
  for (const auto& t : mesh.triangles) {
    const double y = centroid(mesh, t)[1];
    for (long long n : t) {
      if (minusIds.count(n)) EXPECT_LT(y, 0.0);
      if (plusIds.count(n)) EXPECT_GT(y, 0.0);
    }
    const bool touches =
        std::any_of(t.begin(), t.end(), [&](long long n) { return minusIds.count(n) + plusIds.count(n) > 0; });
    if (touches) (y < 0 ? below : above)++;
  }
  EXPECT_GT(below, 0);
  EXPECT_GT(above, 0);
}

TEST(FaultSplit, TheMeshIsCutAlongTheLineButJoinedAtTheTips) {
  MeshData mesh = meshWithLine({{-1000, 0}, {1000, 0}});
  const size_t lineEdges = mesh.lines.at("fault").size();
  EXPECT_EQ(sideConnectedPieces(mesh), 1);
  const SplitLine s = splitAlongLine(mesh, "fault");

  // Every triangle side lying on the line, found by coordinates: two triangles, with different node ids.
  std::map<std::pair<Point, Point>, std::vector<Edge>> sidesOnLine;
  const auto onLine = [](const Point& p) { return std::abs(p[1]) < 1e-9 && std::abs(p[0]) <= 1000 + 1e-9; };
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const long long a = t[k], b = t[(k + 1) % 3];
      if (!onLine(mesh.nodes[a]) || !onLine(mesh.nodes[b])) continue;
      const auto key = std::minmax(mesh.nodes[a], mesh.nodes[b]);
      sidesOnLine[{key.first, key.second}].push_back({std::min(a, b), std::max(a, b)});
    }
  }
  EXPECT_EQ(sidesOnLine.size(), lineEdges);
  for (const auto& [where, ids] : sidesOnLine) {
    ASSERT_EQ(ids.size(), 2u);
    EXPECT_NE(ids[0], ids[1]) << "side at x = " << where.first[0] << " is still shared";
  }

  // The tips still join the two sides: the tip nodes are used above and below, and the mesh is one piece.
  for (long long tip : {s.plus.front(), s.plus.back()}) {
    bool below = false, above = false;
    for (const auto& t : mesh.triangles) {
      if (!holds(t, tip)) continue;
      (centroid(mesh, t)[1] < 0 ? below : above) = true;
    }
    EXPECT_TRUE(below && above);
  }
  EXPECT_EQ(sideConnectedPieces(mesh), 1);
}

TEST(FaultSplit, BentLineGivesTheDuplicatesToTheRightHandSideOfEachSegment) {
  const std::vector<Point> points = {{-1500, -200}, {0, 300}, {1500, -100}};
  MeshData mesh = meshWithLine(points);
  const MeshData before = mesh;
  const std::vector<long long> line = nodesAlong(before.lines.at("fault"));
  const SplitLine s = splitAlongLine(mesh, "fault");
  EXPECT_EQ(s.plus, line);
  EXPECT_EQ(mesh.nodes.size(), before.nodes.size() + line.size() - 2);
  expectGeometryKept(before, mesh, s);
  bool bendSplit = false;
  for (size_t i = 1; i + 1 < line.size(); ++i) bendSplit |= distance(mesh.nodes[line[i]], points[1]) < 1e-9;
  EXPECT_TRUE(bendSplit);

  // At node i the line comes in along d1 and leaves along d2; the right-hand wedge is right of both segments
  // where the line turns right, right of either where it turns left.
  int minusCount = 0, plusCount = 0;
  for (size_t i = 1; i + 1 < line.size(); ++i) {
    ASSERT_NE(s.minus[i], s.plus[i]);
    const Point x = mesh.nodes[line[i]];
    const Point d1 = minus(x, mesh.nodes[line[i - 1]]), d2 = minus(mesh.nodes[line[i + 1]], x);
    const double turn = cross(d1, d2), scale = std::hypot(d1[0], d1[1]) * std::hypot(d2[0], d2[1]);
    for (const auto& t : mesh.triangles) {
      const bool isMinus = holds(t, s.minus[i]), isPlus = holds(t, s.plus[i]);
      if (!isMinus && !isPlus) continue;
      EXPECT_FALSE(isMinus && isPlus);
      const Point v = minus(centroid(mesh, t), x);
      const bool r1 = cross(d1, v) < 0, r2 = cross(d2, v) < 0;
      const bool right = turn < -1e-9 * scale ? (r1 && r2) : turn > 1e-9 * scale ? (r1 || r2) : r1;
      EXPECT_EQ(isMinus, right) << "node " << i << " at (" << x[0] << ", " << x[1] << ")";
      (isMinus ? minusCount : plusCount)++;
    }
  }
  EXPECT_GT(minusCount, 0);
  EXPECT_GT(plusCount, 0);
}

TEST(FaultSplit, LineAcrossTheDomainSplitsItsEndsAndTheBoundariesItCrosses) {
  MeshData mesh = meshWithLine({{xMin, 0}, {xMax, 0}});
  const MeshData before = mesh;
  const std::vector<long long> line = nodesAlong(before.lines.at("fault"));
  const SplitLine s = splitAlongLine(mesh, "fault");
  EXPECT_EQ(s.plus, line);
  EXPECT_EQ(mesh.nodes.size(), before.nodes.size() + line.size());
  for (size_t i = 0; i < line.size(); ++i) EXPECT_NE(s.minus[i], s.plus[i]) << i;
  expectGeometryKept(before, mesh, s);

  // Each boundary edge is a side of exactly one triangle, so its nodes are two nodes of that triangle.
  for (const auto& [name, edges] : mesh.boundaries) {
    for (const auto& e : edges) EXPECT_EQ(trianglesOnEdge(mesh, e), 1) << name;
  }
  // Where "left" and "right" meet the line, the lower edge uses the minus id and the upper one the plus id.
  for (const auto& [name, end] : {std::pair{"left", size_t{0}}, std::pair{"right", line.size() - 1}}) {
    int lower = 0, upper = 0;
    for (const auto& e : mesh.boundaries.at(name)) {
      const bool touches = distance(mesh.nodes[e[0]], mesh.nodes[s.plus[end]]) < 1e-9 ||
                           distance(mesh.nodes[e[1]], mesh.nodes[s.plus[end]]) < 1e-9;
      if (!touches) continue;
      const double y = (mesh.nodes[e[0]][1] + mesh.nodes[e[1]][1]) / 2;
      const long long expected = y < 0 ? s.minus[end] : s.plus[end];
      EXPECT_TRUE(e[0] == expected || e[1] == expected) << name << " edge at y = " << y;
      (y < 0 ? lower : upper)++;
    }
    EXPECT_EQ(lower, 1) << name;
    EXPECT_EQ(upper, 1) << name;
  }
  // The two halves no longer share any node.
  std::set<long long> lowerNodes, upperNodes;
  for (const auto& t : mesh.triangles) (centroid(mesh, t)[1] < 0 ? lowerNodes : upperNodes).insert(t.begin(), t.end());
  for (long long n : lowerNodes) EXPECT_EQ(upperNodes.count(n), 0u) << n;
  EXPECT_EQ(sideConnectedPieces(mesh), 2);
}

TEST(FaultSplit, UnknownOrBrokenLinesAreInputErrorsNamingTheLine) {
  MeshData mesh = meshWithLine({{-1000, 0}, {1000, 0}});
  const MeshData before = mesh;
  EXPECT_NE(inputErrorMessage([&] { splitAlongLine(mesh, "nope"); }).find("'nope'"), std::string::npos);

  const auto& edges = mesh.lines.at("fault");
  mesh.lines["gap"] = {edges[0], edges[2]};
  EXPECT_NE(inputErrorMessage([&] { splitAlongLine(mesh, "gap"); }).find("'gap'"), std::string::npos);
  mesh.lines["loop"] = {edges[0], {edges[0][1], edges[0][0]}};
  EXPECT_NE(inputErrorMessage([&] { splitAlongLine(mesh, "loop"); }).find("'loop'"), std::string::npos);
  // Along the outer boundary there is no triangle on the right-hand side.
  mesh.lines["along"] = mesh.boundaries.at("bottom");
  EXPECT_NE(inputErrorMessage([&] { splitAlongLine(mesh, "along"); }).find("'along'"), std::string::npos);
  // A refused split leaves the mesh as it was.
  EXPECT_EQ(mesh.nodes, before.nodes);
  EXPECT_EQ(mesh.triangles, before.triangles);
}

}  // namespace
}  // namespace fracas::test
