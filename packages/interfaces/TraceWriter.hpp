#pragma once
// Fracture traces as a time series: at every trace time, every interface that has reached its strength (D > 0),
// written by rank 0 into
//   <run>/traces.h5   /snapshots/NNNNNN   one group per trace time, attributes time (s) and step, holding
//                         points          (2N x 2, m) the two end points of each trace
//                         segments        (N x 2) rows of points, one polyline per trace
//                         interface       (N x 1) the interface's global index in the damage zone
//                         weakening_time  (N x 1, s) when it reached its strength, -1: not yet
//                         break_time      (N x 1, s) when it broke (D = 1), -1: not yet
//                         damage          (N x 1) mean D of its two ends
//                         damage_type     (N x 1) D^T: 1 tensile, 0 shear
//                     /points, /segments, ... (root)  the latest snapshot's datasets (hard links), attributes
//                         time and step of it: the final state once the run has ended
//                     every dataset has a "unit" attribute (m, s or 1), as in fields.h5
//   <run>/traces.xmf  the series as an XDMF temporal collection of polyline grids (TraceDocument.hpp)
// N may be 0 (nothing has weakened yet): the snapshot's datasets are then empty. Both files are replaced whole
// (through a temporary file) at every trace time, so a reader never sees a half-written trace set.
#include "fracas/interfaces/TraceDocument.hpp"

#include <array>
#include <string>
#include <vector>

namespace fracas::interfaces {

struct Trace {
  std::array<double, 2> from, to;  // end points [m]
  long long interface;
  double weakeningTime, breakTime, damage, damageType;
};

class TraceWriter {
 public:
  // resumeAfterStep < 0: a new series (an existing traces.h5 is replaced). resumeAfterStep >= 0: continue the
  // series of an interrupted run, dropping its snapshots after that step (they are written again); a run
  // interrupted before its first trace time starts a new one. No file is touched before the first write().
  TraceWriter(std::string directory, long resumeAfterStep);

  // Appends a snapshot of `traces` at (time, step) and rewrites both files. Rank 0 only.
  void write(const std::vector<Trace>& traces, double time, long step);

  std::string h5Path() const;
  std::string xdmfPath() const;

 private:
  void startFile(const std::string& temporary);
  void continueFile(const std::string& temporary);

  std::string directory_;
  long resumeAfterStep_;
  bool started_ = false;  // the series of this run exists on disk
  std::vector<TraceSnapshot> snapshots_;
};

}  // namespace fracas::interfaces
