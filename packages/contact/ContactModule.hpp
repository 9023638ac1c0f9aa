#pragma once
// General contact between pieces that the fixed interface pairs do not cover: bodies or fragments that meet
// after moving further than an element, broken damage-zone interfaces and faults inside the zone whose sides
// slide past their partners. The surfaces are boundary edge sets (searched from the start) and the faces of
// interface sets (searched once the interface holds no cohesion); a slave node inside another body's triangle
// meets its nearest active face (TriangleSearch, each step) and the pair acts as ContactKernel.hpp says. Two
// passes with half weight each (every face's nodes are slaves), so no surface is master. An interface end
// hands over to the search beyond its twin radius (ContactSurfaces.hpp), so pair and search never act at once.
// Parallel: the active surfaces are few and change rarely, so they are replicated: each step every rank gathers
// the active nodes' displacements, runs the same search and the same pair kernel, and adds the forces on its
// owned nodes in pair order. Bitwise the same at any rank count; the cost grows with the active surface only.
// The app adds this module only for a Scene->Contact sublist: scenes whose pieces stay next to their interface
// partners (every planar and slightly bent rupture scene) pay nothing for a search.
#include "fracas/contact/ContactKernel.hpp"
#include "fracas/contact/ContactSurfaces.hpp"
#include "fracas/Module.hpp"

#include <array>
#include <string>
#include <vector>

namespace fracas::interfaces {
class InterfaceSet;
}

namespace fracas::contact {

class ContactModule : public Module {
 public:
  // `sets`: the interface sets whose faces `surfaces` holds (set s of a face is sets[s]).
  ContactModule(ContactSurfaces surfaces, std::vector<const interfaces::InterfaceSet*> sets,
                std::vector<std::string> surfaceNames, ContactFriction friction);
  std::string name() const override;

  void setup(const SetupContext& context) override;
  void addForces(const StepState& state, NodalView force) override;
  void addSpringStiffness(Kokkos::View<double*, MemSpace> rowSum) const override;
  std::string springBoundReason() const override;
  void addEnergy(const StepState& state, EnergyLedger& ledger) const override;

  // The pairs of the last search, and the faces in the search (the same on every rank), for tests and benchmarks.
  size_t activePairs() const { return numPairs_; }
  size_t activeFaces() const { return numActiveFaces_; }

 private:
  void activateFace(int face);
  bool activateSeparatedInterfaces();  // collective; true if faces joined
  void rebuildActiveLists();           // collective (the gather order)
  void gatherDisplacements(const ConstNodalView& u);  // collective
  void replicateRestoredState();       // collective
  void registerState(StateRegistry& registry);

  ContactSurfaces surfaces_;
  std::vector<const interfaces::InterfaceSet*> sets_;
  std::vector<std::string> surfaceNames_;
  ContactFriction friction_;
  const Discretization* mesh_ = nullptr;

  std::vector<int> ownedLocal_;                 // per contact node: owned local id, -1 if another rank owns it
  std::vector<std::vector<char>> separated_;    // per set and global interface: its faces are in the search
  std::vector<char> activeFace_, activeTriangle_, activeNode_, isSlave_, fresh_;
  std::vector<int> activeTriangles_, activeNodes_, slaves_;  // ascending
  // Per-step scratch, kept to avoid a mesh-sized allocation each step: current positions, in contact this step.
  std::vector<std::array<double, 2>> positions_;
  std::vector<char> inContact_;
  std::vector<int> ownedActive_;  // this rank's active nodes, ascending
  std::vector<int> gatherOrder_;  // the node of each gathered displacement (rank-major)
  std::vector<int> gatherCounts_;  // values each rank sends in the displacement gather
  size_t numActiveFaces_ = 0;
  bool restored_ = false;         // state from a checkpoint, to replicate at the first step
  std::vector<double> restoredActive_;

  // Replicated per contact node (see ContactPairKernel).
  Kokkos::View<double* [2], MemSpace> reference_, displacement_, previous_;
  Kokkos::View<double*, MemSpace> length_, stiffness_, penalty_, stick_, path_, work_;
  // The pairs of the current step (the first numPairs_ rows); capacity kept across steps.
  Kokkos::View<int* [3], MemSpace> pairNodes_;
  Kokkos::View<double* [2], MemSpace> pairForce_;
  Kokkos::View<double*, MemSpace> pairXi_, pairEnergy_;
  size_t numPairs_ = 0;
};

}  // namespace fracas::contact
