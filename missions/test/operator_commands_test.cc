// The simulated operator's command channels (haptics study conditions A, B, C): what it does and
// when it takes a command as done follow from what it can perceive, with a fake robot and fake
// boards (no simulator).
#include <gtest/gtest.h>

#include <cmath>

#include "marionette/missions/operator_commands.h"

namespace marionette {
namespace {

constexpr double kDt = 0.001;

// A fake robot and boards: the right force toggles when R1 is released after a press (or when
// the helper executes it); the board pulses the right forearm 60 ms from then when `acks`.
struct FakeWorld {
  bool acks = false;
  bool takes_press = true;  // false: presses are lost (a flaky button)
  bool right_active = false;
  double pulse_until = -1.0;
  bool was_pressed = false;
  int executed = 0;
  void Step(double now, const OperatorCommands& ops) {
    const bool pressed = ops.pressed()[1][0];
    if (pressed && !was_pressed && takes_press) {
      right_active = !right_active;
      if (acks) pulse_until = now + 0.06;
    }
    was_pressed = pressed;
  }
  CommandPerception Perceive(double now) const {
    CommandPerception p;
    p.force_active = {false, right_active};
    p.vibrating[1][0] = now < pulse_until;
    return p;
  }
};

double RunCommand(OperatorCommands* ops, FakeWorld* world, double* t, double limit_s = 20.0) {
  const double start = *t;
  ops->Issue(TpoCommand::kRightForce, *t);
  auto execute = [&](TpoCommand c) {
    EXPECT_EQ(c, TpoCommand::kRightForce);
    ++world->executed;
    world->right_active = !world->right_active;
  };
  while (*t - start < limit_s) {
    *t += kDt;
    world->Step(*t, *ops);
    ops->Observe(*t, world->Perceive(*t));
    if (ops->Step(*t, execute)) return *t - start;
  }
  return -1.0;
}

TEST(OperatorCommands, ConditionAWaitsForTheHelpersOk) {
  CommandTiming timing;
  OperatorCommands ops(HapticCondition::kA, timing);
  FakeWorld world;
  double t = 0.0;
  const double took = RunCommand(&ops, &world, &t);
  EXPECT_EQ(world.executed, 1);
  EXPECT_TRUE(world.right_active);
  EXPECT_NEAR(took, timing.speech_s + timing.helper_reaction_s + timing.ok_s, 0.005);
  EXPECT_EQ(ops.presses(), 0);
  EXPECT_EQ(ops.spoken(), 1);
  EXPECT_FALSE(ops.pressed()[1][0]);
}

TEST(OperatorCommands, ConditionBConfirmsByLookingAndConditionCByThePulse) {
  CommandTiming timing;
  FakeWorld b_world, c_world;
  c_world.acks = true;
  OperatorCommands b(HapticCondition::kB, timing), c(HapticCondition::kC, timing);
  double tb = 0.0, tc = 0.0;
  // Some history first (what the operator saw before the command).
  for (int i = 0; i < 500; ++i) {
    tb += kDt;
    tc += kDt;
    b.Observe(tb, b_world.Perceive(tb));
    c.Observe(tc, c_world.Perceive(tc));
  }
  const double b_took = RunCommand(&b, &b_world, &tb), c_took = RunCommand(&c, &c_world, &tc);
  EXPECT_TRUE(b_world.right_active);
  EXPECT_TRUE(c_world.right_active);
  EXPECT_EQ(b.presses(), 1);
  EXPECT_EQ(c.presses(), 1);
  // B: reach + hold + a glance; C: reach, the pulse felt while holding, a tactile reaction.
  EXPECT_NEAR(b_took, timing.press_reach_s + timing.press_hold_s + timing.glance_s, 0.005);
  EXPECT_NEAR(c_took, timing.press_reach_s + timing.press_hold_s, 0.005);
  EXPECT_LT(c_took, b_took);
}

TEST(OperatorCommands, APressThatDidNotTakeIsPressedAgainThenGivenUp) {
  CommandTiming timing;
  FakeWorld world;
  world.takes_press = false;
  OperatorCommands ops(HapticCondition::kB, timing);
  double t = 0.0;
  const double took = RunCommand(&ops, &world, &t);
  EXPECT_GT(took, 0.0);
  EXPECT_TRUE(ops.gave_up());
  EXPECT_EQ(ops.presses(), 3);
  EXPECT_EQ(ops.repeated_presses(), 2);
  EXPECT_FALSE(world.right_active);
}

TEST(OperatorCommands, GraspIsFeltThroughTheFingerBeltOrSeenWhenTheJawsStayStill) {
  CommandTiming timing;
  for (const bool feel : {true, false}) {
    OperatorCommands ops(feel ? HapticCondition::kC : HapticCondition::kB, timing);
    ops.StartGraspWait(0.0);
    double t = 0.0, sensed = -1.0;
    while (t < 10.0 && sensed < 0) {
      t += kDt;
      CommandPerception p;
      // Jaws close from open to 0.45 in 0.5 s and stop on the object; the force builds after.
      p.gripper_opening = t < 0.5 ? 1.0 - 1.1 * t : 0.45;
      if (feel) p.squeeze[1][1] = std::min(1.0, std::max(0.0, (t - 0.5) * 4.0));
      ops.Observe(t, p);
      if (ops.GraspSensed(t)) sensed = t;
    }
    if (feel) EXPECT_NEAR(sensed, 0.5 + 0.25 / 4.0 + timing.tactile_reaction_s, 0.01);
    else EXPECT_NEAR(sensed, 0.5 + timing.visual_delay_s + timing.grasp_settle_s, 0.12);
  }
}

TEST(OperatorCommands, JawsClosedOnNothingAreNotAGrasp) {
  OperatorCommands ops(HapticCondition::kB, CommandTiming{});
  ops.StartGraspWait(0.0);
  for (double t = kDt; t < 8.0; t += kDt) {
    CommandPerception p;
    p.gripper_opening = std::max(0.0, 1.0 - 2.0 * t);
    ops.Observe(t, p);
    ASSERT_FALSE(ops.GraspSensed(t)) << t;
  }
}

TEST(OperatorCommands, ConditionsParseAndBadOnesAreNamed) {
  EXPECT_EQ(ParseHapticCondition("A"), HapticCondition::kA);
  EXPECT_EQ(ParseHapticCondition("C"), HapticCondition::kC);
  try {
    ParseHapticCondition("D");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--condition 'D'"), std::string::npos);
  }
}

TEST(OperatorCommands, DrawnTimingsStayInTheirRanges) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 200; ++i) {
    const CommandTiming t = CommandTiming::Draw(&rng);
    EXPECT_GE(t.helper_reaction_s, 0.5);
    EXPECT_LE(t.helper_reaction_s, 2.0);
    EXPECT_GE(t.visual_delay_s, 0.18);
    EXPECT_LE(t.grasp_settle_s, 2.0);
  }
}

}  // namespace
}  // namespace marionette
