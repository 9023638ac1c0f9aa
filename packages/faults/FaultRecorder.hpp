#pragma once
// The fault time series in <run>/faults.h5, one group per fault (written by rank 0 only):
//   nodes           N x 3: x, y, distance along the fault [m]
//   time, step      T
//   slip, slip_rate, shear_traction, normal_traction   T x N  (m, m/s, Pa, Pa; normal traction tension positive)
//   rupture_time    N: first time the slip rate exceeded the threshold [s], -1 where it has not
// Datasets grow by one row per record; a resumed run drops the rows after its restart step.
#include "fracas/faults/FaultNodes.hpp"
#include "fracas/output/SeriesFile.hpp"

#include <string>
#include <vector>

namespace fracas::faults {

class FaultRecorder {
 public:
  FaultRecorder(const std::string& file, const std::string& fault, const std::vector<FaultNode>& nodes,
                double ruptureThreshold, long resumeAfterStep);
  // values: N x 4 (slip, slip rate, shear traction, normal traction), in fault order. Kept in memory and written
  // by `flush` or when SeriesFlushPolicy says so (a file opening per record cost more than the steps of a quick
  // scene).
  void append(long step, double time, const std::vector<double>& values, const std::vector<double>& ruptureTime);
  void flush();

 private:
  std::string file_, group_;
  size_t numNodes_;
  std::vector<double> steps_, times_;
  std::vector<std::vector<double>> rows_;
  std::vector<double> latestRupture_;
  SeriesFlushPolicy flushPolicy_;
};

}  // namespace fracas::faults
