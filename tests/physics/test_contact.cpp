// The contact search between separate bodies: two elastic blocks, 2 cm apart, thrown at each other obliquely.
// Against independent expectations: momentum is conserved to 1e-10 (contact forces are equal and opposite), the
// blocks interpenetrate by less than 1 % of the element size, they bounce apart, and friction does what Coulomb
// says: sliding, the tangential impulse is f times the normal impulse; sticking, it stays below that.
#include "fracas/contact/ContactModule.hpp"
#include "fracas/driver/BuiltinModules.hpp"
#include "fracas/elasticity/ElasticityModule.hpp"
#include "fracas/ExplicitIntegrator.hpp"
#include "fracas/mesh/MeshBuilder.hpp"
#include "fracas/mesh/Partition.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace fracas;

namespace {

constexpr double kSize = 1.0, kCell = 0.1, kGap = 0.02;

// Block A on [0, 1] x [0, 1], block B on [1.02, 2.02] x [0, 1]; boundaries "a right", "b left", ...
MeshData twoBlocks() {
  Teuchos::ParameterList list;
  list.set("Source", std::string("structured"));
  list.set("x max", kSize);
  list.set("y max", kSize);
  list.set("Element size", kCell);
  const MeshData block = buildMesh(list, ".");
  MeshData mesh;
  for (int copy = 0; copy < 2; ++copy) {
    const long long offset = static_cast<long long>(mesh.nodes.size());
    for (auto p : block.nodes) mesh.nodes.push_back({p[0] + copy * (kSize + kGap), p[1]});
    for (auto t : block.triangles) mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    for (const auto& [name, edges] : block.boundaries)
      for (auto e : edges) mesh.boundaries[std::string(copy ? "b " : "a ") + name].push_back({e[0] + offset, e[1] + offset});
  }
  return mesh;
}

struct Collision {
  double momentumError, maxPenetration;
  std::array<double, 2> impulseA;  // change of block A's momentum (x normal, y tangential) [N s / m]
  double separationSpeed;          // relative normal velocity after the impact (> 0: apart) [m/s]
  double massA;                    // [kg/m]
};

Collision collide(double friction, double approach, double tangential) {
  auto comm = Tpetra::getDefaultComm();
  MeshData mesh = twoBlocks();
  const auto modules = driver::builtinModules();
  Teuchos::ParameterList contact;
  contact.set("Surfaces", std::string("a right, b left"));
  contact.set("Static friction", friction);
  contact.set("Dynamic friction", friction);
  const ModuleFactory& factory = modules.factory("Contact");
  factory.prepareMesh(contact, mesh);
  std::vector<int> parts = comm->getRank() == 0 ? partitionElements(mesh, comm->getSize()) : std::vector<int>();
  parts.resize(mesh.triangles.size());
  Teuchos::broadcast(*comm, 0, static_cast<int>(parts.size()), parts.data());
  Discretization disc(mesh, parts, comm);
  Material material;
  InitialStress stress{};
  std::vector<std::unique_ptr<Module>> physics;
  physics.push_back(std::make_unique<elasticity::ElasticityModule>(elasticity::DampingParameters{}));
  for (auto& m : factory.create(contact, FactoryContext{mesh, material, stress})) physics.push_back(std::move(m));
  StateRegistry registry;
  ExplicitIntegrator integrator(disc, std::move(physics), registry, material, stress);
  integrator.setTimeStep(0.7 * integrator.stableTimeStep().dt);
  integrator.initialize();

  // Owned lumped masses and which block each owned node belongs to, from the mesh itself.
  const LO nOwned = disc.numOwnedNodes();
  std::vector<double> mass(nOwned, 0.0);
  std::vector<int> block(nOwned, 0);
  {
    auto X = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), disc.coordinates());
    auto nodes = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), disc.elementNodes());
    for (LO e = 0; e < disc.numLocalElements(); ++e) {
      const double x[3] = {X(nodes(e, 0), 0), X(nodes(e, 1), 0), X(nodes(e, 2), 0)};
      const double y[3] = {X(nodes(e, 0), 1), X(nodes(e, 1), 1), X(nodes(e, 2), 1)};
      const double area = 0.5 * ((x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]));
      for (int c = 0; c < 3; ++c)
        if (nodes(e, c) < nOwned) mass[nodes(e, c)] += material.density * area / 3.0;
    }
    for (LO i = 0; i < nOwned; ++i) block[i] = X(i, 0) > kSize + 0.5 * kGap;
  }
  FieldEntry& velocity = const_cast<FieldEntry&>(*registry.find("velocity"));
  FieldEntry& displacement = const_cast<FieldEntry&>(*registry.find("displacement"));
  {
    std::vector<double> v(2 * nOwned);
    for (LO i = 0; i < nOwned; ++i) {
      const double sign = block[i] ? -1.0 : 1.0;  // A moves +x and +y, B the other way
      v[2 * i] = sign * 0.5 * approach;
      v[2 * i + 1] = sign * 0.5 * tangential;
    }
    velocity.write(v);
  }
  // Per block: momentum (x, y) and the mean x velocity; and the total momentum.
  auto moments = [&]() {
    std::vector<double> v;
    velocity.read(v);
    double local[6] = {0, 0, 0, 0, 0, 0}, global[6];
    for (LO i = 0; i < nOwned; ++i) {
      local[2 * block[i]] += mass[i] * v[2 * i];
      local[2 * block[i] + 1] += mass[i] * v[2 * i + 1];
      local[4 + block[i]] += mass[i];
    }
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_SUM, 6, local, global);
    return std::vector<double>(global, global + 6);
  };
  const auto start = moments();
  const double scale = std::abs(start[0]) + std::abs(start[1]) + std::abs(start[2]) + std::abs(start[3]);
  Collision result{0.0, 0.0, {0.0, 0.0}, 0.0, start[4]};
  // Until well after the bounce: closing 2 cm at `approach`, then the contact lasts about 2 L / c_p.
  const double end = kGap / approach + 6.0 * kSize / material.pWaveSpeed();
  const long steps = static_cast<long>(end / integrator.timeStep());
  for (long s = 0; s < steps; ++s) {
    integrator.step();
    if (s % 10 != 0 && s + 1 != steps) continue;
    const auto now = moments();
    result.momentumError =
        std::max(result.momentumError, std::hypot(now[0] + now[2] - start[0] - start[2], now[1] + now[3] - start[1] - start[3]) / scale);
    // Interpenetration: A's right nodes past B's left nodes at the same height (same structured rows), gathered
    // over ranks (the two surfaces may live on different ones).
    std::vector<double> u;
    displacement.read(u);
    auto X = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), disc.coordinates());
    const int rows = static_cast<int>(std::lround(kSize / kCell)) + 1;
    std::vector<double> rightOfA(rows, -INFINITY), leftOfB(rows, INFINITY), maxA(rows), minB(rows);
    for (LO i = 0; i < nOwned; ++i) {
      const long row = std::lround(X(i, 1) / kCell);
      if (std::abs(X(i, 0) - kSize) < 1e-9) rightOfA[row] = X(i, 0) + u[2 * i];
      if (std::abs(X(i, 0) - kSize - kGap) < 1e-9) leftOfB[row] = X(i, 0) + u[2 * i];
    }
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_MAX, rows, rightOfA.data(), maxA.data());
    Teuchos::reduceAll(*comm, Teuchos::REDUCE_MIN, rows, leftOfB.data(), minB.data());
    double global = 0.0;
    for (int row = 0; row < rows; ++row) global = std::max(global, maxA[row] - minB[row]);
    result.maxPenetration = std::max(result.maxPenetration, global);
  }
  const auto finish = moments();
  result.impulseA = {finish[0] - start[0], finish[1] - start[1]};
  result.separationSpeed = finish[2] / finish[5] - finish[0] / finish[4];
  return result;
}

void report(const char* what, const Collision& c) {
  if (Tpetra::getDefaultComm()->getRank() == 0)
    std::cout << what << ": momentum error " << c.momentumError << ", max interpenetration " << c.maxPenetration
              << " m, impulse on A (" << c.impulseA[0] << ", " << c.impulseA[1] << ") N s/m, separating at "
              << c.separationSpeed << " m/s\n";
}

}  // namespace

TEST(Contact, SlidingBlocksExchangeFTimesTheNormalImpulse) {
  const double f = 0.1;
  const Collision c = collide(f, 1.0, 1.0);
  report("sliding", c);
  EXPECT_LT(c.momentumError, 1e-10);
  EXPECT_LT(c.maxPenetration, 0.01 * kCell);
  EXPECT_GT(c.separationSpeed, 0.0) << "the blocks should bounce apart";
  ASSERT_LT(c.impulseA[0], 0.0) << "B should push A back";
  EXPECT_NEAR(std::abs(c.impulseA[1]) / (f * std::abs(c.impulseA[0])), 1.0, 0.02);
}

TEST(Contact, StickingBlocksStayBelowTheFrictionLimit) {
  const double f = 1.0;
  const double tangential = 0.05;
  const Collision c = collide(f, 1.0, tangential);
  report("sticking", c);
  EXPECT_LT(c.momentumError, 1e-10);
  EXPECT_LT(c.maxPenetration, 0.01 * kCell);
  EXPECT_GT(c.separationSpeed, 0.0);
  EXPECT_LT(std::abs(c.impulseA[1]), 0.5 * f * std::abs(c.impulseA[0])) << "friction saturated: it should stick";
  // And it does act: a good part of the impulse that would bring both blocks to one tangential speed, m v_t / 2
  // (the rest stays in shear waves while the contact lasts 2 L / c_p, shorter than their travel 2 L / c_s).
  EXPECT_GT(std::abs(c.impulseA[1]), 0.3 * c.massA * 0.5 * tangential);
}
