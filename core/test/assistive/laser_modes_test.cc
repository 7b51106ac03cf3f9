// The two modes by where the laser points: a hold on the keyboard presses a button and is never
// an environment goal; looking at the keyboard cancels an environment goal not yet reached.
#include <gtest/gtest.h>

#include "marionette/core/assistive/laser_modes.h"

namespace marionette {
namespace {

constexpr double kDt = 1.0 / 30.0;

TEST(LaserModes, TheSpotsPlaceChoosesTheMode) {
  PaperKeyboardParams keyboard;
  keyboard.X_WK.translation() = Eigen::Vector3d(0.3, -0.4, 0.75);
  LaserModes modes(DwellGoalParams{}, keyboard);
  const KeyboardButton& plus_y = keyboard.buttons[1];
  const Eigen::Vector3d on_key = keyboard.X_WK * Eigen::Vector3d(plus_y.centre_K.x(), plus_y.centre_K.y(), 0.0);
  const Eigen::Vector3d object(0.6, 0.2, 0.80);
  double t = 0.0;
  // Dwell on the object: a goal after 3 s.
  int goals = 0;
  for (; t < 3.5; t += kDt) {
    const LaserModesOutput out = modes.Update(t, &object);
    EXPECT_EQ(out.mode, LaserMode::kEnvironment);
    goals += out.dwell.type == DwellEventType::kGoal;
  }
  EXPECT_EQ(goals, 1);
  // To the keyboard for 5 s: the goal is cancelled after 1 s, +y moves after 1 s, no goal there.
  int cancels = 0;
  double moving = 0.0;
  for (double end = t + 5.0; t < end; t += kDt) {
    const LaserModesOutput out = modes.Update(t, &on_key);
    EXPECT_EQ(out.mode, LaserMode::kKeyboard);
    EXPECT_NE(out.dwell.type, DwellEventType::kGoal);
    cancels += out.dwell.type == DwellEventType::kCancel;
    if (out.keyboard.linear_T.y() > 0) moving += kDt;
  }
  EXPECT_EQ(cancels, 1);
  EXPECT_NEAR(moving, 4.0, 2 * kDt);
  // Back on the object: the keyboard stops at once.
  EXPECT_EQ(modes.Update(t, &object).keyboard.linear_T.norm(), 0.0);
}

}  // namespace
}  // namespace marionette
