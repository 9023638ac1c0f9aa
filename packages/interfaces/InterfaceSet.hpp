#pragma once
// A set of interfaces between elements that do not share nodes, evaluated by the law of CohesiveLaw.hpp at the
// two ends of each edge (nodal quadrature: each end carries half the edge length h). The damage zone uses one set
// for its cohesive joints; a fault inside a zone uses one without cohesion (friction and contact only).
//
// Geometry: at each end, the opening and slip are the relative displacement of the B node to the A node on the
// current mid-line of the two sides (normal n: outward of A; tangent t: A's counter-clockwise direction), so rigid
// rotations of a fragment open nothing.
// Prestress: the elements carry sigma0 at zero displacement, so an interface at rest must carry sigma0 . n. It does
// so with an initial offset of its opening and slip, never a traction offset (the law keeps its peak at C^p): in
// compression an overlap delta0_n = sigma_n h / p^c, in tension the opening where cohesion equals sigma_n; in
// shear the slip delta0_t where cohesion plus the friction spring equal tau0. An interface whose initial stress
// exceeds its strength is an input error naming where.
// Assembly: every rank with an owned node among an interface's four evaluates it (owner computes, as elements
// do), writes one force per end and side into slots ordered by global interface index, and each owned node sums
// its slots in that order: no atomics, bitwise the same on every rank count and backend. The owner of element A
// evaluates it too and owns its state (energies, traces, checkpoints as an element field on side j of A, restored
// into the other ranks' copies).
// Hand-over: the pairs are fixed, so they hold only while the two sides stay near each other. With a contact
// search over the set (Scene->Contact, Broken interfaces) an end without cohesion (broken, or a fault's) stops
// acting once its two nodes are further apart than its hand-over radius, and the search carries its contact.
// Energy: stored is the law's free energy (the integral of the current, damaged curves, contact and friction
// springs); dissipated is the law's own, integrated as it evolves: cohesion psi0 dD per mode (tensile, shear),
// friction mu p d path. The work of each end's tractions (trapezoidal rule) minus both is the quadrature
// residual, reported on its own so that it cannot hide in (or turn negative) the fracture energies.
#include "fracas/EnergyLedger.hpp"
#include "fracas/Gather.hpp"
#include "fracas/MeshData.hpp"
#include "fracas/Module.hpp"
#include "fracas/interfaces/InterfaceKernel.hpp"

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace fracas::interfaces {

// One interface of the set, with what varies per interface.
struct InterfaceInput {
  InterfaceEdge edge;
  int law = 0;                               // index into the laws
  std::array<double, 2> staticFriction{};    // f_s at each end (a nucleation patch lowers it on a fault)
  double frictionPenalty = 0.0;              // p^f [Pa]
};

// [J/m]. tensile, shear: the cohesion's psi0 dD; friction: mu p d path; residual: work - stored -
// dissipated, the trapezoidal rule's error where the curves bend or kink (elastic branch, peak, D = 1, contact,
// stick and slip), so that the balance still closes.
struct InterfaceEnergy {
  double stored = 0.0, tensile = 0.0, shear = 0.0, friction = 0.0, residual = 0.0;
};

// The p^f of a cohesive interface: tau_p / (2 C_II^p) p^c, so cohesion and friction peak at the same slip; with
// no initial pressure (tau_p = 0) a floor of 1 % of p^c keeps the spring finite.
double cohesiveFrictionPenalty(double staticFriction, double normalStress, const CohesiveParameters& cohesion);

class InterfaceSet {
 public:
  // `mesh`: the whole mesh (for each interface's edge in element A). `ruptureThreshold`: slip rate [m/s] that marks
  // an end's rupture time (used by faults).
  InterfaceSet(std::string label, std::vector<InterfaceLaw> laws, std::vector<InterfaceInput> interfaces,
               const MeshData& mesh, double ruptureThreshold = 1e-3);

  // Selects the interfaces that reach an owned node or whose element A this rank owns, solves the prestress
  // offsets, registers the state.
  void setup(const SetupContext& context);
  void addForces(const StepState& state, NodalView force);
  void addSpringStiffness(Kokkos::View<double*, MemSpace> rowSum) const;
  // This rank's share (interfaces whose element A it owns).
  InterfaceEnergy energy(const StepState& state) const;

  size_t numGlobal() const { return inputs_.size(); }
  const std::vector<InterfaceInput>& inputs() const { return inputs_; }
  // Reference position of end k (0, 1) of global interface g.
  const std::array<double, 2>& endPoint(size_t g, int k) const { return endPoints_[g][k]; }
  double edgeLength(size_t g) const {
    return std::hypot(endPoints_[g][1][0] - endPoints_[g][0][0], endPoints_[g][1][1] - endPoints_[g][0][1]);
  }
  size_t numLocal() const { return localToGlobal_.size(); }
  // Its arrays on this rank, per local interface.
  MemoryUse memoryUse() const {
    return {viewBytes(nodes_, law_, ownedA_, length_, offsetN_, offsetT_, frictionPenalty_, constants_, staticFriction_,
                      handover_, endState_, endRecord_, interfaceState_, initialEnergy_, slotForce_, gather_.offsets,
                      gather_.slots, gather_.rows),
            numLocal(), "interface"};
  }

  // Hands ends over to a contact search (before setup): an end without cohesion (broken, or a fault's) stops
  // acting once its two nodes are more than radius[g][k] apart; they meet other elements' faces by then.
  void enableHandover(std::vector<std::array<double, 2>> radius);
  // Global ids of the interfaces whose element A this rank owns and that hold no cohesion: friction-only ones and
  // broken ones (both ends at D = 1). Ascending.
  std::vector<size_t> ownedCohesionless() const;
  double largestStiffness() const { return largestStiffness_; }  // [Pa], p^c or p^c + p^f
  double smallestLength() const { return smallestLength_; }       // [m], over the whole set

  // Collective; the results are on rank 0 only (empty elsewhere), in global interface order.
  // Per end (2 per interface) kEndDiagnostics values: slip and opening without the offsets [m], slip rate [m/s],
  // shear traction (cohesion + friction, along the slip) and normal traction (tension positive) [Pa], rupture time
  // [s] (-1 before), as of the last force evaluation.
  static constexpr int kEndDiagnostics = 6;
  std::vector<double> rootEndDiagnostics() const;
  // Per interface 4 values: weakening time, break time (-1 before), mean D of the ends, D^T (D-weighted).
  std::vector<double> rootTraceValues() const;
  // Collective. Per owned element (ownedElements() order): the mean over its three sides of the damage D of the
  // interface on that side (the mean of its two ends), a side without an interface counting as intact.
  std::vector<double> ownedElementDamage() const;
  // Per interface 2 values: the cohesion dissipated so far, tensile and shear, both ends [J/m].
  std::vector<double> rootCohesionDissipation() const;

 private:
  void selectLocal(const Discretization& mesh);
  // Per global interface: opening and slip offsets, friction stick, cohesive shear and normal stress at rest;
  // the stored energy at rest (normal, cohesive shear, friction).
  void solveOffsets(const InitialStress& stress, std::vector<std::array<double, 5>>& offsets,
                    std::vector<std::array<double, 3>>& initialEnergy) const;
  void registerState(StateRegistry& registry);
  // Owned element values (3 edges x ncomp per owned element) from per-local-interface values, and back on rank 0
  // to per-global-interface values.
  std::vector<double> ownedElementLayout(int ncomp, const std::vector<double>& perLocal) const;
  std::vector<double> rootPerInterface(int ncomp, const std::vector<double>& perLocal) const;
  EntityLayout ownedInterfaces_;  // the interfaces whose element A this rank owns, for gathers to rank 0
  std::vector<double> hostEndState() const;

  std::string label_;
  std::vector<InterfaceLaw> laws_;
  std::vector<InterfaceInput> inputs_;
  std::vector<int> edgeInA_;  // per global interface: the side j of element A (nodes j, j + 1)
  std::vector<std::array<std::array<double, 2>, 2>> endPoints_;
  std::vector<std::array<double, 2>> handoverRadius_;  // per global interface and end; empty: never
  double ruptureThreshold_;
  const Discretization* mesh_ = nullptr;
  double largestStiffness_ = 0.0, smallestLength_ = 0.0;

  std::vector<size_t> localToGlobal_;  // ascending
  std::vector<LO> localElementA_;      // local element index of A
  std::vector<LO> ownedIndexA_;        // index of A in ownedElements(), -1 for a ghost
  Kokkos::View<int* [4], MemSpace> nodes_;  // a0, a1, b0, b1 (overlap ids)
  Kokkos::View<int*, MemSpace> law_, ownedA_;  // law index; 1 if this rank owns element A (energy counts it)
  Kokkos::View<InterfaceLaw*, MemSpace> lawTable_;
  Kokkos::View<double*, MemSpace> length_, offsetN_, offsetT_, frictionPenalty_;
  InterfaceConstantsView<MemSpace> constants_;  // interfaceConstants of each
  Kokkos::View<double* [2], MemSpace> staticFriction_, handover_;
  EndStateView<MemSpace> endState_;                // (2 i + k, EndField)
  Kokkos::View<double**, MemSpace> endRecord_;     // (2 i + k, EndRecordField)
  Kokkos::View<double**, MemSpace> interfaceState_;  // (i, InterfaceField)
  Kokkos::View<double* [3], MemSpace> initialEnergy_;  // stored energy of each end at rest (normal, cohesive
                                                      // shear, friction) [J/m]
  Kokkos::View<double* [2], MemSpace> slotForce_;    // 4 i + 2 k + side (0: A, 1: B)
  GatherLists gather_;
};

}  // namespace fracas::interfaces
