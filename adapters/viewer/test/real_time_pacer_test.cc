// Specification of RealTimePacer: when a simulation step is due in wall time, with an injected
// clock (times are given, nothing sleeps).

#include "marionette/viewer/real_time_pacer.h"

#include <gtest/gtest.h>

#include <chrono>

namespace marionette {
namespace {

using Clock = RealTimePacer::Clock;
using std::chrono::milliseconds;

const Clock::time_point kStart = Clock::time_point() + std::chrono::hours(1);

TEST(RealTimePacer, FirstStepIsDueAtOnce) {
  RealTimePacer pacer;
  EXPECT_EQ(pacer.DueTime(5.0, kStart), kStart);
}

TEST(RealTimePacer, StepIsDueWhenWallTimeHasCaughtUpWithSimulationTime) {
  RealTimePacer pacer;
  pacer.DueTime(1.0, kStart);
  EXPECT_EQ(pacer.DueTime(1.5, kStart + milliseconds(10)), kStart + milliseconds(500));
  EXPECT_EQ(pacer.DueTime(1.75, kStart + milliseconds(500)), kStart + milliseconds(750));
}

TEST(RealTimePacer, FactorIsSimulationSecondsPerWallSecond) {
  RealTimePacer pacer;
  pacer.SetFactor(4.0);
  pacer.DueTime(0.0, kStart);
  EXPECT_EQ(pacer.DueTime(2.0, kStart), kStart + milliseconds(500));
  pacer.SetFactor(0.5);
  pacer.DueTime(2.0, kStart);
  EXPECT_EQ(pacer.DueTime(2.1, kStart), kStart + milliseconds(200));
}

TEST(RealTimePacer, ZeroFactorNeverWaits) {
  RealTimePacer pacer;
  pacer.SetFactor(0.0);
  pacer.DueTime(0.0, kStart);
  EXPECT_EQ(pacer.DueTime(100.0, kStart), kStart);
}

TEST(RealTimePacer, SmallLagIsCaughtUp) {
  // 50 ms behind (less than the 0.1 s allowed): due at once, and the next step keeps the
  // original schedule.
  RealTimePacer pacer(0.1);
  pacer.DueTime(0.0, kStart);
  const Clock::time_point now = kStart + milliseconds(150);
  EXPECT_EQ(pacer.DueTime(0.1, now), now);
  EXPECT_EQ(pacer.DueTime(0.2, now), kStart + milliseconds(200));
}

TEST(RealTimePacer, FallingFarBehindContinuesFromWhereItIsInsteadOfRacing) {
  RealTimePacer pacer(0.1);
  pacer.DueTime(0.0, kStart);
  const Clock::time_point now = kStart + milliseconds(1000);
  EXPECT_EQ(pacer.DueTime(0.2, now), now);  // 0.8 s behind: restart the count here
  EXPECT_EQ(pacer.DueTime(0.3, now), now + milliseconds(100));
}

TEST(RealTimePacer, LargerMaxLagLetsASlowFrameBeMadeUpFor) {
  // A 0.3 s frame with max lag 0.6 s: the steps it held up are due at once, then on schedule.
  RealTimePacer pacer(0.1);
  pacer.SetMaxLag(0.6);
  pacer.DueTime(0.0, kStart);
  const Clock::time_point now = kStart + milliseconds(300);
  EXPECT_EQ(pacer.DueTime(0.001, now), now);
  EXPECT_EQ(pacer.DueTime(0.4, now), kStart + milliseconds(400));
}

TEST(RealTimePacer, SimulationTimeGoingBackwardsRestartsTheCount) {
  RealTimePacer pacer;
  pacer.DueTime(10.0, kStart);
  const Clock::time_point now = kStart + milliseconds(20);
  EXPECT_EQ(pacer.DueTime(0.0, now), now);
  EXPECT_EQ(pacer.DueTime(0.5, now), now + milliseconds(500));
}

TEST(RealTimePacer, RestartMakesTheNextStepDueAtOnce) {
  // After a pause of 10 s the simulation continues at the factor, not 10 s fast.
  RealTimePacer pacer;
  pacer.DueTime(0.0, kStart);
  pacer.Restart();
  const Clock::time_point resumed = kStart + std::chrono::seconds(10);
  EXPECT_EQ(pacer.DueTime(3.0, resumed), resumed);
  EXPECT_EQ(pacer.DueTime(3.25, resumed), resumed + milliseconds(250));
}

}  // namespace
}  // namespace marionette
