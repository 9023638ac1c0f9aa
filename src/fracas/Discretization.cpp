#include "fracas/Discretization.hpp"

#include "fracas/SlotGather.hpp"

#include <Tpetra_Import.hpp>
#include <Tpetra_MultiVector.hpp>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace fracas {

namespace {

Teuchos::RCP<const Map> mapOf(const std::vector<GO>& gids, const Teuchos::RCP<const Teuchos::Comm<int>>& comm) {
  const auto unknownGlobalCount = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();
  return Teuchos::rcp(new Map(unknownGlobalCount, Teuchos::ArrayView<const GO>(gids.data(), gids.size()), 0, comm));
}

// All ids 0..n-1 on rank 0, none elsewhere: the layout output and checkpoints use.
Teuchos::RCP<const Map> rootMap(long long n, const Teuchos::RCP<const Teuchos::Comm<int>>& comm) {
  std::vector<GO> gids;
  if (comm->getRank() == 0) {
    gids.resize(n);
    for (long long i = 0; i < n; ++i) gids[i] = i;
  }
  return mapOf(gids, comm);
}

template <class View>
View viewFromVector(const std::string& label, const std::vector<typename View::value_type>& values) {
  View view(label, values.size());
  auto host = Kokkos::create_mirror_view(view);
  for (size_t i = 0; i < values.size(); ++i) host(i) = values[i];
  Kokkos::deep_copy(view, host);
  return view;
}

}  // namespace

// Turns per-owned-node lists of slots into compressed offsets + slots.
GatherLists gatherListsFromSlots(const std::vector<std::vector<LO>>& perNode) {
  std::vector<LO> offsets(perNode.size() + 1, 0), slots;
  for (size_t i = 0; i < perNode.size(); ++i) {
    offsets[i + 1] = offsets[i] + static_cast<LO>(perNode[i].size());
    slots.insert(slots.end(), perNode[i].begin(), perNode[i].end());
  }
  GatherLists lists;
  lists.offsets = viewFromVector<Kokkos::View<LO*, MemSpace>>("gather offsets", offsets);
  lists.slots = viewFromVector<Kokkos::View<LO*, MemSpace>>("gather slots", slots);
  lists.rows = rowsWithSlots(lists.offsets);
  return lists;
}

Discretization::Discretization(const MeshData& mesh, const std::vector<int>& elementPart,
                               Teuchos::RCP<const Comm> comm)
    : comm_(comm) {
  const int me = comm->getRank();
  const long long numNodes = static_cast<long long>(mesh.nodes.size());
  const long long numElements = static_cast<long long>(mesh.triangles.size());
  if (static_cast<long long>(elementPart.size()) != numElements)
    throw std::invalid_argument("Discretization: one part per element expected");

  // A node belongs to the lowest part among its elements.
  std::vector<int> owner(numNodes, std::numeric_limits<int>::max());
  for (long long e = 0; e < numElements; ++e)
    for (long long n : mesh.triangles[e]) owner[n] = std::min(owner[n], elementPart[e]);

  // Tied nodes follow their partner (repeat so that chains of ties settle).
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& tie : mesh.tiedNodes)
      if (owner[tie[1]] != owner[tie[0]]) {
        owner[tie[1]] = owner[tie[0]];
        changed = true;
      }
  }

  std::vector<GO> ownedGids;
  for (long long n = 0; n < numNodes; ++n)
    if (owner[n] == me) ownedGids.push_back(n);

  // Local elements: the own part, every element that contributes to an owned node, and the elements coupled to
  // those through an interface.
  std::vector<char> local(numElements, 0);
  std::vector<GO> localElements, ownedElementGids;
  for (long long e = 0; e < numElements; ++e) {
    const auto& t = mesh.triangles[e];
    const bool touchesOwned = owner[t[0]] == me || owner[t[1]] == me || owner[t[2]] == me;
    local[e] = elementPart[e] == me || touchesOwned;
    if (elementPart[e] == me) ownedElementGids.push_back(e);
  }
  std::vector<char> touching = local;
  for (const auto& pair : mesh.coupledElements) {
    if (touching[pair[0]]) local[pair[1]] = 1;
    if (touching[pair[1]]) local[pair[0]] = 1;
  }
  for (long long e = 0; e < numElements; ++e)
    if (local[e]) localElements.push_back(e);

  // Overlap: owned nodes first (same local ids as in the owned map), then ghosts in ascending id.
  globalToOverlap_.assign(numNodes, -1);
  std::vector<GO> overlapGids = ownedGids;
  for (size_t i = 0; i < ownedGids.size(); ++i) globalToOverlap_[ownedGids[i]] = static_cast<LO>(i);
  std::vector<GO> ghosts;
  for (GO e : localElements)
    for (long long n : mesh.triangles[e])
      if (globalToOverlap_[n] < 0 && owner[n] != me) ghosts.push_back(n);
  std::sort(ghosts.begin(), ghosts.end());
  ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
  for (GO n : ghosts) {
    globalToOverlap_[n] = static_cast<LO>(overlapGids.size());
    overlapGids.push_back(n);
  }

  ownedNodes_ = mapOf(ownedGids, comm);
  overlapNodes_ = mapOf(overlapGids, comm);
  ownedElementMap_ = mapOf(ownedElementGids, comm);
  rootNodes0_ = rootMap(numNodes, comm);
  rootElements0_ = rootMap(numElements, comm);
  overlapImport_ = Teuchos::rcp(new Import(ownedNodes_, overlapNodes_));
  localElementGids_ = localElements;
  localElementMap_ = mapOf(localElements, comm);
  localElementImport_ = Teuchos::rcp(new Import(ownedElementMap_, localElementMap_));
  gatherNodes_ = Teuchos::rcp(new Import(ownedNodes_, rootNodes0_));
  scatterNodes_ = Teuchos::rcp(new Import(rootNodes0_, ownedNodes_));
  gatherElements_ = Teuchos::rcp(new Import(ownedElementMap_, rootElements0_));
  scatterElements_ = Teuchos::rcp(new Import(rootElements0_, ownedElementMap_));

  coords_ = Kokkos::View<double* [2], MemSpace>("reference coordinates", overlapGids.size());
  auto coordsHost = Kokkos::create_mirror_view(coords_);
  for (size_t i = 0; i < overlapGids.size(); ++i)
    for (int d = 0; d < 2; ++d) coordsHost(i, d) = mesh.nodes[overlapGids[i]][d];
  Kokkos::deep_copy(coords_, coordsHost);

  const size_t nLocal = localElements.size();
  elementNodes_ = Kokkos::View<LO* [3], MemSpace>("element nodes", nLocal);
  elementGlobalIds_ = Kokkos::View<GO*, MemSpace>("element global ids", nLocal);
  auto nodesHost = Kokkos::create_mirror_view(elementNodes_);
  auto idsHost = Kokkos::create_mirror_view(elementGlobalIds_);
  std::vector<LO> ownedElementIndices;
  std::vector<std::vector<LO>> cornerSlots(ownedGids.size());
  for (size_t le = 0; le < nLocal; ++le) {
    const GO e = localElements[le];
    idsHost(le) = e;
    if (elementPart[e] == me) ownedElementIndices.push_back(static_cast<LO>(le));
    for (int c = 0; c < 3; ++c) {
      const LO lid = globalToOverlap_[mesh.triangles[e][c]];
      nodesHost(le, c) = lid;
      if (lid < static_cast<LO>(ownedGids.size())) cornerSlots[lid].push_back(static_cast<LO>(3 * le + c));
    }
  }
  Kokkos::deep_copy(elementNodes_, nodesHost);
  Kokkos::deep_copy(elementGlobalIds_, idsHost);
  ownedElements_ = viewFromVector<Kokkos::View<LO*, MemSpace>>("owned elements", ownedElementIndices);
  cornerGather_ = gatherListsFromSlots(cornerSlots);

  if (me == 0) {
    rootNodes_ = mesh.nodes;
    rootTriangles_ = mesh.triangles;
  }
}

std::vector<LocalEdge> Discretization::localEdges(const std::vector<Edge>& edges) const {
  std::vector<LocalEdge> local;
  const LO nOwned = numOwnedNodes();
  for (size_t k = 0; k < edges.size(); ++k) {
    const LO a = globalToOverlap_[edges[k][0]], b = globalToOverlap_[edges[k][1]];
    const bool touchesOwned = (a >= 0 && a < nOwned) || (b >= 0 && b < nOwned);
    if (!touchesOwned) continue;
    if (a < 0 || b < 0) throw std::logic_error("edge touching an owned node has a node off this rank");
    local.push_back({a, b, static_cast<long long>(k)});
  }
  return local;
}

GatherLists Discretization::edgeEndGather(const std::vector<LocalEdge>& edges) const {
  std::vector<std::vector<LO>> perNode(numOwnedNodes());
  const LO nOwned = numOwnedNodes();
  for (size_t k = 0; k < edges.size(); ++k) {
    if (edges[k].a < nOwned) perNode[edges[k].a].push_back(static_cast<LO>(2 * k));
    if (edges[k].b < nOwned) perNode[edges[k].b].push_back(static_cast<LO>(2 * k + 1));
  }
  return gatherListsFromSlots(perNode);
}

LO Discretization::localElement(GO globalId) const {
  const auto it = std::lower_bound(localElementGids_.begin(), localElementGids_.end(), globalId);
  return it != localElementGids_.end() && *it == globalId ? static_cast<LO>(it - localElementGids_.begin()) : -1;
}

std::vector<double> Discretization::ownedToLocalElements(int ncomp, const std::vector<double>& owned) const {
  // The owned element map lists the owned elements in ownedElements() order (both ascending global id).
  return transfer(ownedElementMap_, localElementMap_, *localElementImport_, ncomp, owned);
}

void Discretization::importToOverlap(const MultiVector& owned, MultiVector& overlap) const {
  overlap.doImport(owned, *overlapImport_, Tpetra::INSERT);
}

Teuchos::RCP<const Map> Discretization::ownedMapOf(Location where) const {
  if (where == Location::Global) throw std::logic_error("global fields have no map");
  return where == Location::Node ? ownedNodes_ : ownedElementMap_;
}

Teuchos::RCP<const Map> Discretization::rootMapOf(Location where) const {
  if (where == Location::Global) throw std::logic_error("global fields have no map");
  return where == Location::Node ? rootNodes0_ : rootElements0_;
}

std::vector<double> Discretization::transfer(const Teuchos::RCP<const Map>& from, const Teuchos::RCP<const Map>& to,
                                             const Import& importer, int ncomp,
                                             const std::vector<double>& values) const {
  const size_t nFrom = from->getNodeNumElements(), nTo = to->getNodeNumElements();
  if (values.size() != nFrom * ncomp) throw std::logic_error("Discretization: wrong number of values to transfer");
  MultiVector source(from, ncomp), target(to, ncomp);
  {
    auto s = source.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < nFrom; ++i)
      for (int c = 0; c < ncomp; ++c) s(i, c) = values[i * ncomp + c];
  }
  target.doImport(source, importer, Tpetra::INSERT);
  std::vector<double> result(nTo * ncomp);
  auto t = target.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t i = 0; i < nTo; ++i)
    for (int c = 0; c < ncomp; ++c) result[i * ncomp + c] = t(i, c);
  return result;
}

std::vector<double> Discretization::gatherToRoot(Location where, int ncomp, const std::vector<double>& owned) const {
  return transfer(ownedMapOf(where), rootMapOf(where), where == Location::Node ? *gatherNodes_ : *gatherElements_,
                  ncomp, owned);
}

EntityLayout Discretization::entityLayout(const std::vector<GO>& ownedIds, long long numGlobal) const {
  EntityLayout layout;
  layout.owned = mapOf(ownedIds, comm_);
  layout.root = rootMap(numGlobal, comm_);
  layout.toRoot = Teuchos::rcp(new Import(layout.owned, layout.root));
  return layout;
}

std::vector<double> Discretization::gatherToRoot(const EntityLayout& layout, int ncomp,
                                                 const std::vector<double>& owned) const {
  return transfer(layout.owned, layout.root, *layout.toRoot, ncomp, owned);
}

std::vector<double> Discretization::scatterFromRoot(Location where, int ncomp,
                                                    const std::vector<double>& rootValues) const {
  return transfer(rootMapOf(where), ownedMapOf(where),
                  where == Location::Node ? *scatterNodes_ : *scatterElements_, ncomp, rootValues);
}

}  // namespace fracas
