#pragma once
// The run's time step from Scene->Time and the stable limits: one step for all, or (multi-rate stepping,
// Substeps != 1) a long step limited by the elements alone and short steps limited by the springs.
#include "fracas/driver/SceneSettings.hpp"
#include "fracas/Module.hpp"

namespace fracas::driver {

struct TimeStepChoice {
  double dt = 0.0;   // [s], the (long) step
  int substeps = 1;  // short steps per step
};

// withSprings: the stable limit of the whole system; withoutSprings: the elements' and other modules' alone.
// Throws InputError for a step above its limit (unless Force time step) and for an unreachable substep count.
TimeStepChoice chooseTimeStep(const TimeSettings& time, const TimeStepLimit& withSprings,
                              const TimeStepLimit& withoutSprings);

}  // namespace fracas::driver
