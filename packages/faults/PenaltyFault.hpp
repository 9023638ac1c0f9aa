#pragma once
// A fault by penalty contact and elastic friction, as the paper's FDEM code treats its main fault. The two sides
// are separate surfaces (the mesh is split along the fault line); they interact node-to-segment:
//   - each fault node of one side is paired with the point of the other side's polyline (the segments between
//     consecutive nodes of that side, in fault order, fault tips included) that currently faces it: the closest
//     point of the deformed segments, searched around the segment it faced at the previous step, so the pairing
//     follows slip of many elements;
//   - normal: a penalty p^c / h per unit length on interpenetration, nothing in opening;
//   - tangential: an elastic friction spring p^f / h on the relative tangential displacement since sticking,
//     capped by mu(D) times the normal traction, mu(D) = f_s - (f_s - f_d) min(D, D_c) / D_c, D the accumulated
//     sliding (the spring's plastic slip path);
//   - the force on the node is applied with the opposite sign to the facing segment's two nodes, by the linear
//     shape weights, so momentum is conserved exactly.
// Symmetry: two passes, plus nodes against the minus polyline and minus nodes against the plus polyline, each
// with half the node's length, summed. Neither side is master, the answer does not depend on which side the
// normal points to, and both passes conserve momentum.
// The initial state is at rest: each node's springs start with the resolved initial tractions sigma0 . n
// (compression -sigma_n and shear tau0) as reference tractions, i.e. as if preloaded by an initial overlap and an
// initial elastic friction displacement.
// Every node of the fault (both sides and the tips) is owned by one rank (FaultFactory ties them all to the first
// pair), so a pairing never crosses ranks; the forces are summed in a fixed order (deterministic at any rank
// count). Past an end of a fault that reaches the outer boundary a node's contact fades out over its length.
// The springs stiffen the fault nodes: their Gershgorin rows go to the integrator (addSpringStiffness), which
// bounds omega^2 <= omega_elastic^2 + max(row / mass).
// Caveat: in long sliding of an undamped finite body, friction on a stiff penalty (p^c >~ 100 E) pumps its
// vibrations into rattling on the fault more readily than split nodes do; light stiffness damping keeps it down
// (tests/physics/test_penalty_fault.cpp). The rupture scenes (absorbing sides, metres of slip) do not show it.
#include "fracas/faults/FaultModule.hpp"
#include "fracas/mesh/FaultSplit.hpp"

#include <Teuchos_ParameterList.hpp>

#include <memory>

namespace fracas::faults {

struct PenaltyParameters {
  double normalPenalty;    // p^c [Pa]
  double frictionPenalty;  // p^f [Pa]
};

// The penalties of Scene->Faults->NAME (already validated by parseFault): p^c = 'Penalty factor' E,
// p^f = 'Friction penalty factor' p^c.
PenaltyParameters penaltyParameters(const Teuchos::ParameterList& list, const Material& material);

class PenaltyFault : public FaultModule {
 public:
  // `line`: the fault line (plus and minus ids, tips included); `nodes`: its split pairs in the same order;
  // `peakFriction`: f_s of each split pair.
  PenaltyFault(FaultSpec spec, PenaltyParameters penalty, SplitLine line, std::vector<FaultNode> nodes,
               std::vector<double> peakFriction, std::vector<std::pair<std::string, std::string>> derived);
  std::string name() const override { return "fault '" + spec_.name + "' (penalty)"; }

  void setup(const SetupContext& context) override;
  void addSpringStiffness(Kokkos::View<double*, MemSpace> rowSum) const override;
  std::string springBoundReason() const override { return springReason_; }
  void addForces(const StepState& state, NodalView force) override;
  void accumulate(const StepState& state) override;
  void addEnergy(const StepState& state, EnergyLedger& ledger) const override;

  // Owned values, entity-major over the owned nodes (plus nodes carry them, others 0), as SplitNodeFault: slip,
  // slip rate (plus relative to the minus point facing it), shear and normal traction (tension positive; the
  // fault force on the plus node over its length, both passes), rupture time (-1 before).
  std::vector<double> ownedDiagnostics(const StepState& state) const override;

 private:
  void registerState(StateRegistry& registry);
  void computeSpringRows(const SetupContext& context);

  PenaltyParameters penalty_;
  SplitLine line_;
  bool mine_ = false;  // this rank owns the fault
  std::vector<std::pair<int, double>> springRows_;  // owned local id, Gershgorin row of the springs
  std::string springReason_;

  // The line (tips included), in fault order: owned local ids of both sides, reference arc length.
  Kokkos::View<int*, MemSpace> linePlus_, lineMinus_;
  Kokkos::View<double*, MemSpace> along_;
  // Slaves: q < ns are the plus nodes (pass A, against the minus polyline), q >= ns the minus nodes (pass B).
  Kokkos::View<int*, MemSpace> slaveLine_;  // the slave's index on the line
  Kokkos::View<double*, MemSpace> length_, kn_, kt_, fs_;
  // Reference traction on the plus side, as a vector: the node's share of sigma0 . n (area-weighted normals of
  // its two segments) over its length, so that the rest state is exact on a bent fault too; the law resolves it
  // on the facing segment.
  Kokkos::View<double* [2], MemSpace> tractionRef_;
  // State per slave: facing segment, stick point (relative tangential coordinate), slip path, friction work,
  // and what the last force evaluation found (for output and the rupture time).
  Kokkos::View<int*, MemSpace> segment_;
  Kokkos::View<double*, MemSpace> stick_, path_, work_, xi_, rel_, tn_, tt_;
  Kokkos::View<double* [2], MemSpace> slaveForce_;  // last force on the plus side of each pairing
  Kokkos::View<double*, MemSpace> ruptureTime_;     // per split pair, from the plus side
  Kokkos::View<double* [2], MemSpace> lineForce_;   // fault force on line node j (plus: j, minus: nLine + j)
};

}  // namespace fracas::faults
