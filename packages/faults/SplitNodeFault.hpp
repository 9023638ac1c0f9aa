#pragma once
// A fault by the traction-at-split-nodes method (Andrews 1999; Day et al. 2005). Each fault node is two nodes,
// plus and minus, owned by the same rank. After all other forces are summed, the traction that would keep the
// pair stuck (no relative tangential velocity, no gap) is computed from both nodes' forces, velocities and
// masses; the normal part is kept when compressive (contact) and dropped in tension (opening); the tangential
// part is capped by linear slip-weakening friction mu(D) = f_s - (f_s - f_d) min(D, D_c) / D_c times the normal
// traction, D being the accumulated slip path. No penalty: the elastic time step stays the limit.
#include "fracas/faults/FaultModule.hpp"

namespace fracas::faults {

class SplitNodeFault : public FaultModule {
 public:
  using FaultModule::FaultModule;
  std::string name() const override { return "fault '" + spec_.name + "' (split nodes)"; }

  void setup(const SetupContext& context) override;
  void addForces(const StepState&, NodalView) override {}
  bool hasCouplingForces() const override { return true; }
  void addCouplingForces(const StepState& state, NodalView force, Kokkos::View<const double*, MemSpace> mass,
                         Kokkos::View<const double* [3], MemSpace> dashpots) override;
  void accumulate(const StepState& state) override;
  void addEnergy(const StepState& state, EnergyLedger& ledger) const override;
  std::vector<double> ownedDiagnostics(const StepState& state) const override;

 private:
  void registerState(StateRegistry& registry);

  // Owned pairs, in fault order.
  Kokkos::View<int*, MemSpace> plus_, minus_;
  Kokkos::View<double*, MemSpace> length_, fs_;
  Kokkos::View<double* [2], MemSpace> normal_, tangent_;
  Kokkos::View<double*, MemSpace> slipPath_, lastSlip_, tractionN_, tractionT_, ruptureTime_, work_;
  Kokkos::View<double*, MemSpace> lastRate_;  // |slip rate| at the previous step, to place the rupture time in it
};

}  // namespace fracas::faults
