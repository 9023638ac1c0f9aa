#pragma once
// When a series with a record interval T takes its records: at the times asked for, t = k T (k = 1, 2, ...),
// not at the nearest step. A record time that falls between two steps is written from the states of the two steps
// around it, blended linearly (SeriesBlend); one within a millionth of a step of a step's time is that step's.
// T <= 0 (or T below the step): every `fallbackSteps` steps, at the steps' own times. The run's last step is always
// recorded. The schedule holds no state, so a restarted run asks it the same questions and gets the same answers.
#include <optional>
#include <utility>
#include <vector>

namespace fracas {

class RecordSchedule {
 public:
  RecordSchedule(double interval, double dt, long fallbackSteps);

  struct Due {
    bool record = false;
    double time = 0.0;    // the record's time
    double weight = 1.0;  // of the state at the end of the step; 1 - weight of the state before it
  };
  // For the step `step` just taken, which ended at `time`.
  Due due(long step, double time, bool last) const;
  // True when a record time falls strictly inside the step after this one: keep this step's state for the blend.
  bool keepForNext(long step, double time) const;

 private:
  long recordIndex(double time) const;  // k of the latest record time at or before `time`

  double interval_, dt_, tolerance_;
  long steps_ = 0;  // > 0: step-based
};

// The state kept from the step before a record time, and the blend of it with the state after.
class SeriesBlend {
 public:
  void keep(std::vector<double> before) { before_ = std::move(before), kept_ = true; }
  // (1 - weight) before + weight after; `after` alone when weight is 1 or nothing was kept.
  std::vector<double> blend(std::vector<double> after, double weight);
  bool kept() const { return kept_; }

 private:
  std::vector<double> before_;
  bool kept_ = false;
};

// A series written at its record times: its schedule (made at the first step, when dt is known), the state kept
// from the step before a record time, and the blend. The module calls `offer` after every step and `resume` after
// a restart. `read()` (collective) returns the values to record (rank 0's gathered ones; empty elsewhere);
// `write(due, blended, current)` writes one record, `current` being the unblended values of the step just taken
// (for what must not be blended: event times).
class TimedRecords {
 public:
  TimedRecords(double interval, long fallbackSteps) : interval_(interval), fallbackSteps_(fallbackSteps) {}
  double interval() const { return interval_; }

  template <class Read, class Write>
  void offer(long step, double time, double dt, bool last, Read&& read, Write&& write) {
    const RecordSchedule& when = schedule(dt);
    const RecordSchedule::Due due = when.due(step, time, last);
    if (due.record) {
      std::vector<double> current = read();
      write(due, blend_.blend(current, due.weight), current);
    }
    if (when.keepForNext(step, time)) blend_.keep(read());
  }
  template <class Read>
  void resume(long step, double time, double dt, Read&& read) {
    if (schedule(dt).keepForNext(step, time)) blend_.keep(read());
  }

 private:
  const RecordSchedule& schedule(double dt) {
    if (!schedule_) schedule_.emplace(interval_, dt, fallbackSteps_);
    return *schedule_;
  }

  double interval_;
  long fallbackSteps_;
  std::optional<RecordSchedule> schedule_;
  SeriesBlend blend_;
};

}  // namespace fracas
