#pragma once
// <run>/stations.h5, one group per station (written by rank 0 only), every dataset with a "unit" attribute:
//   body station:  time, step (T); displacement, velocity (T x 2: x, y; m, m/s); stress (T x 3: xx, yy, xy; Pa)
//   fault station: time, step (T); slip, slip_rate, shear_traction, normal_traction (T; m, m/s, Pa, Pa; normal
//                  traction tension positive, slip and shear along the fault's direction as in faults.h5)
// Attributes: kind ("body" or "fault"), position (x, y [m]); a body station's element and weights; a fault
// station's fault, along (distance from the fault's first point [m]) and offset (from the point asked for [m]).
// Rows grow by one per record; a resumed run drops the rows after its restart step.
#include "fracas/output/SeriesFile.hpp"

#include <array>
#include <string>
#include <vector>

namespace fracas::stations {

struct StationLayout {
  std::string name;
  bool fault = false;
  std::array<double, 2> position{};
  // body: element id and weights; fault: fault name, along, offset
  long long element = -1;
  std::array<double, 3> weights{};
  std::string faultName;
  double along = 0.0, offset = 0.0;
};

class StationRecorder {
 public:
  StationRecorder(std::string file, std::vector<StationLayout> stations, long resumeAfterStep);
  // values: each station's in turn (body: ux, uy, vx, vy, sxx, syy, sxy; fault: slip, slip rate,
  // shear traction, normal traction). Records are kept in memory and written by `flush` or when SeriesFlushPolicy
  // says so.
  void append(long step, double time, const std::vector<double>& values);
  void flush();

 private:
  std::string file_;
  std::vector<StationLayout> stations_;
  std::vector<double> steps_, times_;
  std::vector<std::vector<double>> rows_;
  SeriesFlushPolicy flushPolicy_;
};

}  // namespace fracas::stations
