#include "fracas/RecordSchedule.hpp"

#include "fracas/Errors.hpp"

#include <algorithm>
#include <cmath>

namespace fracas {

RecordSchedule::RecordSchedule(double interval, double dt, long fallbackSteps)
    : interval_(interval), dt_(dt), tolerance_(1e-6 * dt) {
  if (!(dt > 0.0)) throw InputError("a record schedule needs a positive time step");
  if (interval <= 0.0) steps_ = std::max(1L, fallbackSteps);
  else if (interval <= dt + tolerance_) steps_ = 1;
}

long RecordSchedule::recordIndex(double time) const {
  return static_cast<long>(std::floor((time + tolerance_) / interval_));
}

RecordSchedule::Due RecordSchedule::due(long step, double time, bool last) const {
  if (steps_ > 0) return {step % steps_ == 0 || last, time, 1.0};
  const long k = recordIndex(time);
  if (k > recordIndex(time - dt_)) {
    const double recordTime = k * interval_;
    const double after = time - recordTime;  // how far the step's end lies past the record time
    return {true, recordTime, after <= tolerance_ ? 1.0 : std::clamp(1.0 - after / dt_, 0.0, 1.0)};
  }
  return {last, time, 1.0};
}

bool RecordSchedule::keepForNext(long step, double time) const {
  if (steps_ > 0) return false;
  const double next = time + dt_;
  const long k = recordIndex(next);
  return k > recordIndex(time) && next - k * interval_ > tolerance_;
}

std::vector<double> SeriesBlend::blend(std::vector<double> after, double weight) {
  if (weight < 1.0 && kept_ && before_.size() == after.size())
    // before + w (after - before): exact where the two states agree, so a quantity that did not change (a broken
    // interface's D = 1) is not moved by round-off.
    for (size_t i = 0; i < after.size(); ++i) after[i] = before_[i] + weight * (after[i] - before_[i]);
  kept_ = false;
  return after;
}

}  // namespace fracas
