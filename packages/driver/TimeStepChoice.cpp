#include "fracas/driver/TimeStepChoice.hpp"

#include "fracas/Errors.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fracas::driver {

namespace {

// The automatic step lands exactly on the end time.
double landing(double endTime, double target) { return endTime / std::ceil(endTime / target); }

void refuseAbove(double dt, const TimeStepLimit& limit, const std::string& what, const TimeSettings& time) {
  if (dt <= limit.dt || time.forceTimeStep) return;
  std::ostringstream msg;
  msg << what << " = " << dt << " s exceeds the stable limit " << limit.dt << " s (" << limit.reason
      << "); use a smaller step, 0 for automatic, or set 'Force time step' to true";
  throw InputError(msg.str());
}

}  // namespace

TimeStepChoice chooseTimeStep(const TimeSettings& time, const TimeStepLimit& withSprings,
                              const TimeStepLimit& withoutSprings) {
  TimeStepChoice choice;
  // Only a step the user chose is checked: the automatic ones are fractions of their limits.
  const bool userStep = time.timeStep != 0.0;
  if (time.substeps == 1) {
    choice.dt = userStep ? time.timeStep : landing(time.endTime, time.safetyFactor * withSprings.dt);
    if (userStep) refuseAbove(choice.dt, withSprings, "'Time step' in Scene->Time", time);
    return choice;
  }
  // Multi-rate: the long step follows the elements' limit, the short one the springs'.
  const double shortTarget = time.safetyFactor * withSprings.dt;
  if (userStep) {
    choice.dt = time.timeStep;
    refuseAbove(choice.dt, withoutSprings, "'Time step' in Scene->Time (the long step of multi-rate stepping)", time);
  } else {
    double target = time.safetyFactor * withoutSprings.dt;
    if (time.substeps > 1 && time.substeps * shortTarget < target) target = time.substeps * shortTarget;
    choice.dt = landing(time.endTime, target);
  }
  choice.substeps = time.substeps > 1 ? time.substeps
                                      : std::max(1, static_cast<int>(std::ceil(choice.dt / shortTarget - 1e-9)));
  if (userStep) {
    std::ostringstream what;
    what << "the short step of multi-rate stepping (the step " << choice.dt << " s / Substeps " << choice.substeps
         << ")";
    refuseAbove(choice.dt / choice.substeps, withSprings, what.str(), time);
  }
  return choice;
}

}  // namespace fracas::driver
