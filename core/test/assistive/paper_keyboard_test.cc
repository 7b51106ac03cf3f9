// The paper keyboard: a button is pressed after 1 s inside it, moves at 0.025 m/s (0.25 rad/s)
// while the spot stays, stops when it leaves; gripper buttons act once per press.
#include <gtest/gtest.h>

#include <cmath>

#include "marionette/core/assistive/paper_keyboard.h"

namespace marionette {
namespace {

constexpr double kDt = 1.0 / 30.0;

// A keyboard lying on a table at (0.5, 0.3, 0.75), turned 90 degrees.
PaperKeyboardParams OnTable() {
  PaperKeyboardParams p;
  p.X_WK.translation() = Eigen::Vector3d(0.5, 0.3, 0.75);
  p.X_WK.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return p;
}

Eigen::Vector3d Centre(const PaperKeyboard& k, const std::string& name) {
  for (const KeyboardButton& b : k.params().buttons)
    if (b.name == name) return k.params().X_WK * Eigen::Vector3d(b.centre_K.x(), b.centre_K.y(), 0.0);
  ADD_FAILURE() << name;
  return Eigen::Vector3d::Zero();
}

TEST(PaperKeyboard, TenButtonsOfTheThesisSizeFindTheirSpots) {
  PaperKeyboard k(OnTable());
  for (int i = 0; i < kKeyboardButtons; ++i) {
    const KeyboardButton& b = k.params().buttons[i];
    const Eigen::Vector3d c = k.params().X_WK * Eigen::Vector3d(b.centre_K.x(), b.centre_K.y(), 0.0);
    EXPECT_EQ(k.ButtonAt(c), i) << b.name;
    // 5 mm inside its edge along the sheet's x: still it; 5 mm outside the sheet: nothing.
    EXPECT_EQ(k.ButtonAt(k.params().X_WK * Eigen::Vector3d(b.centre_K.x() + 0.0475, b.centre_K.y(), 0.0)), i);
  }
  EXPECT_EQ(k.ButtonAt(k.params().X_WK * Eigen::Vector3d(0.0, 0.104, 0.0)), -1);
  EXPECT_EQ(k.ButtonAt(Centre(k, "+x") + Eigen::Vector3d(0, 0, 0.05)), -1);  // above the sheet
  EXPECT_TRUE(k.OnSheet(Centre(k, "-z")));
  EXPECT_FALSE(k.OnSheet(Eigen::Vector3d(0.0, 0.0, 0.75)));
}

TEST(PaperKeyboard, AMotionButtonMovesAfterOneSecondWhileTheSpotStays) {
  PaperKeyboard k(OnTable());
  const Eigen::Vector3d plus_z = Centre(k, "+z"), away(0.0, 0.0, 0.75);
  double t = 0.0, first = -1.0;
  for (; t < 3.0; t += kDt) {
    const KeyboardCommand c = k.Update(t, &plus_z);
    if (c.button >= 0 && first < 0) first = t;
    if (t < 1.0 - 1e-9) {
      EXPECT_EQ(c.linear_T.norm(), 0.0);
    }
    if (c.button >= 0) {
      EXPECT_TRUE(c.linear_T.isApprox(Eigen::Vector3d(0, 0, 0.025)));
    }
  }
  EXPECT_NEAR(first, 1.0, kDt + 1e-9);
  // A missed detection for 0.1 s keeps it moving; leaving stops it at once.
  EXPECT_GT(k.Update(t += kDt, nullptr).linear_T.z(), 0.0);
  EXPECT_EQ(k.Update(t += kDt, &away).linear_T.norm(), 0.0);
  // Yaw: 0.25 rad/s about the gripper axis.
  const Eigen::Vector3d minus_yaw = Centre(k, "-yaw");
  KeyboardCommand c;
  for (double end = t + 1.2; t < end; t += kDt) c = k.Update(t, &minus_yaw);
  EXPECT_DOUBLE_EQ(c.yaw_rate, -0.25);
  EXPECT_EQ(c.linear_T.norm(), 0.0);
}

// Directions are the table's, whatever the sheet's yaw; a spot gone for 0.3 s, a time going back
// or jumping, a non-finite spot: nothing moves.
TEST(PaperKeyboard, DirectionsAreTheTablesAndStaleInputStops) {
  PaperKeyboard k(OnTable());  // the sheet turned 90 degrees
  const Eigen::Vector3d plus_x = Centre(k, "+x");
  double t = 0.0;
  KeyboardCommand c;
  for (; t < 1.2; t += kDt) c = k.Update(t, &plus_x);
  EXPECT_TRUE(c.linear_T.isApprox(Eigen::Vector3d(0.025, 0, 0))) << c.linear_T.transpose();
  EXPECT_DOUBLE_EQ(k.progress(t), 1.0);
  double moving_without_spot = 0.0;
  for (double end = t + 0.6; t < end; t += kDt)
    if (k.Update(t, nullptr).linear_T.norm() > 0) moving_without_spot += kDt;
  EXPECT_LT(moving_without_spot, 0.3 + kDt);
  EXPECT_EQ(k.Update(t, nullptr).linear_T.norm(), 0.0);
  for (double end = t + 1.2; t < end; t += kDt) c = k.Update(t, &plus_x);
  ASSERT_GT(c.linear_T.norm(), 0.0);
  EXPECT_EQ(k.Update(t - 1.0, &plus_x).linear_T.norm(), 0.0);  // the clock went back
  for (double end = t + 1.2; t < end; t += kDt) c = k.Update(t, &plus_x);
  ASSERT_GT(c.linear_T.norm(), 0.0);
  EXPECT_EQ(k.Update(t + 5.0, &plus_x).linear_T.norm(), 0.0);  // no call for 5 s
  const Eigen::Vector3d nan = Eigen::Vector3d::Constant(std::nan(""));
  EXPECT_EQ(k.Update(t + 5.0 + kDt, &nan).linear_T.norm(), 0.0);
  EXPECT_EQ(k.Update(std::nan(""), &plus_x).linear_T.norm(), 0.0);
}

TEST(PaperKeyboard, APressCompletesOnlyWhileTheSpotIsSeen) {
  PaperKeyboard k(OnTable());
  const Eigen::Vector3d close = Centre(k, "close");
  double t = 0.0;
  for (; t < 0.85; t += kDt) EXPECT_EQ(k.Update(t, &close).gripper, 0);
  for (double end = t + 0.25; t < end; t += kDt) EXPECT_EQ(k.Update(t, nullptr).gripper, 0);  // lost past 1 s
  EXPECT_EQ(k.Update(t, &close).gripper, -1);  // back: the press completes now, with the spot
}

TEST(PaperKeyboard, GripperButtonsActOncePerPress) {
  PaperKeyboard k(OnTable());
  const Eigen::Vector3d close = Centre(k, "close"), open = Centre(k, "open");
  int closes = 0, opens = 0;
  double t = 0.0;
  for (; t < 5.0; t += kDt) closes += k.Update(t, &close).gripper == -1;
  for (double end = t + 0.5; t < end; t += kDt) k.Update(t, nullptr);  // gone: re-armed
  for (double end = t + 1.5; t < end; t += kDt) closes += k.Update(t, &close).gripper == -1;
  for (double end = t + 1.5; t < end; t += kDt) opens += k.Update(t, &open).gripper == 1;
  EXPECT_EQ(closes, 2);
  EXPECT_EQ(opens, 1);
}

TEST(PaperKeyboard, BadLayoutsNameTheField) {
  PaperKeyboardParams p;
  p.buttons[3].centre_K = p.buttons[2].centre_K + Eigen::Vector2d(0.05, 0.0);
  try {
    PaperKeyboard k(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("overlaps button 2"), std::string::npos) << e.what();
  }
  p = PaperKeyboardParams{};
  p.press_s = 0.0;
  EXPECT_THROW(PaperKeyboard k(p), std::invalid_argument);
  p = PaperKeyboardParams{};
  p.X_WK.linear() = 1.1 * Eigen::Matrix3d::Identity();
  try {
    PaperKeyboard k(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("keyboard.pose"), std::string::npos) << e.what();
  }
  p = PaperKeyboardParams{};
  p.buttons[3].sign = 0.0;
  EXPECT_THROW(PaperKeyboard k(p), std::invalid_argument);
}

}  // namespace
}  // namespace marionette
