#pragma once
// The run's time step from Scene->Time and the stable limits: one step for all, or (multi-rate stepping,
// Substeps != 1) a long step limited by the slow nodes' elements and short steps limited by the whole system.
#include "fracas/driver/SceneSettings.hpp"
#include "fracas/Module.hpp"

namespace fracas::driver {

constexpr int kMaxSubsteps = 100000;  // Scene->Time->Substeps' range too

struct TimeStepChoice {
  double dt = 0.0;   // [s], the (long) step
  int substeps = 1;  // short steps per step
};

// whole: the stable limit of the whole system (springs included); slow: that of the slow nodes (multi-rate only);
// records: the shortest interval between the run's records (snapshots, energy rows, series), which the long step
// of multi-rate stepping must not exceed, or no record would fall between some two steps (0: none).
// Throws InputError for a step above its limit (unless Force time step) or above the records' interval.
TimeStepChoice chooseTimeStep(const TimeSettings& time, const TimeStepLimit& whole, const TimeStepLimit& slow,
                              double records);

}  // namespace fracas::driver
