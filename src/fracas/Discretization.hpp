#pragma once
// The mesh after partitioning, as one rank sees it, with the Tpetra maps of the nodal state.
//
// Ownership: METIS partitions the elements; a node is owned by the lowest part among its elements (or by the
// owner of the node it is tied to, see MeshData::tiedNodes). A rank keeps
// every element that touches one of its owned nodes (plus its own METIS part), so the force on an owned node is
// summed entirely on its owner, from per-element contributions in ascending global element order. That makes the
// fields bitwise independent of the rank count; the price is that elements on a partition seam are computed
// by both neighbours. Only the displacement (and, when a module needs it, the velocity) is imported from owners
// to ghosts each step; nothing is exported.
#include "fracas/MemoryUse.hpp"
#include "fracas/MeshData.hpp"
#include "fracas/StateRegistry.hpp"
#include "fracas/Types.hpp"

#include <Tpetra_Import_decl.hpp>

#include <Kokkos_Core.hpp>
#include <Teuchos_Comm.hpp>
#include <Teuchos_RCP.hpp>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace fracas {

// An edge as seen on one rank: its two nodes (overlap-local ids) and its index in the global edge set.
struct LocalEdge {
  LO a, b;
  long long globalIndex;
};

// Compressed lists: for owned node i, slots[offsets[i] .. offsets[i+1]) name the contributions to sum, in a
// fixed order. A module writes one contribution per slot and gathers them with sumSlots().
struct GatherLists {
  Kokkos::View<LO*, MemSpace> offsets;
  Kokkos::View<LO*, MemSpace> slots;
  Kokkos::View<LO*, MemSpace> rows;  // the owned nodes with at least one slot, ascending: those a gather visits
};

// Entities a module owns beyond nodes and elements (interfaces, say), each owned by one rank: what gathering their
// values to rank 0 needs. Made by Discretization::entityLayout.
struct EntityLayout {
  Teuchos::RCP<const Map> owned, root;
  Teuchos::RCP<const Tpetra::Import<LO, GO, Node>> toRoot;
};

// Gather lists from the slots each owned node sums, in the order given.
GatherLists gatherListsFromSlots(const std::vector<std::vector<LO>>& slotsPerOwnedNode);

class Discretization {
 public:
  using Comm = Teuchos::Comm<int>;

  // `mesh` must be identical on every rank; `elementPart` gives the part (rank) of every element.
  Discretization(const MeshData& mesh, const std::vector<int>& elementPart, Teuchos::RCP<const Comm> comm);

  Teuchos::RCP<const Comm> comm() const { return comm_; }
  int rank() const { return comm_->getRank(); }

  // Nodes. Overlap-local ids start with the owned nodes in the owned map's order, so an owned node has the same
  // local id in both maps; the ghosts follow.
  Teuchos::RCP<const Map> ownedNodeMap() const { return ownedNodes_; }
  Teuchos::RCP<const Map> overlapNodeMap() const { return overlapNodes_; }
  LO numOwnedNodes() const { return static_cast<LO>(ownedNodes_->getNodeNumElements()); }
  LO numOverlapNodes() const { return static_cast<LO>(overlapNodes_->getNodeNumElements()); }
  long long numGlobalNodes() const { return static_cast<long long>(ownedNodes_->getGlobalNumElements()); }
  // What the mesh's arrays take on this rank (per overlap node: coordinates; per local element: its nodes, ids
  // and corner gather).
  size_t memoryBytes() const {
    return viewBytes(coords_, elementNodes_, elementGlobalIds_, ownedElements_, cornerGather_.offsets,
                     cornerGather_.slots, cornerGather_.rows);
  }
  // Reference coordinates of the overlap nodes.
  Kokkos::View<const double* [2], MemSpace> coordinates() const { return coords_; }

  // Local elements (owned and ghost), in ascending global id.
  LO numLocalElements() const { return static_cast<LO>(elementGlobalIds_.extent(0)); }
  Kokkos::View<const LO* [3], MemSpace> elementNodes() const { return elementNodes_; }
  Kokkos::View<const GO*, MemSpace> elementGlobalIds() const { return elementGlobalIds_; }
  // The owned elements, as local element indices, in the owned element map's order.
  Kokkos::View<const LO*, MemSpace> ownedElements() const { return ownedElements_; }
  Teuchos::RCP<const Map> ownedElementMap() const { return ownedElementMap_; }
  // The local index of a global element id, -1 if this rank does not keep it.
  LO localElement(GO globalId) const;
  // Collective. Owned element values (entity-major, ownedElements() order) to every local element (ghosts filled
  // from their owners), in local element order: what redundantly computed element state needs after a restart.
  std::vector<double> ownedToLocalElements(int ncomp, const std::vector<double>& owned) const;
  long long numGlobalElements() const { return static_cast<long long>(ownedElementMap_->getGlobalNumElements()); }

  // Slots 3 * localElement + corner, gathered to owned nodes.
  const GatherLists& elementCornerGather() const { return cornerGather_; }

  // The edges of a global edge set that touch an owned node (so their elements are local), in global order.
  std::vector<LocalEdge> localEdges(const std::vector<Edge>& edges) const;
  // Gather lists for per-edge-end contributions (slot 2 * edge + end) of `edges`.
  GatherLists edgeEndGather(const std::vector<LocalEdge>& edges) const;

  // Moves owned displacements/velocities to the overlap vector (ghosts filled from their owners).
  void importToOverlap(const MultiVector& owned, MultiVector& overlap) const;

  // Collective. Owned values, entity-major, to all values in global order on rank 0 (empty elsewhere), and back.
  std::vector<double> gatherToRoot(Location where, int ncomp, const std::vector<double>& owned) const;
  std::vector<double> scatterFromRoot(Location where, int ncomp, const std::vector<double>& root) const;
  // Collective. A layout of `numGlobal` entities of which this rank owns `ownedIds` (ascending), and the gather of
  // their values (entity-major, in ownedIds order) to rank 0 in global order.
  EntityLayout entityLayout(const std::vector<GO>& ownedIds, long long numGlobal) const;
  std::vector<double> gatherToRoot(const EntityLayout& layout, int ncomp, const std::vector<double>& owned) const;

  // The global mesh arrays needed by output, available on rank 0 only (empty elsewhere).
  const std::vector<std::array<double, 2>>& rootNodes() const { return rootNodes_; }
  const std::vector<std::array<long long, 3>>& rootTriangles() const { return rootTriangles_; }

 private:
  Teuchos::RCP<const Comm> comm_;
  Teuchos::RCP<const Map> ownedNodes_, overlapNodes_, rootNodes0_, ownedElementMap_, rootElements0_;
  using Import = Tpetra::Import<LO, GO, Node>;
  Teuchos::RCP<const Map> ownedMapOf(Location where) const;
  Teuchos::RCP<const Map> rootMapOf(Location where) const;
  // Entity-major values on `from` to `to` through `importer` (collective).
  std::vector<double> transfer(const Teuchos::RCP<const Map>& from, const Teuchos::RCP<const Map>& to,
                               const Import& importer, int ncomp, const std::vector<double>& values) const;

  Teuchos::RCP<const Import> overlapImport_, localElementImport_;
  Teuchos::RCP<const Map> localElementMap_;
  std::vector<GO> localElementGids_;
  // Owned -> rank 0 (gather) and rank 0 -> owned (scatter), for nodes and for elements.
  Teuchos::RCP<const Import> gatherNodes_, scatterNodes_, gatherElements_, scatterElements_;
  Kokkos::View<double* [2], MemSpace> coords_;
  Kokkos::View<LO* [3], MemSpace> elementNodes_;
  Kokkos::View<GO*, MemSpace> elementGlobalIds_;
  Kokkos::View<LO*, MemSpace> ownedElements_;
  GatherLists cornerGather_;
  std::vector<LO> globalToOverlap_;  // -1 for nodes this rank does not see
  std::vector<std::array<double, 2>> rootNodes_;
  std::vector<std::array<long long, 3>> rootTriangles_;
};

}  // namespace fracas
