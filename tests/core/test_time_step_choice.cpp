// The time step and substeps chosen from Scene->Time and the stable limits, against values worked out by hand:
// the single-rate step lands on the end time; multi-rate's long step follows the slow nodes' limit and the
// records' interval, its substeps the whole system's limit; steps above a limit are refused.
#include "fracas/Errors.hpp"
#include "fracas/driver/TimeStepChoice.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using fracas::InputError;
using fracas::TimeStepLimit;
using fracas::driver::chooseTimeStep;
using fracas::driver::TimeSettings;

TimeSettings settings(double endTime, double timeStep, int substeps, double safety = 0.5) {
  return {endTime, timeStep, safety, false, substeps};
}

const TimeStepLimit whole{1e-3, "springs"};
const TimeStepLimit slow{4e-2, "elements"};

TEST(TimeStepChoice, SingleRateLandsOnTheEndTime) {
  const auto choice = chooseTimeStep(settings(1.0, 0.0, 1), whole, {}, 0.0);
  EXPECT_EQ(choice.substeps, 1);
  EXPECT_DOUBLE_EQ(choice.dt, 1.0 / 2000.0);  // 0.5 x 1 ms: 2000 steps exactly
}

TEST(TimeStepChoice, MultiRateLongStepFollowsTheSlowNodes) {
  // 0.5 x 40 ms = 20 ms, 50 steps; substeps ceil(20 ms / 0.5 ms) = 40.
  const auto choice = chooseTimeStep(settings(1.0, 0.0, 0), whole, slow, 0.0);
  EXPECT_DOUBLE_EQ(choice.dt, 0.02);
  EXPECT_EQ(choice.substeps, 40);
  EXPECT_LE(choice.dt / choice.substeps, 0.5 * whole.dt * (1 + 1e-12));
}

TEST(TimeStepChoice, RecordsHoldTheLongStep) {
  const auto choice = chooseTimeStep(settings(1.0, 0.0, 0), whole, slow, 0.005);
  EXPECT_DOUBLE_EQ(choice.dt, 0.005);
  EXPECT_EQ(choice.substeps, 10);
}

TEST(TimeStepChoice, GivenSubstepsBoundTheLongStep) {
  // 8 substeps of at most 0.5 ms: the long step is 4 ms, below the slow nodes' 20 ms.
  const auto choice = chooseTimeStep(settings(1.0, 0.0, 8), whole, slow, 0.0);
  EXPECT_EQ(choice.substeps, 8);
  EXPECT_DOUBLE_EQ(choice.dt, 0.004);
}

TEST(TimeStepChoice, NothingSlowMeansOneSubstep) {
  const TimeStepLimit none{std::numeric_limits<double>::infinity(), ""};
  const auto choice = chooseTimeStep(settings(1.0, 0.0, 0), whole, none, 0.0);
  EXPECT_EQ(choice.substeps, 1);
  EXPECT_DOUBLE_EQ(choice.dt, 1.0 / 2000.0);
}

TEST(TimeStepChoice, StepsAboveTheirLimitsAreRefused) {
  EXPECT_THROW(chooseTimeStep(settings(1.0, 2e-3, 1), whole, {}, 0.0), InputError);      // single rate
  EXPECT_THROW(chooseTimeStep(settings(1.0, 0.05, 0), whole, slow, 0.0), InputError);    // long step
  EXPECT_THROW(chooseTimeStep(settings(1.0, 0.01, 2), whole, slow, 0.0), InputError);    // short step
  EXPECT_THROW(chooseTimeStep(settings(1.0, 0.01, 0), whole, slow, 0.005), InputError);  // records
  TimeSettings forced = settings(1.0, 0.05, 0);
  forced.forceTimeStep = true;
  EXPECT_NO_THROW(chooseTimeStep(forced, whole, slow, 0.0));
}

}  // namespace
