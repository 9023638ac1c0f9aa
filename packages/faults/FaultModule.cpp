#include "fracas/faults/FaultModule.hpp"

#include <algorithm>
#include <cmath>

namespace fracas::faults {

void FaultModule::openOutput(const std::string& directory, long resumeAfterStep) {
  if (mesh_->rank() == 0)
    recorder_ = std::make_unique<FaultRecorder>(directory + "/faults.h5", spec_.name, nodes_, spec_.ruptureThreshold,
                                                resumeAfterStep);
}

void FaultModule::writeOutput(const StepState& state, long step, bool last) {
  // Default interval: every 5 steps.
  if (recordEvery_ == 0)
    recordEvery_ = spec_.outputInterval > 0.0 ? std::max(1L, std::lround(spec_.outputInterval / state.dt)) : 5;
  if (step % recordEvery_ != 0 && !last) return;
  std::vector<double> values, rupture;
  rootRecord(state, values, rupture);
  ++recordsTaken_;
  if (mesh_->rank() != 0) return;
  recorder_->append(step, state.time, values, rupture);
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
