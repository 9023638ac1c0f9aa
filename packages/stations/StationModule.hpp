#pragma once
// Records the stations of Scene->Stations (see StationRecorder.hpp for stations.h5). A body station's values are
// those of the element that holds it: displacement and velocity interpolated from its three nodes, the element's
// Cauchy stress. Each node's values come from the rank that owns it and the stress from the element's owner, so
// the records are bitwise the same on any rank count. A fault station interpolates the fault's own record (as
// faults.h5 holds it) between the two fault points around it.
#include "fracas/Module.hpp"
#include "fracas/RecordSchedule.hpp"
#include "fracas/elasticity/ElasticityModule.hpp"
#include "fracas/faults/FaultModule.hpp"
#include "fracas/stations/StationPlacement.hpp"
#include "fracas/stations/StationRecorder.hpp"

#include <memory>

namespace fracas::stations {

struct BodyStation {
  StationLayout layout;
  ElementPoint where;
};

struct FaultStation {
  StationLayout layout;
  const faults::FaultModule* fault = nullptr;
  FaultPoint where;
};

class StationModule : public Module {
 public:
  StationModule(double interval, std::vector<BodyStation> body, std::vector<FaultStation> fault,
                const elasticity::ElasticityModule* elasticity);
  std::string name() const override;
  void setup(const SetupContext& context) override;
  void addForces(const StepState&, NodalView) override {}
  bool queuesLoops() const override { return true; }
  void openOutput(const std::string& directory, long resumeAfterStep) override;
  void writeOutput(const StepState& state, long step, bool last) override;
  void resumeOutput(const StepState& state, long step) override;
  void flushOutput() override;
  double recordInterval() const override { return records_.interval(); }
  std::vector<std::pair<std::string, std::string>> derivedQuantities() const override;

  // Collective. On rank 0 the current values of every station (StationRecorder::append's layout); empty elsewhere.
  std::vector<double> rootValues(const StepState& state) const;

 private:
  std::vector<BodyStation> body_;
  std::vector<FaultStation> fault_;
  const elasticity::ElasticityModule* elasticity_;
  const Discretization* mesh_ = nullptr;
  // Per body station: the owned index of each corner node (-1: another rank's) and the local element if owned.
  std::vector<std::array<int, 3>> ownedCorner_;
  std::vector<int> ownedElement_;
  TimedRecords records_;  // no interval: every step
  std::unique_ptr<StationRecorder> recorder_;
};

}  // namespace fracas::stations
