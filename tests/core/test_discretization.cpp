// The partitioned mesh: every owned node's force can be summed on its owner. For elements that means every
// element touching an owned node is local; for a damage zone, whose elements share no nodes and are joined by
// interfaces, also the element across each interface of such an element (MeshData::coupledElements).
#include "fracas/Discretization.hpp"
#include "fracas/mesh/DamageZoneSplit.hpp"
#include "fracas/mesh/MeshBuilder.hpp"
#include "fracas/mesh/Partition.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>
#include <gtest/gtest.h>

#include <set>

using namespace fracas;

namespace {

struct ZoneMesh {
  MeshData mesh;
  DamageZone zone;
  ZoneMesh() {
    Teuchos::ParameterList list;
    list.set("Source", std::string("structured"));
    list.set("x max", 2000.0);
    list.set("y max", 1000.0);
    list.set("Element size", 100.0);
    mesh = buildMesh(list, ".");
    zone = splitDamageZone(mesh, [](double, double y) { return y > 300.0 && y < 700.0; });
  }
};

// Interfaces with a node owned here whose two elements are not both local (whose force could not be summed).
long long missingInterfaces(const Discretization& d, const ZoneMesh& z) {
  std::set<long long> local;
  auto ids = d.elementGlobalIds();
  for (size_t k = 0; k < ids.extent(0); ++k) local.insert(ids(k));
  const auto& owned = *d.ownedNodeMap();
  long long missing = 0;
  for (const auto& i : z.zone.interfaces) {
    bool touchesOwned = false;
    for (long long n : {i.nodesA[0], i.nodesA[1], i.nodesB[0], i.nodesB[1]})
      touchesOwned = touchesOwned || owned.isNodeGlobalElement(n);
    if (touchesOwned && (!local.count(i.elementA) || !local.count(i.elementB))) ++missing;
  }
  long long total = 0;
  Teuchos::reduceAll(*d.comm(), Teuchos::REDUCE_SUM, 1, &missing, &total);
  return total;
}

}  // namespace

TEST(Discretization, InterfacesTouchingOwnedNodesHaveBothElementsLocal) {
  auto comm = Tpetra::getDefaultComm();
  ZoneMesh z;
  ASSERT_GT(z.zone.interfaces.size(), 100u);
  for (const auto& i : z.zone.interfaces) z.mesh.coupledElements.push_back({i.elementA, i.elementB});
  const auto parts = partitionElements(z.mesh, comm->getSize());
  Discretization d(z.mesh, parts, comm);
  EXPECT_EQ(missingInterfaces(d, z), 0);
  // Every overlap node of a local element is known: the interface's four nodes are in the overlap map.
  const auto& overlap = *d.overlapNodeMap();
  std::set<long long> local;
  auto ids = d.elementGlobalIds();
  for (size_t k = 0; k < ids.extent(0); ++k) local.insert(ids(k));
  for (const auto& i : z.zone.interfaces) {
    if (local.count(i.elementA) && local.count(i.elementB))
      for (long long n : {i.nodesA[0], i.nodesA[1], i.nodesB[0], i.nodesB[1]})
        EXPECT_TRUE(overlap.isNodeGlobalElement(n));
  }
}

TEST(Discretization, WithoutTheCouplingsSomeInterfaceWouldBeMissingOnSeveralRanks) {
  auto comm = Tpetra::getDefaultComm();
  if (comm->getSize() < 2) GTEST_SKIP() << "one rank keeps every element";
  ZoneMesh z;
  Discretization d(z.mesh, partitionElements(z.mesh, comm->getSize()), comm);
  EXPECT_GT(missingInterfaces(d, z), 0) << "the coupling test above could not fail";
}
