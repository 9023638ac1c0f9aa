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

TimeStepChoice chooseTimeStep(const TimeSettings& time, const TimeStepLimit& whole, const TimeStepLimit& slow,
                              double records) {
  TimeStepChoice choice;
  // Only a step the user chose is checked: the automatic ones are fractions of their limits.
  const bool userStep = time.timeStep != 0.0;
  if (time.substeps == 1) {
    choice.dt = userStep ? time.timeStep : landing(time.endTime, time.safetyFactor * whole.dt);
    if (userStep) refuseAbove(choice.dt, whole, "'Time step' in Scene->Time", time);
    return choice;
  }
  // Multi-rate: the long step follows the slow nodes' limit, the short one the whole system's.
  const double shortTarget = time.safetyFactor * whole.dt;
  if (userStep) {
    choice.dt = time.timeStep;
    refuseAbove(choice.dt, slow, "'Time step' in Scene->Time (the long step of multi-rate stepping)", time);
    if (records > 0.0 && choice.dt > records) {
      std::ostringstream msg;
      msg << "'Time step' in Scene->Time = " << choice.dt << " s, the long step of multi-rate stepping, exceeds the "
          << "shortest record interval " << records << " s (snapshots, energy rows, fault series, stations, traces): "
          << "some records would fall between no two steps; shorten the step or lengthen the interval";
      throw InputError(msg.str());
    }
  } else {
    // Nothing at the slow rate (every element touches a spring): one short step per step.
    double target = std::isfinite(slow.dt) ? time.safetyFactor * slow.dt : shortTarget;
    if (time.substeps > 1 && time.substeps * shortTarget < target) target = time.substeps * shortTarget;
    if (records > 0.0 && records < target) target = records;
    choice.dt = landing(time.endTime, target);
  }
  const double needed = std::ceil(choice.dt / shortTarget - 1e-9);
  if (time.substeps == 0 && !(needed <= kMaxSubsteps)) {
    std::ostringstream msg;
    msg << "multi-rate stepping would take " << needed << " substeps per step of " << choice.dt << " s, more than "
        << kMaxSubsteps << ": shorten 'Time step' in Scene->Time";
    throw InputError(msg.str());
  }
  choice.substeps = time.substeps > 1 ? time.substeps : std::max(1, static_cast<int>(needed));
  if (userStep) {
    std::ostringstream what;
    what << "the short step of multi-rate stepping (the step " << choice.dt << " s / Substeps " << choice.substeps
         << ")";
    refuseAbove(choice.dt / choice.substeps, whole, what.str(), time);
  }
  return choice;
}

}  // namespace fracas::driver
