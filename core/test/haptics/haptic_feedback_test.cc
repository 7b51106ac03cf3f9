#include "marionette/core/haptics/haptic_feedback.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace marionette {
namespace {

constexpr int L = 0, R = 1, kForearm = 0, kFinger = 1;

TEST(HapticFeedback, Table51SqueezesFollowTheirForces) {
  const HapticFeedback feedback(ThesisHapticMapping());
  HapticInputs in;
  in.virtual_force_n = {0.2, 0.6};
  in.controlled_speed = {0.0, 0.2};  // the left rope's part is not moving
  in.external_force_n = {12.0, 99.0};
  in.gripper_force_n = 15.0;
  HapticOutputs out;
  feedback.Update(in, &out);
  EXPECT_DOUBLE_EQ(out.squeeze[L][kForearm], 0.0);  // force without motion: no squeeze
  EXPECT_DOUBLE_EQ(out.squeeze[R][kForearm], 1.0);  // 0.6 over the 0.4 full scale: clamped
  EXPECT_DOUBLE_EQ(out.squeeze[R][kFinger], 0.5);   // gripper 15 of 30 N
  EXPECT_DOUBLE_EQ(out.squeeze[L][kFinger], (12.0 - 2.0) / 38.0);  // deadband 2 N
  in.controlled_speed[L] = 0.05;
  in.virtual_force_n[L] = 0.1;
  feedback.Update(in, &out);
  EXPECT_DOUBLE_EQ(out.squeeze[L][kForearm], 0.25);
  in.gripper_force_n = std::nan("");
  feedback.Update(in, &out);
  EXPECT_DOUBLE_EQ(out.squeeze[R][kFinger], 0.0);  // a bad reading never squeezes
}

TEST(HapticFeedback, Table52ButtonsToggleOnThePressEdgeWithAcks) {
  HapticFeedback feedback(ThesisHapticMapping());
  HapticToggleState state;
  HapticOutputs out;
  std::array<ButtonActionEvent, 2> events;
  ASSERT_EQ(feedback.OnButtons(HapticArm::kRight, {true, false}, &state, &out, &events), 1);
  EXPECT_EQ(events[0].action, ButtonAction::kToggleForce);
  EXPECT_TRUE(events[0].engaged);
  EXPECT_TRUE(state.force_on[R]);
  EXPECT_EQ(out.vibrate[R][kForearm], HapticPattern::kEngaged);
  EXPECT_EQ(feedback.OnButtons(HapticArm::kRight, {true, false}, &state, &out, &events), 0);  // held: nothing
  EXPECT_EQ(feedback.OnButtons(HapticArm::kRight, {false, true}, &state, &out, &events), 1);  // R2
  EXPECT_EQ(events[0].action, ButtonAction::kToggleGripper);
  EXPECT_TRUE(state.gripper_closed);
  EXPECT_EQ(out.vibrate[R][kFinger], HapticPattern::kEngaged);
  feedback.OnButtons(HapticArm::kRight, {true, false}, &state, &out, &events);  // R1 again: off
  EXPECT_FALSE(state.force_on[R]);
  EXPECT_EQ(out.vibrate[R][kForearm], HapticPattern::kDisengaged);
  ASSERT_EQ(feedback.OnButtons(HapticArm::kLeft, {false, true}, &state, &out, &events), 1);  // L2
  EXPECT_EQ(events[0].action, ButtonAction::kToggleControlPoint);
  EXPECT_TRUE(state.left_on_base);
  EXPECT_EQ(out.vibrate[L][kFinger], HapticPattern::kEngaged);
  EXPECT_EQ(feedback.OnButtons(HapticArm::kLeft, {true, true}, &state, &out, &events), 1);  // L1 (L2 still held)
  EXPECT_TRUE(state.force_on[L]);
}

TEST(HapticFeedback, InvalidMappingsAreRefusedWithTheField) {
  HapticMappingParams p = ThesisHapticMapping();
  p.belts[1][0].full_scale_n = 0.0;
  EXPECT_EQ(ValidateHapticMapping(p), "belts.right.forearm.full_scale_n must be > 0");
  p = ThesisHapticMapping();
  p.belts[0][1].deadband_n = 50.0;
  EXPECT_EQ(ValidateHapticMapping(p), "belts.left.finger.deadband_n must be in [0, full_scale_n)");
  EXPECT_THROW(HapticFeedback{p}, std::invalid_argument);
}

}  // namespace
}  // namespace marionette
