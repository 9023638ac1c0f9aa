#include "fracas/faults/FaultModule.hpp"

#include <algorithm>
#include <cmath>

namespace fracas::faults {

void FaultModule::openOutput(const std::string& directory, long resumeAfterStep) {
  if (mesh_->rank() == 0)
    recorder_ = std::make_unique<FaultRecorder>(directory + "/faults.h5", spec_.name, nodes_, spec_.ruptureThreshold,
                                                resumeAfterStep);
}

std::vector<double> FaultModule::recordValues(const StepState& state) const {
  std::vector<double> values, rupture;
  rootRecord(state, values, rupture);
  values.insert(values.end(), rupture.begin(), rupture.end());
  return values;
}

void FaultModule::writeOutput(const StepState& state, long step, bool last) {
  records_.offer(step, state.time, state.dt, last, [&] { return recordValues(state); },
                 [&](const RecordSchedule::Due& due, std::vector<double> blended, const std::vector<double>& current) {
                   ++recordsTaken_;
                   if (mesh_->rank() != 0) return;
                   const size_t n = nodes_.size();
                   blended.resize(4 * n);
                   // A point that ruptured after the record time had not yet ruptured at it.
                   std::vector<double> rupture(current.begin() + 4 * n, current.end());
                   for (double& t : rupture)
                     if (t > due.time) t = -1.0;
                   recorder_->append(step, due.time, blended, rupture);
                   if (last) recorder_->flush();
                   latestRupture_ = std::move(rupture);
                 });
}

void FaultModule::resumeOutput(const StepState& state, long step) {
  records_.resume(step, state.time, state.dt, [&] { return recordValues(state); });
}

void FaultModule::flushOutput() {
  if (recorder_) recorder_->flush();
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
