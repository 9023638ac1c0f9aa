// Records at the times asked for: which steps record, at what time and with what blend weight, against the
// schedule worked out by hand; and the blend of two states is the linear interpolation between them.
#include "fracas/RecordSchedule.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using fracas::RecordSchedule;

// Steps the schedule over `steps` steps of `dt` (time accumulated like the integrator's) and returns the
// records (step, time, weight) and the steps that keep their state.
struct Walk {
  std::vector<std::tuple<long, double, double>> records;
  std::vector<long> kept;
};

Walk walk(const RecordSchedule& schedule, double dt, long steps) {
  Walk w;
  double t = 0.0;
  for (long s = 1; s <= steps; ++s) {
    t += dt;
    const auto due = schedule.due(s, t, s == steps);
    if (due.record) w.records.emplace_back(s, due.time, due.weight);
    if (schedule.keepForNext(s, t)) w.kept.push_back(s);
  }
  return w;
}

TEST(RecordSchedule, WholeNumberOfStepsRecordsAtTheSteps) {
  const double dt = 0.1;
  const Walk w = walk(RecordSchedule(0.3, dt, 0), dt, 10);
  ASSERT_EQ(w.records.size(), 4u);  // 0.3, 0.6, 0.9 and the last step
  const long steps[] = {3, 6, 9, 10};
  for (size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(std::get<0>(w.records[k]), steps[k]);
    EXPECT_DOUBLE_EQ(std::get<2>(w.records[k]), 1.0);
  }
  EXPECT_DOUBLE_EQ(std::get<1>(w.records[0]), 0.3);
  EXPECT_TRUE(w.kept.empty());
}

TEST(RecordSchedule, RecordsBetweenStepsAtTheExactTimes) {
  // dt = 0.4, interval 1.0: records at 1.0 (between steps 2 and 3: 0.8 .. 1.2, weight 0.5), 2.0 (step 5, exact),
  // 3.0 (between 2.8 and 3.2, weight 0.5).
  const double dt = 0.4;
  const Walk w = walk(RecordSchedule(1.0, dt, 0), dt, 9);
  ASSERT_EQ(w.records.size(), 4u);
  EXPECT_EQ(std::get<0>(w.records[0]), 3);
  EXPECT_DOUBLE_EQ(std::get<1>(w.records[0]), 1.0);
  EXPECT_NEAR(std::get<2>(w.records[0]), 0.5, 1e-12);
  EXPECT_EQ(std::get<0>(w.records[1]), 5);
  EXPECT_DOUBLE_EQ(std::get<1>(w.records[1]), 2.0);
  EXPECT_DOUBLE_EQ(std::get<2>(w.records[1]), 1.0);
  EXPECT_EQ(std::get<0>(w.records[2]), 8);
  EXPECT_NEAR(std::get<2>(w.records[2]), 0.5, 1e-12);
  EXPECT_EQ(std::get<0>(w.records[3]), 9);  // the last step, at its own time
  EXPECT_NEAR(std::get<1>(w.records[3]), 3.6, 1e-12);
  // Kept: the steps just before the two interior record times, not before the exact one.
  EXPECT_EQ(w.kept, (std::vector<long>{2, 7}));
}

TEST(RecordSchedule, NoIntervalRecordsEveryFewSteps) {
  const Walk w = walk(RecordSchedule(0.0, 0.1, 4), 0.1, 10);
  ASSERT_EQ(w.records.size(), 3u);  // steps 4, 8 and the last
  EXPECT_EQ(std::get<0>(w.records[2]), 10);
  // An interval below the step records every step.
  EXPECT_EQ(walk(RecordSchedule(0.01, 0.1, 4), 0.1, 10).records.size(), 10u);
}

TEST(SeriesBlend, InterpolatesLinearlyBetweenTheKeptAndTheCurrentState) {
  fracas::SeriesBlend blend;
  blend.keep({0.0, 10.0});
  const auto mid = blend.blend({4.0, 20.0}, 0.25);
  EXPECT_DOUBLE_EQ(mid[0], 1.0);
  EXPECT_DOUBLE_EQ(mid[1], 12.5);
  EXPECT_FALSE(blend.kept());  // used once
  EXPECT_DOUBLE_EQ(blend.blend({4.0, 20.0}, 0.25)[0], 4.0);  // nothing kept: the current state
}

}  // namespace
