// The environment mode's dwell: a still spot becomes a goal after 3 s, a moving one never does,
// pointing away cancels a goal not yet reached, a blink does not.
#include <gtest/gtest.h>

#include <cmath>

#include "marionette/core/assistive/dwell_goal.h"

namespace marionette {
namespace {

constexpr double kDt = 1.0 / 30.0;  // camera rate

TEST(DwellGoal, AStillSpotBecomesAGoalAfterTheDwellWithItsMean) {
  DwellGoalSelector dwell;
  const Eigen::Vector3d p(0.4, 0.1, 0.75);
  int goals = 0;
  double goal_t = -1.0;
  for (double t = 0.0; t < 5.0; t += kDt) {
    const Eigen::Vector3d s = p + 0.01 * Eigen::Vector3d(std::sin(7 * t), std::cos(5 * t), 0.0);  // tremor
    const DwellEvent e = dwell.Update(t, &s);
    if (e.type == DwellEventType::kGoal) {
      ++goals;
      goal_t = t;
      EXPECT_LT((e.goal - p).norm(), 0.004);
    }
  }
  EXPECT_EQ(goals, 1);  // once per hold
  EXPECT_NEAR(goal_t, 3.0, kDt + 1e-9);
  EXPECT_TRUE(dwell.has_goal());
}

TEST(DwellGoal, ASpotThatKeepsMovingNeverGivesAGoal) {
  DwellGoalSelector dwell;
  for (double t = 0.0; t < 10.0; t += kDt) {
    const Eigen::Vector3d s(0.3 + 0.02 * t, 0.0, 0.75);  // 2 cm/s: leaves the 4 cm within 3 s
    ASSERT_EQ(dwell.Update(t, &s).type, DwellEventType::kNone) << t;
    ASSERT_LT(dwell.progress(t), 1.0) << t;
  }
}

TEST(DwellGoal, PointingAwayCancelsAGoalNotYetReachedAndANewHoldReplans) {
  DwellGoalSelector dwell;
  const Eigen::Vector3d a(0.4, 0.1, 0.75), b(0.2, -0.2, 0.75);
  double t = 0.0;
  for (; t < 3.2; t += kDt) dwell.Update(t, &a);
  ASSERT_TRUE(dwell.has_goal());
  // A blink (no spot for 0.2 s) changes nothing.
  for (double end = t + 0.2; t < end; t += kDt) EXPECT_EQ(dwell.Update(t, nullptr).type, DwellEventType::kNone);
  EXPECT_TRUE(dwell.has_goal());
  // Away: cancelled after 1 s, then a new goal at b 3 s after the hold began.
  const double away = t;
  double cancelled = -1.0, replanned = -1.0;
  for (; t < away + 4.0; t += kDt) {
    const DwellEvent e = dwell.Update(t, &b);
    if (e.type == DwellEventType::kCancel) cancelled = t;
    if (e.type == DwellEventType::kGoal) {
      replanned = t;
      EXPECT_LT((e.goal - b).norm(), 1e-9);
    }
  }
  EXPECT_NEAR(cancelled - away, 1.0, kDt + 1e-9);
  EXPECT_NEAR(replanned - away, 3.0, kDt + 1e-9);
  // Reached: looking away no longer cancels.
  dwell.GoalReached();
  for (double end = t + 3.0; t < end; t += kDt) EXPECT_NE(dwell.Update(t, &a).type, DwellEventType::kCancel);
}

TEST(DwellGoal, AShortGapKeepsTheHoldALongOneStartsItOver) {
  const Eigen::Vector3d p(0.4, 0.1, 0.75);
  for (const double gap : {0.2, 0.5}) {
    DwellGoalSelector dwell;
    double t = 0.0, goal_t = -1.0;
    for (; t < 1.5; t += kDt) dwell.Update(t, &p);
    for (double end = t + gap; t < end; t += kDt) dwell.Update(t, nullptr);
    for (; t < 6.0 && goal_t < 0; t += kDt)
      if (dwell.Update(t, &p).type == DwellEventType::kGoal) goal_t = t;
    if (gap < 0.3) EXPECT_NEAR(goal_t, 3.0, kDt + 1e-9);
    else EXPECT_NEAR(goal_t, 1.5 + gap + 3.0, 2 * kDt + 1e-9);
  }
}

// The hold that gave the goal drifting on (up to the radius from where it began, more from the
// mean) is the user still pointing at it, not away.
TEST(DwellGoal, TheHoldThatGaveTheGoalNeverCancelsIt) {
  DwellGoalSelector dwell;
  const Eigen::Vector3d start(0.4, 0.1, 0.75);
  double t = 0.0;
  // The hold begins at `start`, then sits 3.5 cm to one side: the mean ends near there.
  dwell.Update(t, &start);
  const Eigen::Vector3d side = start - Eigen::Vector3d(0.035, 0, 0);
  for (t += kDt; t < 3.1; t += kDt) dwell.Update(t, &side);
  ASSERT_TRUE(dwell.has_goal());
  // Then 3.9 cm to the other side of the start: still the hold, ~7 cm from the goal.
  const Eigen::Vector3d drifted = start + Eigen::Vector3d(0.039, 0, 0);
  ASSERT_GT((drifted - dwell.goal()).norm(), 0.06);
  for (double end = t + 3.0; t < end; t += kDt) ASSERT_NE(dwell.Update(t, &drifted).type, DwellEventType::kCancel) << t;
  EXPECT_TRUE(dwell.has_goal());
  EXPECT_DOUBLE_EQ(dwell.progress(t), 1.0);
}

TEST(DwellGoal, BadParametersNameTheField) {
  DwellGoalParams p;
  p.radius_m = -0.04;
  try {
    DwellGoalSelector dwell(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dwell.radius_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace marionette
