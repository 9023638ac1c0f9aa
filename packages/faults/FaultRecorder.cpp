#include "fracas/faults/FaultRecorder.hpp"

#include "fracas/output/SeriesFile.hpp"

namespace fracas::faults {

namespace {

const char* const seriesNames[] = {"slip", "slip_rate", "shear_traction", "normal_traction"};
const char* const seriesUnits[] = {"m", "m/s", "Pa", "Pa"};

}  // namespace

FaultRecorder::FaultRecorder(const std::string& file, const std::string& fault, const std::vector<FaultNode>& nodes,
                             double ruptureThreshold, long resumeAfterStep)
    : file_(file), group_(fault), numNodes_(nodes.size()) {
  const size_t n = numNodes_;
  if (resumeAfterStep >= 0 && SeriesGroup::exists(file_, group_)) {
    // Keep the records up to the restart step.
    SeriesGroup existing(file_, group_, false);
    const std::vector<double> steps = existing.read("step");
    size_t keep = 0;
    while (keep < steps.size() && steps[keep] <= resumeAfterStep) ++keep;
    existing.truncateRows("time", keep, 0);
    existing.truncateRows("step", keep, 0);
    for (const char* name : seriesNames) existing.truncateRows(name, keep, n);
    return;
  }
  SeriesGroup g(file_, group_, true);
  std::vector<double> xyz;
  for (const auto& node : nodes) xyz.insert(xyz.end(), {node.position[0], node.position[1], node.along});
  g.writeFixed("nodes", xyz, n, 3, "m");
  g.createSeries("time", 0, "s");
  g.createSeries("step", 0, "1");
  for (int c = 0; c < 4; ++c) g.createSeries(seriesNames[c], n, seriesUnits[c]);
  g.setAttribute("rupture_threshold", ruptureThreshold);
  g.setAttribute("rupture_threshold_unit", std::string("m/s"));
}

void FaultRecorder::append(long step, double time, const std::vector<double>& values,
                           const std::vector<double>& ruptureTime) {
  steps_.push_back(static_cast<double>(step));
  times_.push_back(time);
  rows_.push_back(values);
  latestRupture_ = ruptureTime;
  flushPolicy_.recorded(rows_.size());
  if (flushPolicy_.due(rows_.size())) flush();
}

void FaultRecorder::flush() {
  if (rows_.empty()) return;
  SeriesGroup g(file_, group_, false);
  std::vector<double> column(numNodes_);
  for (size_t r = 0; r < rows_.size(); ++r) {
    g.appendRow("time", &times_[r], 0);
    g.appendRow("step", &steps_[r], 0);
    for (int c = 0; c < 4; ++c) {
      for (size_t i = 0; i < numNodes_; ++i) column[i] = rows_[r][4 * i + c];
      g.appendRow(seriesNames[c], column.data(), numNodes_);
    }
  }
  g.writeFixed("rupture_time", latestRupture_, numNodes_, 0, "s");
  steps_.clear();
  times_.clear();
  rows_.clear();
}

}  // namespace fracas::faults
