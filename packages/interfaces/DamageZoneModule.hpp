#pragma once
// The damage zone's cohesive joints as a physics module: forces through an InterfaceSet, the off-fault energy
// entries (tensile and shear cohesion, friction, the work's quadrature residual, stored springs), and the
// fracture traces (TraceWriter).
#include "fracas/interfaces/DamageParameters.hpp"
#include "fracas/interfaces/InterfaceSet.hpp"
#include "fracas/interfaces/TraceWriter.hpp"
#include "fracas/RecordSchedule.hpp"

#include <memory>

namespace fracas::interfaces {

class DamageZoneModule : public Module {
 public:
  // `traceInterval`: simulated time between trace snapshots [s], at its multiples (RecordSchedule); 0: at the end
  // of the run only.
  DamageZoneModule(InterfaceSet interfaces, DamageParameters parameters, double traceInterval,
                   std::vector<std::pair<std::string, std::string>> derived);
  std::string name() const override;

  void setup(const SetupContext& context) override;
  void addForces(const StepState& state, NodalView force) override { interfaces_.addForces(state, force); }
  bool queuesLoops() const override { return true; }
  void addSpringStiffness(Kokkos::View<double*, MemSpace> rowSum) const override {
    interfaces_.addSpringStiffness(rowSum);
  }
  std::string springBoundReason() const override;
  MemoryUse memoryUse() const override { return interfaces_.memoryUse(); }
  void addEnergy(const StepState& state, EnergyLedger& ledger) const override;
  void openOutput(const std::string& directory, long resumeAfterStep) override;
  void resumeOutput(const StepState& state, long step) override;
  void writeOutput(const StepState& state, long step, bool last) override;
  double recordInterval() const override { return traceInterval_; }
  std::vector<std::pair<std::string, std::string>> derivedQuantities() const override { return derived_; }
  const InterfaceSet& interfaces() const { return interfaces_; }
  const DamageParameters& parameters() const { return parameters_; }
  InterfaceSet& interfaces() { return interfaces_; }

 private:
  InterfaceSet interfaces_;
  DamageParameters parameters_;
  double traceInterval_;
  std::vector<std::pair<std::string, std::string>> derived_;
  std::unique_ptr<TraceWriter> traces_;
  // rootValues, current: rank 0's trace values (rootTraceValues), blended at a trace time and of the step itself.
  void writeTraces(std::vector<double> rootValues, const std::vector<double>& current, double time, long step);

  TimedRecords records_;
};

}  // namespace fracas::interfaces
