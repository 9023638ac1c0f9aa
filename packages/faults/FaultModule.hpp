#pragma once
// What every fault method shares: its parameters and nodes, the --check lines, and the fault time series
// (faults.h5, see FaultRecorder) written from each method's diagnostics at the fault's own interval.
#include "fracas/faults/FaultNodes.hpp"
#include "fracas/faults/FaultParameters.hpp"
#include "fracas/faults/FaultRecorder.hpp"
#include "fracas/Module.hpp"
#include "fracas/RecordSchedule.hpp"

#include <memory>

namespace fracas::faults {

class FaultModule : public Module {
 public:
  // `peakFriction` holds f_s of each node (the nucleation patch lowers it).
  FaultModule(FaultSpec spec, std::vector<FaultNode> nodes, std::vector<double> peakFriction,
              std::vector<std::pair<std::string, std::string>> derived)
      : spec_(std::move(spec)), nodes_(std::move(nodes)), peakFriction_(std::move(peakFriction)),
        derived_(std::move(derived)) {}

  void openOutput(const std::string& directory, long resumeAfterStep) override;
  void writeOutput(const StepState& state, long step, bool last) override;
  void resumeOutput(const StepState& state, long step) override;
  void flushOutput() override;
  double recordInterval() const override { return spec_.outputInterval; }
  std::vector<std::pair<std::string, std::string>> derivedQuantities() const override { return derived_; }
  SummaryNumbers summaryNumbers() const override { return {"faults", spec_.name, spec_.scales}; }

  // Owned values, entity-major over the owned nodes (plus nodes carry them, others 0): slip, slip rate, shear
  // traction (the shear stress the fault carries, sigma0 . n . t when locked), normal traction (tension
  // positive), rupture time (-1 before).
  // (Methods whose fault is not one node pair per point override rootRecord instead and leave this empty.)
  virtual std::vector<double> ownedDiagnostics(const StepState& state) const { return {}; }
  static constexpr int diagnosticColumns = 5;
  // The points of the time series, in fault order (position, along, normal, tangent, length).
  const std::vector<FaultNode>& points() const { return nodes_; }
  const std::string& faultName() const { return spec_.name; }

  // Collective. On rank 0, one record of the time series in fault order: `values` N x 4 (slip, slip rate, shear
  // traction, normal traction) and `rupture` N (rupture time, -1 before); both empty elsewhere. The default
  // gathers ownedDiagnostics() from the plus nodes.
  virtual void rootRecord(const StepState& state, std::vector<double>& values, std::vector<double>& rupture) const;

  // On rank 0, the rupture times (-1 before) of the points at the latest record (empty elsewhere); on every rank,
  // how many records this run has taken, so a reader sees whether they are new.
  const std::vector<double>& latestRuptureTimes() const { return latestRupture_; }
  long recordsTaken() const { return recordsTaken_; }
  // The points inside the nucleation patch (their peak friction lowered): where the rupture starts at t = 0.
  std::vector<std::array<double, 2>> nucleationPoints() const;

 protected:
  FaultSpec spec_;
  std::vector<FaultNode> nodes_;
  std::vector<double> peakFriction_;
  std::vector<std::pair<std::string, std::string>> derived_;
  const Discretization* mesh_ = nullptr;  // set by the method's setup

 private:
  // Collective: on rank 0 the record's values (N x 4) followed by the rupture times (N); empty elsewhere.
  std::vector<double> recordValues(const StepState& state) const;

  std::unique_ptr<FaultRecorder> recorder_;
  TimedRecords records_{spec_.outputInterval, 5};  // default interval: every 5 steps
  std::vector<double> latestRupture_;
  long recordsTaken_ = 0;
};

}  // namespace fracas::faults
