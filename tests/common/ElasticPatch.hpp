#pragma once
// One elasticity module on a small unstructured mesh, driven directly (no integrator): for element-level tests.
#include "fracas/elasticity/ElasticityModule.hpp"
#include "fracas/mesh/MeshBuilder.hpp"
#include "fracas/mesh/Partition.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_MultiVector.hpp>

#include <cmath>
#include <memory>
#include <set>

namespace fracas::test {

struct ElasticPatch {
  Material material;
  InitialStress prestress;
  MeshData data;
  std::unique_ptr<Discretization> mesh;
  StateRegistry registry;
  Teuchos::RCP<MultiVector> u, f;
  std::unique_ptr<elasticity::ElasticityModule> module;
  std::set<long long> boundaryNodes;

  // An unstructured gmsh mesh of [-500, 700] x [-300, 400] m: element tests must hold for any triangles.
  explicit ElasticPatch(double elementSize = 90.0) {
    Teuchos::ParameterList list;
    list.set("Source", std::string("generate"));
    list.set("x min", -500.0);
    list.set("x max", 700.0);
    list.set("y min", -300.0);
    list.set("y max", 400.0);
    list.set("Element size", elementSize);
    data = buildMesh(list, ".");
    auto comm = Tpetra::getDefaultComm();
    mesh = std::make_unique<Discretization>(data, partitionElements(data, comm->getSize()), comm);
    for (const auto& [name, edges] : data.boundaries)
      for (const auto& e : edges) boundaryNodes.insert(e.begin(), e.end());
    u = Teuchos::rcp(new MultiVector(mesh->overlapNodeMap(), 2));
    f = Teuchos::rcp(new MultiVector(mesh->ownedNodeMap(), 2));
    module = std::make_unique<elasticity::ElasticityModule>(elasticity::DampingParameters{});
    module->setup({*mesh, registry, material, prestress, u->getLocalViewDevice(Tpetra::Access::ReadOnly)});
  }

  // Sets u = (G - I) X + t on every overlap node, with G the full deformation gradient.
  void impose(const double (&G)[2][2], double tx, double ty) {
    auto X = mesh->coordinates();
    auto h = u->getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (LO i = 0; i < mesh->numOverlapNodes(); ++i) {
      h(i, 0) = (G[0][0] - 1.0) * X(i, 0) + G[0][1] * X(i, 1) + tx;
      h(i, 1) = G[1][0] * X(i, 0) + (G[1][1] - 1.0) * X(i, 1) + ty;
    }
  }

  void computeForces() {
    f->putScalar(0.0);
    StepState state;
    state.displacementOverlap = u->getLocalViewDevice(Tpetra::Access::ReadOnly);
    module->addForces(state, f->getLocalViewDevice(Tpetra::Access::ReadWrite));
  }

  // Largest force magnitude on owned interior nodes, and on owned boundary nodes, over all ranks.
  std::pair<double, double> maxForces() {
    auto h = f->getLocalViewHost(Tpetra::Access::ReadOnly);
    const auto& map = *mesh->ownedNodeMap();
    double interior = 0.0, boundary = 0.0;
    for (LO i = 0; i < mesh->numOwnedNodes(); ++i) {
      const double m = std::hypot(h(i, 0), h(i, 1));
      (boundaryNodes.count(map.getGlobalElement(i)) ? boundary : interior) = std::max(
          boundaryNodes.count(map.getGlobalElement(i)) ? boundary : interior, m);
    }
    double global[2], local[2] = {interior, boundary};
    Teuchos::reduceAll(*mesh->comm(), Teuchos::REDUCE_MAX, 2, local, global);
    return {global[0], global[1]};
  }
};

}  // namespace fracas::test
