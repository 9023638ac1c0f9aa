#pragma once
// When a series with a record interval T takes its records: at the times asked for, t = k T (k = 1, 2, ...),
// not at the nearest step. A record time that falls between two steps is written from the states of the two steps
// around it, blended linearly (SeriesBlend); one within a millionth of a step of a step's time is that step's.
// T <= 0 (or T below the step): every `fallbackSteps` steps, at the steps' own times. The run's last step is always
// recorded. The schedule holds no state, so a restarted run asks it the same questions and gets the same answers.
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

  bool everyFewSteps() const { return steps_ > 0; }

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

}  // namespace fracas
