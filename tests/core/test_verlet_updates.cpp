// The velocity update's two forms for nodal dashpots (VerletUpdates.hpp) against each other: reading every node's
// dashpots, and listing the few nodes that carry any (the others take the formula with zeros written in). Both
// must give the same v and a to the bit and leave f at zero, over ranges of nodes with no listed node, a few, and
// more than the update's buffer holds (where it falls back to reading every node's).
#include "fracas/VerletUpdates.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

namespace {

using fracas::NodalView;

struct Nodes {
  NodalView v, a, f;
  Kokkos::View<double*, fracas::MemSpace> mass;
  Kokkos::View<double* [3], fracas::MemSpace> dashpots;
};

// n nodes with random state; node i carries dashpots where damped(i).
template <class Damped>
Nodes randomNodes(int n, unsigned seed, const Damped& damped) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> value(-1e3, 1e3), positive(1e3, 1e6);
  Nodes s{NodalView("v", n, 2), NodalView("a", n, 2), NodalView("f", n, 2),
          Kokkos::View<double*, fracas::MemSpace>("m", n), Kokkos::View<double* [3], fracas::MemSpace>("c", n)};
  for (int i = 0; i < n; ++i) {
    s.mass(i) = positive(random);
    for (int d = 0; d < 2; ++d) {
      s.v(i, d) = value(random);
      s.a(i, d) = value(random);
      s.f(i, d) = 1e3 * value(random);
    }
    if (damped(i)) {
      s.dashpots(i, 0) = positive(random);
      s.dashpots(i, 1) = positive(random);
      s.dashpots(i, 2) = 0.1 * value(random);
    }
  }
  return s;
}

// Bits of v and a that differ between the two forms, over the nodes begin .. end - 1 updated as one range.
template <class Damped>
int differences(int n, int begin, int end, const Damped& damped) {
  const Nodes all = randomNodes(n, 7, damped), listed = randomNodes(n, 7, damped);
  std::vector<int> nodes;
  for (int i = 0; i < n; ++i)
    if (damped(i)) nodes.push_back(i);
  const double h = 2.5e-5;
  fracas::VelocityUpdate(all.v, all.a, all.f, all.mass, all.dashpots, true, h)(begin, end);
  fracas::VelocityUpdate sparse(listed.v, listed.a, listed.f, listed.mass, listed.dashpots, true, h);
  sparse.dampedNodes = nodes.data();
  sparse.numDamped = static_cast<int>(nodes.size());
  sparse(begin, end);
  int differ = 0;
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 2; ++d) {
      differ += std::memcmp(&all.v(i, d), &listed.v(i, d), sizeof(double)) != 0;
      differ += std::memcmp(&all.a(i, d), &listed.a(i, d), sizeof(double)) != 0;
      differ += std::memcmp(&all.f(i, d), &listed.f(i, d), sizeof(double)) != 0;
      if (i >= begin && i < end) EXPECT_EQ(listed.f(i, d), 0.0) << "node " << i;
    }
  return differ;
}

TEST(VelocityUpdate, ListingTheDampedNodesGivesTheSameBits) {
  const int n = 3000;
  EXPECT_EQ(differences(n, 512, 1024, [](int) { return false; }), 0) << "no dashpot in the range";
  EXPECT_EQ(differences(n, 512, 1024, [](int i) { return i % 97 == 3; }), 0) << "a few damped nodes";
  EXPECT_EQ(differences(n, 0, n, [](int i) { return i % 97 == 3 || i == 0 || i == n - 1; }), 0)
      << "damped nodes at both ends of the range";
  EXPECT_EQ(differences(n, 1000, 1512, [](int i) { return i % 5 == 0; }), 0) << "more than the buffer holds";
  // The forms differ where they should: a damped node's update is not the undamped one.
  const Nodes none = randomNodes(4, 3, [](int) { return false; }), some = randomNodes(4, 3, [](int) { return true; });
  fracas::VelocityUpdate(none.v, none.a, none.f, none.mass, none.dashpots, true, 2.5e-5)(0, 4);
  fracas::VelocityUpdate(some.v, some.a, some.f, some.mass, some.dashpots, true, 2.5e-5)(0, 4);
  EXPECT_NE(none.v(1, 0), some.v(1, 0));
}

}  // namespace
