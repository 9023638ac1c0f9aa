#include "fracas/faults/FaultModule.hpp"

#include <algorithm>
#include <cmath>

namespace fracas::faults {

void FaultModule::openOutput(const std::string& directory, long resumeAfterStep) {
  if (mesh_->rank() == 0)
    recorder_ = std::make_unique<FaultRecorder>(directory + "/faults.h5", spec_.name, nodes_, spec_.ruptureThreshold,
                                                resumeAfterStep);
}

const RecordSchedule& FaultModule::schedule(double dt) {
  // Default interval: every 5 steps.
  if (!schedule_) schedule_.emplace(spec_.outputInterval, dt, 5);
  return *schedule_;
}

void FaultModule::writeOutput(const StepState& state, long step, bool last) {
  const RecordSchedule& when = schedule(state.dt);
  const RecordSchedule::Due due = when.due(step, state.time, last);
  if (due.record) record(state, step, due, last);
  if (when.keepForNext(step, state.time)) keep(state);
}

void FaultModule::flushOutput() {
  if (recorder_) recorder_->flush();
}

void FaultModule::resumeOutput(const StepState& state, long step) {
  if (schedule(state.dt).keepForNext(step, state.time)) keep(state);
}

void FaultModule::keep(const StepState& state) {
  std::vector<double> values, rupture;
  rootRecord(state, values, rupture);
  blend_.keep(std::move(values));
}

void FaultModule::record(const StepState& state, long step, const RecordSchedule::Due& due, bool last) {
  std::vector<double> values, rupture;
  rootRecord(state, values, rupture);
  ++recordsTaken_;
  if (mesh_->rank() != 0) return;
  values = blend_.blend(std::move(values), due.weight);
  // A point that ruptured after the record time had not yet ruptured at it.
  for (double& t : rupture)
    if (t > due.time) t = -1.0;
  recorder_->append(step, due.time, values, rupture);
  if (last) recorder_->flush();
  latestRupture_ = std::move(rupture);
}

std::vector<std::array<double, 2>> FaultModule::nucleationPoints() const {
  std::vector<std::array<double, 2>> points;
  for (size_t k = 0; k < nodes_.size(); ++k)
    if (peakFriction_[k] < spec_.staticFriction) points.push_back(nodes_[k].position);
  return points;
}

void FaultModule::rootRecord(const StepState& state, std::vector<double>& values, std::vector<double>& rupture) const {
  constexpr int columns = diagnosticColumns;
  const auto all = mesh_->gatherToRoot(Location::Node, columns, ownedDiagnostics(state));
  values.clear();
  rupture.clear();
  if (mesh_->rank() != 0) return;
  for (const auto& node : nodes_) {
    const double* row = &all[columns * node.plus];
    values.insert(values.end(), row, row + 4);
    rupture.push_back(row[4]);
  }
}

}  // namespace fracas::faults
