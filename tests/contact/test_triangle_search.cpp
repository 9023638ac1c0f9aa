// The contact search against a brute-force search written here from its definition: a slave node meets the
// nearest active face of a triangle it lies strictly inside, over all triangles of other bodies, except those
// with a corner at one of its twins (same reference point) closer than the twin radius. On a damage zone that
// covers a whole mesh (every edge an interface, every face in the search), for random displacements up to about
// one element: the binned search must give exactly the brute-force pairs. At rest it finds nothing (neighbours
// touch but are left to their interface pairs); a fragment pushed into its neighbours is found.
#include "fracas/contact/ContactSurfaces.hpp"
#include "fracas/contact/TriangleSearch.hpp"
#include "fracas/mesh/DamageZoneSplit.hpp"
#include "fracas/mesh/MeshBuilder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace fracas;
using namespace fracas::contact;

namespace {

struct Zone {
  MeshData mesh;
  ContactSurfaces surfaces;
};

Zone wholeMeshZone(double size, double cell) {
  Teuchos::ParameterList list("Mesh");
  list.set("Source", std::string("structured"));
  list.set("x max", size);
  list.set("y max", size);
  list.set("Element size", cell);
  Zone zone{buildMesh(list, "."), {}};
  const DamageZone split = splitDamageZone(zone.mesh, [](double, double) { return true; });
  zone.surfaces.addInterfaces(zone.mesh, split.interfaces, 0, 1e12);
  zone.surfaces.finish();
  return zone;
}

std::vector<ContactPair> bruteForce(const ContactSurfaces& s, const std::vector<std::array<double, 2>>& x) {
  std::vector<ContactPair> pairs;
  for (size_t q = 0; q < s.nodes().size(); ++q) {
    int best = -1;
    double bestDepth = INFINITY;
    for (size_t t = 0; t < s.triangles().size(); ++t) {
      const auto& tri = s.triangles()[t];
      bool skip = false, inside = true;
      for (int c : tri.nodes) {
        const double apart = std::hypot(x[c][0] - x[q][0], x[c][1] - x[q][1]);
        skip = skip || c == static_cast<int>(q) ||
               (s.nodes()[c].reference == s.nodes()[q].reference && apart <= s.nodes()[q].twinRadius);
      }
      if (skip) continue;
      double depth = INFINITY;
      int face = -1;
      for (int j = 0; j < 3; ++j) {
        const auto &a = x[tri.nodes[j]], &b = x[tri.nodes[(j + 1) % 3]];
        const double g = outwardDistance(a, b, x[q]);
        inside = inside && g < 0.0;
        if (g < 0.0 && tri.faces[j] >= 0 && -g < depth) {  // outer boundary sides are no faces
          depth = -g;
          face = tri.faces[j];
        }
      }
      if (inside && depth < bestDepth) {
        bestDepth = depth;
        best = face;
      }
    }
    if (best >= 0) pairs.push_back({static_cast<int>(q), best});
  }
  return pairs;
}

std::vector<ContactPair> binned(const ContactSurfaces& s, const std::vector<std::array<double, 2>>& x) {
  std::vector<int> slaves(s.nodes().size()), triangles(s.triangles().size());
  for (size_t q = 0; q < slaves.size(); ++q) slaves[q] = static_cast<int>(q);
  for (size_t t = 0; t < triangles.size(); ++t) triangles[t] = static_cast<int>(t);
  return TriangleSearch(s).find(x, slaves, triangles, std::vector<char>(s.faces().size(), 1));
}

std::vector<std::array<double, 2>> atRest(const ContactSurfaces& s) {
  std::vector<std::array<double, 2>> x;
  for (const auto& n : s.nodes()) x.push_back(n.reference);
  return x;
}

}  // namespace

TEST(TriangleSearch, FindsNothingAtRest) {
  const Zone zone = wholeMeshZone(6.0, 1.0);
  ASSERT_EQ(zone.surfaces.triangles().size(), 72u);
  ASSERT_EQ(zone.surfaces.nodes().size(), 216u);  // every triangle its own three nodes
  EXPECT_TRUE(binned(zone.surfaces, atRest(zone.surfaces)).empty());
  for (const auto& n : zone.surfaces.nodes()) EXPECT_GT(n.twinRadius, 0.0);
}

TEST(TriangleSearch, AFragmentPushedIntoItsNeighbourMeetsItsFaces) {
  const Zone zone = wholeMeshZone(6.0, 1.0);
  const auto& s = zone.surfaces;
  // The two triangles of the cell [2, 3] x [2, 3], moved (0.7, 0.1) m: beyond the twin radius (0.5 m), and
  // off the grid lines so that corners lie strictly inside the neighbours.
  auto x = atRest(s);
  std::vector<int> moved;
  for (size_t q = 0; q < s.nodes().size(); ++q) {
    const auto& tri = s.triangles();
    for (const auto& t : tri) {
      double cx = 0, cy = 0;
      for (int c : t.nodes) cx += s.nodes()[c].reference[0] / 3, cy += s.nodes()[c].reference[1] / 3;
      const bool inCell = cx > 2 && cx < 3 && cy > 2 && cy < 3;
      if (inCell && std::find(t.nodes.begin(), t.nodes.end(), static_cast<int>(q)) != t.nodes.end()) {
        x[q][0] += 0.7;
        x[q][1] += 0.1;
        moved.push_back(static_cast<int>(q));
      }
    }
  }
  ASSERT_EQ(moved.size(), 6u);
  const auto pairs = binned(s, x);
  const auto expected = bruteForce(s, x);
  ASSERT_EQ(pairs.size(), expected.size());
  EXPECT_GT(pairs.size(), 0u);
  for (size_t p = 0; p < pairs.size(); ++p) {
    EXPECT_EQ(pairs[p].slave, expected[p].slave);
    EXPECT_EQ(pairs[p].face, expected[p].face);
  }
}

TEST(TriangleSearch, MatchesBruteForceForRandomDisplacements) {
  const Zone zone = wholeMeshZone(6.0, 1.0);
  const auto& s = zone.surfaces;
  std::mt19937 random(12345);
  size_t total = 0;
  for (double amplitude : {0.1, 0.3, 0.6, 1.0}) {
    std::uniform_real_distribution<double> shift(-amplitude, amplitude);
    for (int trial = 0; trial < 5; ++trial) {
      auto x = atRest(s);
      for (auto& p : x) p = {p[0] + shift(random), p[1] + shift(random)};
      const auto pairs = binned(s, x);
      const auto expected = bruteForce(s, x);
      if (pairs.size() != expected.size()) {
        for (auto p : pairs) std::cout << "binned " << p.slave << " " << p.face << "\n";
        for (auto p : expected) std::cout << "brute " << p.slave << " " << p.face << "\n";

      }
      ASSERT_EQ(pairs.size(), expected.size()) << "amplitude " << amplitude;
      for (size_t p = 0; p < pairs.size(); ++p) {
        EXPECT_EQ(pairs[p].slave, expected[p].slave);
        EXPECT_EQ(pairs[p].face, expected[p].face);
      }
      total += pairs.size();
    }
  }
  std::cout << total << " pairs found over 20 random configurations\n";
  EXPECT_GT(total, 100u);
}
