#pragma once
// A fault inside a damage zone. The zone has already given every triangle there its own nodes, so the fault is
// the zone's interfaces on the fault line, claimed by the fault and run without cohesion: contact by the penalty
// p^c and the fault's slip-weakening friction with an elastic spring p^f, on fixed node pairs (the pairs stay
// valid while the slip is small against the element size; large sliding is the contact search's job).
// Its time series are the same as the other methods': per point of the fault line, the average over the
// interface ends that meet there (slip of the plus side relative to the minus side, as SplitNodeFault).
#include "fracas/faults/FaultModule.hpp"
#include "fracas/interfaces/InterfaceSet.hpp"

namespace fracas::faults {

class InterfaceFault : public FaultModule {
 public:
  // `vertexOfEnd`: for each interface of `interfaces` (in its order) the fault point of its ends 0 and 1.
  InterfaceFault(FaultSpec spec, std::vector<FaultNode> points, std::vector<double> peakFriction,
                 std::vector<std::pair<std::string, std::string>> derived, interfaces::InterfaceSet interfaces,
                 std::vector<std::array<int, 2>> vertexOfEnd);
  std::string name() const override { return "fault '" + spec_.name + "' (damage-zone interfaces)"; }

  void setup(const SetupContext& context) override;
  void addForces(const StepState& state, NodalView force) override { interfaces_.addForces(state, force); }
  bool queuesLoops() const override { return true; }
  void addSpringStiffness(Kokkos::View<double*, MemSpace> rowSum) const override {
    interfaces_.addSpringStiffness(rowSum);
  }
  std::string springBoundReason() const override;
  MemoryUse memoryUse() const override { return interfaces_.memoryUse(); }
  void addEnergy(const StepState& state, EnergyLedger& ledger) const override;
  void rootRecord(const StepState& state, std::vector<double>& values, std::vector<double>& rupture) const override;
  // The contact search takes over its ends after large sliding (interfaces::InterfaceSet::enableHandover).
  interfaces::InterfaceSet& interfaces() { return interfaces_; }

 private:
  interfaces::InterfaceSet interfaces_;
  std::vector<std::array<int, 2>> vertexOfEnd_;
};

}  // namespace fracas::faults
