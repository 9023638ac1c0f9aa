#pragma once
// Multi-rate stepping's split of the elements (ExplicitIntegrator.hpp): each rate computes the elements that
// touch one of its nodes and gathers them onto its nodes only. An element with nodes of both rates is computed at
// both; its dissipation is counted at the fast rate (the power sampled at every short step), that of an element
// with slow nodes only at the slow one.
#include "fracas/Discretization.hpp"

#include <Kokkos_Core.hpp>

#include <vector>

namespace fracas::elasticity {

struct RateElements {
  Kokkos::View<int*, MemSpace> blocks;       // the blocks of kBlockElements local elements that this rate computes
  GatherLists gather;                        // the corner gather of this rate's owned nodes (other rows empty)
  Kokkos::View<int*, MemSpace> dissipating;  // the positions k in ownedElements() whose dissipation it counts
  Kokkos::View<int*, MemSpace> nodes;        // its owned nodes
};

struct ElementRates {
  RateElements fast, slow;
  std::vector<char> slowElements;  // per local element, whether it has a slow node (the slow rate computes it)
};

// fastNodes: per overlap node, whether it moves at the fast rate (the same on every rank for a node).
ElementRates splitElementsByRate(const Discretization& mesh, const Kokkos::View<const char*, MemSpace>& fastNodes);

}  // namespace fracas::elasticity
