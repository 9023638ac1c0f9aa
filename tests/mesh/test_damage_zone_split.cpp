// Splitting the damage zone: inside triangles own their nodes, outside ones keep the continuum, every edge with
// an inside neighbour is an interface. Expectations come from the original triangles and coordinates.
#include "MeshTestSupport.hpp"
#include "fracas/mesh/DamageZoneSplit.hpp"
#include "fracas/mesh/FaultSplit.hpp"
#include "fracas/mesh/MeshBuilder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace fracas::test {
namespace {

using Triangle = std::array<long long, 3>;

const double xMin = -2000, xMax = 2000, yMin = -1500, yMax = 1500;  // 4000 m x 3000 m

Teuchos::ParameterList domainList(const std::string& source, double size) {
  Teuchos::ParameterList list("Mesh");
  list.set("Source", source);
  list.set("x min", xMin);
  list.set("x max", xMax);
  list.set("y min", yMin);
  list.set("y max", yMax);
  list.set("Element size", size);
  return list;
}

// Structured 40 x 30 cells of 100 m, with a line "fault" along y = 0 across the whole domain, added by hand
// (structured meshes have no Lines): the grid row at y = 0, from x min to x max.
MeshData structuredWithLine() {
  auto list = domainList("structured", 100.0);
  MeshData mesh = buildMesh(list, "");
  std::vector<long long> row;
  for (size_t n = 0; n < mesh.nodes.size(); ++n) {
    if (std::abs(mesh.nodes[n][1]) < 1e-9) row.push_back(static_cast<long long>(n));
  }
  std::sort(row.begin(), row.end(), [&](long long a, long long b) { return mesh.nodes[a][0] < mesh.nodes[b][0]; });
  for (size_t i = 1; i < row.size(); ++i) mesh.lines["fault"].push_back({row[i - 1], row[i]});
  return mesh;
}

MeshData generatedWithLine() {
  auto list = domainList("generate", 500.0);
  list.set("Fine element size", 100.0);
  addLine(list, "fault", {{-1000, 0}, {1000, 0}});
  return buildMesh(list, "");
}

Point centroid(const MeshData& m, const Triangle& t) {
  return {(m.nodes[t[0]][0] + m.nodes[t[1]][0] + m.nodes[t[2]][0]) / 3,
          (m.nodes[t[0]][1] + m.nodes[t[1]][1] + m.nodes[t[2]][1]) / 3};
}

// The triangles on each side (sorted node pair), in increasing index order.
std::map<Edge, std::vector<long long>> trianglesBySide(const MeshData& m) {
  std::map<Edge, std::vector<long long>> sides;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const long long a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
      sides[{std::min(a, b), std::max(a, b)}].push_back(static_cast<long long>(t));
    }
  }
  return sides;
}

// Does t run a -> b in its counter-clockwise order?
bool runs(const Triangle& t, long long a, long long b) {
  for (int k = 0; k < 3; ++k) {
    if (t[k] == a && t[(k + 1) % 3] == b) return true;
  }
  return false;
}

std::map<long long, int> uses(const MeshData& m, const std::vector<char>* only = nullptr) {
  std::map<long long, int> count;
  for (size_t t = 0; t < m.triangles.size(); ++t) {
    if (only && !(*only)[t]) continue;
    for (long long n : m.triangles[t]) ++count[n];
  }
  return count;
}

// Facts every split keeps: same triangles (areas, so CCW and total area), old nodes where they were, new nodes
// copies of originals; each interface joins two triangles at coincident positions, A's side in A's
// counter-clockwise order and B's the other way round, ordered by (A, B).
void expectConsistent(const MeshData& before, const MeshData& after, const DamageZone& zone) {
  ASSERT_EQ(after.triangles.size(), before.triangles.size());
  ASSERT_EQ(zone.inside.size(), before.triangles.size());
  for (size_t t = 0; t < after.triangles.size(); ++t) {
    EXPECT_DOUBLE_EQ(signedArea(after, after.triangles[t]), signedArea(before, before.triangles[t])) << t;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(after.nodes[after.triangles[t][k]], before.nodes[before.triangles[t][k]]);
  }
  EXPECT_TRUE(allCounterClockwise(after));
  EXPECT_NEAR(totalArea(after), (xMax - xMin) * (yMax - yMin), 1e-6);
  EXPECT_TRUE(everyNodeUsed(after));
  for (size_t n = 0; n < before.nodes.size(); ++n) EXPECT_EQ(after.nodes[n], before.nodes[n]);
  // Original ids stay with the outside triangles; a node only inside keeps its id in the lowest such triangle.
  std::vector<bool> outside(before.nodes.size(), false), seen(before.nodes.size(), false);
  for (size_t t = 0; t < before.triangles.size(); ++t) {
    for (long long n : before.triangles[t]) outside[n] = outside[n] || !zone.inside[t];
  }
  for (size_t t = 0; t < before.triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const long long n = before.triangles[t][k];
      const bool keeps = !zone.inside[t] || (!outside[n] && !seen[n]);
      EXPECT_EQ(after.triangles[t][k] == n, keeps) << "triangle " << t;
      if (!keeps) EXPECT_GE(after.triangles[t][k], static_cast<long long>(before.nodes.size())) << "triangle " << t;
      if (zone.inside[t]) seen[n] = true;
    }
  }
  for (size_t i = 0; i < zone.interfaces.size(); ++i) {
    const InterfaceEdge& f = zone.interfaces[i];
    ASSERT_LT(f.elementA, f.elementB);
    EXPECT_TRUE(zone.inside[f.elementA] || zone.inside[f.elementB]) << i;
    if (i > 0) {
      const InterfaceEdge& g = zone.interfaces[i - 1];
      EXPECT_TRUE(std::pair(g.elementA, g.elementB) < std::pair(f.elementA, f.elementB)) << i;
    }
    EXPECT_TRUE(runs(after.triangles[f.elementA], f.nodesA[0], f.nodesA[1])) << i;
    EXPECT_TRUE(runs(after.triangles[f.elementB], f.nodesB[1], f.nodesB[0])) << i;
    for (int k = 0; k < 2; ++k) EXPECT_EQ(after.nodes[f.nodesA[k]], after.nodes[f.nodesB[k]]) << i;
  }
}

TEST(DamageZoneSplit, WholeDomainGivesEveryTriangleItsOwnNodes) {
  auto list = domainList("generate", 300.0);
  MeshData mesh = buildMesh(list, "");
  const MeshData before = mesh;
  const auto sides = trianglesBySide(before);
  std::set<std::pair<long long, long long>> neighbours;
  for (const auto& [side, ts] : sides) {
    ASSERT_LE(ts.size(), 2u);
    if (ts.size() == 2) neighbours.insert({ts[0], ts[1]});
  }
  ASSERT_GT(neighbours.size(), 100u);

  const DamageZone zone = splitDamageZone(mesh, [](double, double) { return true; });
  expectConsistent(before, mesh, zone);
  EXPECT_EQ(mesh.nodes.size(), 3 * mesh.triangles.size());
  for (const auto& [n, count] : uses(mesh)) EXPECT_EQ(count, 1) << n;
  for (char in : zone.inside) EXPECT_EQ(in, 1);
  ASSERT_EQ(zone.interfaces.size(), neighbours.size());
  std::set<std::pair<long long, long long>> pairs;
  for (const auto& f : zone.interfaces) {
    pairs.insert({f.elementA, f.elementB});
    EXPECT_EQ(f.line, "");
    EXPECT_NE(f.nodesA[0], f.nodesB[0]);
    EXPECT_NE(f.nodesA[1], f.nodesB[1]);
  }
  EXPECT_EQ(pairs, neighbours);
  for (const auto& [name, edges] : mesh.boundaries) {
    for (const auto& e : edges) EXPECT_EQ(trianglesOnEdge(mesh, e), 1) << name;
  }
}

TEST(DamageZoneSplit, BandAroundALineSplitsOnlyTheBand) {
  MeshData mesh = structuredWithLine();
  ASSERT_EQ(mesh.triangles.size(), 2u * 40 * 30);
  ASSERT_EQ(mesh.nodes.size(), 41u * 31);
  ASSERT_EQ(mesh.lines.at("fault").size(), 40u);
  const MeshData before = mesh;
  const auto sides = trianglesBySide(before);

  const DamageZone zone = splitDamageZone(mesh, bandAroundLines(mesh, {"fault"}, 300.0));
  expectConsistent(before, mesh, zone);

  // Inside: centroid within 300 m of y = 0, i.e. the 6 cell rows from y = -300 to 300.
  int insideCount = 0;
  for (size_t t = 0; t < before.triangles.size(); ++t) {
    EXPECT_EQ(zone.inside[t], std::abs(centroid(before, before.triangles[t])[1]) <= 300 ? 1 : 0) << t;
    insideCount += zone.inside[t];
  }
  EXPECT_EQ(insideCount, 6 * 40 * 2);

  // An inside triangle's nodes are its own; outside triangles keep their original ids (same connectivity).
  const auto allUses = uses(mesh);
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (zone.inside[t]) {
      for (long long n : mesh.triangles[t]) EXPECT_EQ(allUses.at(n), 1) << "node " << n << " of triangle " << t;
    } else {
      EXPECT_EQ(mesh.triangles[t], before.triangles[t]) << t;
    }
  }
  // Nodes: 41 x 31 originals, plus a copy for every inside corner except at the 5 x 41 nodes used only inside
  // (rows y = -200 ... 200), which keep theirs.
  EXPECT_EQ(mesh.nodes.size(), 41u * 31 + 3 * 480 - 5 * 41);

  // Interfaces: exactly the original interior sides with an inside neighbour; the outside side keeps its ids.
  std::map<std::pair<long long, long long>, const InterfaceEdge*> byPair;
  for (const auto& f : zone.interfaces) byPair[{f.elementA, f.elementB}] = &f;
  size_t expected = 0, mixed = 0;
  for (const auto& [side, ts] : sides) {
    if (ts.size() != 2 || !(zone.inside[ts[0]] || zone.inside[ts[1]])) continue;
    ++expected;
    const auto found = byPair.find({ts[0], ts[1]});
    ASSERT_NE(found, byPair.end()) << "triangles " << ts[0] << ", " << ts[1];
    const InterfaceEdge& f = *found->second;
    if (zone.inside[ts[0]] != zone.inside[ts[1]]) {
      ++mixed;
      const auto& outsideIds = zone.inside[ts[0]] ? f.nodesB : f.nodesA;
      EXPECT_EQ(std::min(outsideIds[0], outsideIds[1]), side[0]);
      EXPECT_EQ(std::max(outsideIds[0], outsideIds[1]), side[1]);
    }
  }
  EXPECT_EQ(zone.interfaces.size(), expected);
  EXPECT_EQ(mixed, 2u * 40);  // the band's upper and lower edges, 40 cells long
  // The line lies inside the band: its 40 edges are interfaces carrying its name, and no other is.
  EXPECT_EQ(std::count_if(zone.interfaces.begin(), zone.interfaces.end(),
                          [](const InterfaceEdge& f) { return f.line == "fault"; }),
            40);
}

TEST(DamageZoneSplit, LineEdgesBecomeNamedInterfacesAndFollowTheirLeftTriangle) {
  MeshData mesh = generatedWithLine();
  const MeshData before = mesh;
  const auto& lineBefore = before.lines.at("fault");
  ASSERT_GT(lineBefore.size(), 10u);

  const DamageZone zone = splitDamageZone(mesh, bandAroundLines(mesh, {"fault"}, 300.0));
  expectConsistent(before, mesh, zone);

  size_t named = 0;
  for (const auto& f : zone.interfaces) {
    if (f.line.empty()) continue;
    EXPECT_EQ(f.line, "fault");
    ++named;
    for (long long n : {f.nodesA[0], f.nodesA[1], f.nodesB[0], f.nodesB[1]}) {
      EXPECT_LT(std::abs(mesh.nodes[n][1]), 1e-9);
      EXPECT_LE(std::abs(mesh.nodes[n][0]), 1000 + 1e-9);
    }
  }
  EXPECT_EQ(named, lineBefore.size());

  // Same edges by position and order; each is the directed side of one triangle, above the line (its left).
  const auto& lineAfter = mesh.lines.at("fault");
  ASSERT_EQ(lineAfter.size(), lineBefore.size());
  for (size_t i = 0; i < lineAfter.size(); ++i) {
    for (int k = 0; k < 2; ++k) EXPECT_EQ(mesh.nodes[lineAfter[i][k]], before.nodes[lineBefore[i][k]]) << i;
    int holders = 0;
    for (const auto& t : mesh.triangles) {
      if (!runs(t, lineAfter[i][0], lineAfter[i][1])) continue;
      ++holders;
      EXPECT_GT(centroid(mesh, t)[1], 0.0) << i;
    }
    EXPECT_EQ(holders, 1) << i;
    EXPECT_EQ(trianglesOnEdge(mesh, lineAfter[i]), 1) << i;  // the side below now has other ids
  }
}

TEST(DamageZoneSplit, BoundaryEdgesEachBelongToOneTriangle) {
  MeshData mesh = structuredWithLine();  // the band crosses "left" and "right"
  const MeshData before = mesh;
  splitDamageZone(mesh, bandAroundLines(mesh, {"fault"}, 300.0));
  for (const auto& [name, edges] : mesh.boundaries) {
    const auto& original = before.boundaries.at(name);
    ASSERT_EQ(edges.size(), original.size()) << name;
    for (size_t i = 0; i < edges.size(); ++i) {
      EXPECT_EQ(trianglesOnEdge(mesh, edges[i]), 1) << name << " " << i;
      for (int k = 0; k < 2; ++k) EXPECT_EQ(mesh.nodes[edges[i][k]], before.nodes[original[i][k]]) << name << " " << i;
    }
  }
  // Inside the band, "left" is no longer connected in order (every edge has its own nodes there).
  EXPECT_FALSE(connectedInOrder(mesh.boundaries.at("left")));
}

TEST(DamageZoneSplit, PolygonPredicateUsesTheEvenOddRule) {
  const auto square = insidePolygon({{-500, -500}, {500, -500}, {500, 500}, {-500, 500}});
  EXPECT_TRUE(square(0, 0));
  EXPECT_TRUE(square(499, -499));
  EXPECT_FALSE(square(501, 0));
  EXPECT_FALSE(square(0, -501));
  EXPECT_FALSE(square(-600, 600));
  // A pentagram: its centre is covered twice, hence outside by the even-odd rule; its tips once.
  std::vector<std::array<double, 2>> star;
  for (int k = 0; k < 5; ++k) {
    const double a = M_PI / 2 + k * 4 * M_PI / 5;
    star.push_back({std::cos(a), std::sin(a)});
  }
  const auto pentagram = insidePolygon(star);
  EXPECT_FALSE(pentagram(0, 0));
  EXPECT_TRUE(pentagram(0, 0.8));
  EXPECT_FALSE(pentagram(0, 1.1));

  // On the structured grid the square covers 10 x 10 cells.
  auto list = domainList("structured", 100.0);
  MeshData mesh = buildMesh(list, "");
  const MeshData before = mesh;
  const DamageZone zone = splitDamageZone(mesh, square);
  expectConsistent(before, mesh, zone);
  EXPECT_EQ(std::count(zone.inside.begin(), zone.inside.end(), 1), 200);

  EXPECT_NE(inputErrorMessage([&] { bandAroundLines(before, {"nope"}, 100.0); }).find("'nope'"), std::string::npos);
  EXPECT_NE(inputErrorMessage([&] { insidePolygon({{0, 0}, {1, 0}}); }), "");
}

TEST(DamageZoneSplit, RefusedAfterAFaultSplit) {
  MeshData mesh = generatedWithLine();
  const SplitLine s = splitAlongLine(mesh, "fault");
  for (size_t k = 0; k < s.plus.size(); ++k) {  // as the fault factory records them
    if (s.plus[k] != s.minus[k]) mesh.tiedNodes.push_back({s.plus[k], s.minus[k]});
  }
  ASSERT_FALSE(mesh.tiedNodes.empty());
  const MeshData before = mesh;
  EXPECT_THROW(splitDamageZone(mesh, [](double, double) { return true; }), std::logic_error);
  EXPECT_EQ(mesh.nodes, before.nodes);
  EXPECT_EQ(mesh.triangles, before.triangles);
}

}  // namespace
}  // namespace fracas::test
