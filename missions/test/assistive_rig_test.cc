// The assistive rig closed in simulation: a spot held on the block for 3 s (SpotNet on the
// workspace camera's rendered images, noisy depth) brings the gripper 0.10 m above it along a
// planned path that never nears the user; the keyboard's -z button then lowers it at 0.025 m/s
// while the spot stays, and "open" opens the gripper once. And the keyboard's limit guard.
#include <cstdint>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "../src/assistive/assistive_rig.h"

namespace marionette {
namespace {

Eigen::Vector3d BodyPosition(SimulatedRobot& robot, const std::string& body) {
  return Eigen::Map<const Eigen::Vector3d>(robot.sim().data()->xpos + 3 * robot.sim().BodyId(body));
}

MissionOptions RigOptions(const std::string& out_name, std::uint64_t seed) {
  MissionOptions options;
  options.data_dir = MARIONETTE_TEST_DATA_DIR;
  options.out_dir = std::filesystem::temp_directory_path() / out_name;
  options.seed = seed;
  return options;
}

// The printed keyboard's button `name`, its centre on the sheet (world frame).
Eigen::Vector3d ButtonCentre(const AssistiveRig& rig, const std::string& name) {
  const auto& keyboard = rig.config().keyboard;
  for (const KeyboardButton& b : keyboard.buttons)
    if (b.name == name) return keyboard.X_WK * Eigen::Vector3d(b.centre_K.x(), b.centre_K.y(), 0);
  ADD_FAILURE() << "no button " << name;
  return Eigen::Vector3d::Zero();
}

// The arm at home (with `joints` changed), the recorder started.
void StartAtHome(AssistiveRig& rig, const std::map<std::string, double>& joints = {}) {
  rig.robot().SetJointPositions(rig.robot().Posture("home", joints));
  rig.robot().sim().Forward();
  rig.Start();
}

TEST(AssistiveRig, DwellPlansAboveTheBlockThenTheKeyboardLowersAndOpens) {
  const MissionOptions options = RigOptions("marionette_assistive_rig_test", 3);
  AssistiveRig rig(options, options.data_dir / "worlds/assist_block.xml");
  StartAtHome(rig);
  // The user looks at their lap (no spot on the table), then at the block's top face.
  rig.laser().SetAim(Eigen::Vector3d(0.05, -0.6, 0.45));
  rig.RunUntil(1.0, {});
  const Eigen::Vector3d block = BodyPosition(rig.robot(), "block");
  rig.laser().AimAt(rig.time(), block + Eigen::Vector3d(0, 0, 0.04));
  int reached = 0;
  rig.RunUntil(14.0, [&] {
    nlohmann::json s;
    rig.AddAssistiveSummary(&s);
    reached = s["goals_reached"];
    return reached > 0;
  });
  nlohmann::json s;
  rig.AddAssistiveSummary(&s);
  if (reached != 1) {
    rig.SaveCameraImage(options.out_dir / "camera.png");
    if (rig.LaserDot()) ADD_FAILURE() << "dot " << rig.LaserDot()->transpose() << " block " << block.transpose();
  }
  ASSERT_EQ(reached, 1) << s.dump(1);
  EXPECT_EQ(s["plans"], 1);
  EXPECT_EQ(s["plan_failures"], 0) << s["plan_log"];
  const Eigen::Vector3d tip = rig.TipPosition();
  EXPECT_LT((tip.head<2>() - block.head<2>()).norm(), 0.03) << tip.transpose() << " vs " << block.transpose();
  EXPECT_NEAR(tip.z(), block.z() + 0.04 + 0.10, 0.03);
  // The keyboard: -z for 3 s (1 s to press, then 2 s of motion: about 5 cm).
  const auto centre = [&](const std::string& name) { return ButtonCentre(rig, name); };
  rig.laser().AimAt(rig.time(), centre("-z"));
  const double z0 = rig.TipPosition().z();
  rig.RunUntil(3.6, {});
  if (rig.TipPosition().z() > z0 - 0.03) {
    rig.SaveCameraImage(options.out_dir / "keyboard.png");
    nlohmann::json k;
    rig.AddAssistiveSummary(&k);
    ADD_FAILURE() << "mode " << static_cast<int>(rig.mode()) << " dot " << rig.LaserDot().value_or(Eigen::Vector3d::Zero()).transpose() << " target " << centre("-z").transpose() << "\n" << k.dump(1);
  }
  rig.laser().AimAt(rig.time(), Eigen::Vector3d(0.05, -0.6, 0.45));
  rig.RunUntil(1.0, {});
  const Eigen::Vector3d lowered = rig.TipPosition();
  EXPECT_GT(z0 - lowered.z(), 0.03);
  EXPECT_LT(z0 - lowered.z(), 0.07);
  EXPECT_LT((lowered.head<2>() - tip.head<2>()).norm(), 0.01);
  EXPECT_LT(rig.GripperOpening(), 0.2);
  // The head turns (about 2 s), the press takes 1 s, the gripper opens in about 1 s.
  rig.laser().AimAt(rig.time(), centre("open"));
  rig.RunUntil(5.0, {});
  EXPECT_GT(rig.GripperOpening(), 0.8);
  rig.AddAssistiveSummary(&s);
  EXPECT_GE(s["keyboard_presses"].get<int>(), 2);
  EXPECT_GT(s["min_user_clearance_m"].get<double>(), 0.05);
}

// The keyboard's yaw near the wrist's end: the motion stops at the limit guard (the user sees it
// stop and regrasps) instead of the arm contorting to go on turning with its other joints.
TEST(AssistiveRig, KeyboardYawStopsAtTheWristLimit) {
  const MissionOptions options = RigOptions("marionette_assistive_rig_limit_test", 5);
  AssistiveRig rig(options, options.data_dir / "worlds/assist_block.xml");
  StartAtHome(rig, {{"wrist_3", -2.6}});
  const Eigen::Vector3d minus_yaw = ButtonCentre(rig, "-yaw");
  const Eigen::Vector3d tip0 = rig.TipPosition();
  const int wrist_3 = rig.robot().sim().JointId("wrist_3");
  const mjModel* m = rig.robot().sim().model();
  const auto q3 = [&] { return rig.robot().sim().data()->qpos[m->jnt_qposadr[wrist_3]]; };
  // About 1 s to turn the head and 1 s to press, then at 0.25 rad/s the last 0.3 rad take 1.2 s:
  // 6 s on the button is 3 s past the limit.
  rig.laser().AimAt(rig.time(), minus_yaw);
  rig.RunUntil(6.0, {});
  nlohmann::json s;
  rig.AddAssistiveSummary(&s);
  EXPECT_EQ(s["keyboard_limit_stops"].get<int>(), 1) << s.dump(1);
  const double lower = m->jnt_range[2 * wrist_3];
  EXPECT_LT(q3(), lower + 0.08) << "the yaw did not reach the guard";
  EXPECT_GT(q3(), lower + 0.02) << "past the guard";
  EXPECT_LT((rig.TipPosition() - tip0).norm(), 0.01) << "the arm moved on with its other joints";
}

}  // namespace
}  // namespace marionette
