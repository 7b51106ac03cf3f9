// The laser-guided Controller on an ideal robot: the commanded twists and rates are integrated
// exactly, so each capability must reach its goal, report success within its error norms, hold
// when the goal frame disappears, stop at once on abort, and respect conflicts.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "marionette/core/locomanip/capability_controller.h"

namespace marionette::locomanip {
namespace {

class Frames final : public FrameSource {
 public:
  int Find(std::string_view name) const override {
    const auto it = ids_.find(std::string(name));
    return it == ids_.end() ? -1 : it->second;
  }
  bool PoseInWorld(int id, Eigen::Isometry3d* X) const override {
    if (id != 0 || !spot_visible) return false;
    *X = Eigen::Isometry3d::Identity();
    X->translation() = spot_W;
    return true;
  }
  Eigen::Vector3d spot_W{1.0, 0.2, 1.0};
  bool spot_visible = true;

 private:
  std::map<std::string, int> ids_{{"laser_spot", 0}};
};

// Integrates the commands: EE twists in B, base twist in B, squat and gaze rates.
struct IdealRobot {
  RobotSnapshot s;
  double head_pitch = 0.0;
  IdealRobot() {
    s.X_BE[0].translation() = Eigen::Vector3d(0.5, 0.3, 1.0);
    s.X_BE[1].translation() = Eigen::Vector3d(0.5, -0.3, 1.0);
    s.squat_height_B = 1.0;
    SetHead(0.0);
  }
  void SetHead(double pitch) {
    head_pitch = pitch;
    // Camera at (0.1, 0, 1.5) looking along +x, tilted up by `pitch`; optical axes.
    Eigen::Matrix3d R_look;  // camera x = -y_B, y = -z_B, z = x_B at pitch 0
    R_look << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    s.X_BC.linear() = Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()).toRotationMatrix() * R_look;
    s.X_BC.translation() = Eigen::Vector3d(0.1, 0, 1.5);
  }
  void Apply(const CapabilityController& c, double dt) {
    for (int side = 0; side < 2; ++side) {
      const CapabilityCommand& a = c.Command(side == 0 ? Capability::kLeftArm : Capability::kRightArm);
      if (!a.active) continue;
      s.X_BE[side].translation() += a.twist_B.head<3>() * dt;
      const Eigen::Vector3d w = a.twist_B.tail<3>() * dt;
      if (w.norm() > 0) s.X_BE[side].linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * s.X_BE[side].linear();
    }
    for (Capability b : {Capability::kBasePlanar, Capability::kBaseYaw}) {
      const CapabilityCommand& m = c.Command(b);
      if (!m.active) continue;
      Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
      step.translation() = Eigen::Vector3d(m.twist_B[0], m.twist_B[1], 0) * dt;
      step.linear() = Eigen::AngleAxisd(m.twist_B[5] * dt, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      s.X_WB = s.X_WB * step;
    }
    if (c.Command(Capability::kSquat).active) s.squat_height_B += c.Command(Capability::kSquat).rate * dt;
    if (c.Command(Capability::kGaze).active) SetHead(head_pitch + c.Command(Capability::kGaze).rate * dt);
    for (int side = 0; side < 2; ++side) {
      const CapabilityCommand& g = c.Command(side == 0 ? Capability::kLeftGripper : Capability::kRightGripper);
      if (g.active) s.gripper_opening[side] = std::clamp(s.gripper_opening[side] + g.rate * dt, 0.0, 1.0);
    }
  }
};

constexpr double kDt = 0.01;

RequestStatus RunUntilDone(CapabilityController& c, IdealRobot& robot, int id, int max_cycles = 3000) {
  for (int k = 0; k < max_cycles; ++k) {
    c.Update(robot.s);
    if (c.Status(id) != RequestStatus::kRunning) return c.Status(id);
    robot.Apply(c, kDt);
  }
  return c.Status(id);
}

CapabilityControllerParams Params() {
  CapabilityControllerParams p;
  p.dt = kDt;
  return p;
}

TEST(CapabilityController, ArmTracksTheSpotWithItsOffsetAndSucceedsWithinTheNorm) {
  Frames frames;
  CapabilityController c(Params(), &frames);
  IdealRobot robot;
  ActionRequest r;
  r.capability = Capability::kLeftArm;
  r.final_goal_distance = Eigen::Vector3d(-0.1, 0, 0);
  r.linear_error_norm = 0.01;
  const int id = c.Submit(r);
  ASSERT_GT(id, 0);
  ASSERT_EQ(RunUntilDone(c, robot, id), RequestStatus::kSucceeded);
  EXPECT_LT((robot.s.X_BE[0].translation() - Eigen::Vector3d(0.9, 0.2, 1.0)).norm(), 0.0105);
  // Succeeded: the arm holds (zero twist), the other arm was never commanded.
  c.Update(robot.s);
  EXPECT_TRUE(c.Command(Capability::kLeftArm).active);
  EXPECT_EQ(c.Command(Capability::kLeftArm).twist_B.norm(), 0.0);
  EXPECT_FALSE(c.Command(Capability::kRightArm).active);
  // Angular None: orientation rows are free.
  EXPECT_FALSE(c.Command(Capability::kLeftArm).constrained[3]);
  EXPECT_TRUE(c.Command(Capability::kLeftArm).constrained[0]);
}

TEST(CapabilityController, VelocitiesStayWithinTheirBounds) {
  Frames frames;
  frames.spot_W = Eigen::Vector3d(5.0, -3.0, 0.0);
  CapabilityController c(Params(), &frames);
  IdealRobot robot;
  ActionRequest r;
  r.capability = Capability::kRightArm;
  r.angular_mode = AxisMode::kSet;
  r.final_ref_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(2.5, Eigen::Vector3d::UnitZ()));
  const int id = c.Submit(r);
  ASSERT_GT(id, 0);
  c.Update(robot.s);
  const auto& t = c.Command(Capability::kRightArm).twist_B;
  EXPECT_LE(t.head<3>().cwiseAbs().maxCoeff(), Params().arm_linear.max_output + 1e-12);
  EXPECT_LE(t.tail<3>().cwiseAbs().maxCoeff(), Params().arm_angular.max_output + 1e-12);
  EXPECT_GT(t.head<3>().norm(), 0.1);
}

TEST(CapabilityController, ReachReadsTheGoalOnceTrackFollowsIt) {
  for (CommandMode mode : {CommandMode::kReach, CommandMode::kTrack}) {
    Frames frames;
    CapabilityController c(Params(), &frames);
    IdealRobot robot;
    ActionRequest r;
    r.capability = Capability::kLeftArm;
    r.command_mode = mode;
    const int id = c.Submit(r);
    c.Update(robot.s);
    frames.spot_W.y() = -0.2;  // the spot moves after the first cycle
    robot.Apply(c, kDt);
    ASSERT_EQ(RunUntilDone(c, robot, id), RequestStatus::kSucceeded);
    const double y = robot.s.X_BE[0].translation().y();
    if (mode == CommandMode::kReach) EXPECT_NEAR(y, 0.2, 0.021);
    else EXPECT_NEAR(y, -0.2, 0.021);
  }
}

TEST(CapabilityController, LostSpotHoldsAndResumes) {
  Frames frames;
  CapabilityController c(Params(), &frames);
  IdealRobot robot;
  ActionRequest r;
  r.capability = Capability::kLeftArm;
  const int id = c.Submit(r);
  for (int k = 0; k < 20; ++k) c.Update(robot.s), robot.Apply(c, kDt);
  frames.spot_visible = false;
  const Eigen::Vector3d held = robot.s.X_BE[0].translation();
  for (int k = 0; k < 200; ++k) {
    c.Update(robot.s);
    EXPECT_EQ(c.Command(Capability::kLeftArm).twist_B.norm(), 0.0);
    robot.Apply(c, kDt);
  }
  EXPECT_EQ(c.Status(id), RequestStatus::kRunning);
  EXPECT_EQ(robot.s.X_BE[0].translation(), held);
  frames.spot_visible = true;
  EXPECT_EQ(RunUntilDone(c, robot, id), RequestStatus::kSucceeded);
}

TEST(CapabilityController, LostSpotFailsAfterTheTimeoutWhenOneIsSet) {
  Frames frames;
  frames.spot_visible = false;
  CapabilityControllerParams p = Params();
  p.goal_lost_timeout_s = 0.5;
  CapabilityController c(p, &frames);
  IdealRobot robot;
  ActionRequest r;
  r.capability = Capability::kSquat;
  const int id = c.Submit(r);
  EXPECT_EQ(RunUntilDone(c, robot, id, 100), RequestStatus::kFailed);
  EXPECT_NE(c.Reason(id).find("goal_lost_timeout_s"), std::string::npos);
}

TEST(CapabilityController, AbortStopsTheCapabilityInTheSameCycle) {
  Frames frames;
  CapabilityController c(Params(), &frames);
  IdealRobot robot;
  ActionRequest r;
  r.capability = Capability::kBasePlanar;
  const int id = c.Submit(r);
  c.Update(robot.s);
  EXPECT_GT(c.Command(Capability::kBasePlanar).twist_B.norm(), 0.0);
  c.Abort(id);
  EXPECT_FALSE(c.Command(Capability::kBasePlanar).active);
  EXPECT_EQ(c.Command(Capability::kBasePlanar).twist_B.norm(), 0.0);
  EXPECT_EQ(c.Status(id), RequestStatus::kAborted);
  c.Abort(id);  // again: nothing
  c.Abort(12345);
}

TEST(CapabilityController, PlanarAndYawPreemptEachOtherOtherCapabilitiesRunTogether) {
  Frames frames;
  CapabilityController c(Params(), &frames);
  IdealRobot robot;
  ActionRequest planar;
  planar.capability = Capability::kBasePlanar;
  const int a = c.Submit(planar);
  ActionRequest arm;
  arm.capability = Capability::kRightArm;
  const int b = c.Submit(arm);
  ActionRequest yaw;
  yaw.capability = Capability::kBaseYaw;
  yaw.linear_mode = AxisMode::kNone;
  yaw.angular_mode = AxisMode::kSet;
  const int y = c.Submit(yaw);
  EXPECT_EQ(c.Status(a), RequestStatus::kAborted);
  EXPECT_NE(c.Reason(a).find("preempted"), std::string::npos);
  EXPECT_EQ(c.Status(b), RequestStatus::kRunning);
  EXPECT_EQ(c.Status(y), RequestStatus::kRunning);
}

TEST(CapabilityController, BaseYawTurnsUntilTheSpotIsAtTheYawOffset) {
  Frames frames;
  frames.spot_W = Eigen::Vector3d(0.0, 2.0, 0.0);  // 90° to the left
  CapabilityController c(Params(), &frames);
  IdealRobot robot;
  ActionRequest r;
  r.capability = Capability::kBaseYaw;
  r.linear_mode = AxisMode::kNone;
  r.angular_mode = AxisMode::kSet;
  r.final_ref_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitZ()));
  r.angular_error_norm = 0.02;
  const int id = c.Submit(r);
  ASSERT_EQ(RunUntilDone(c, robot, id), RequestStatus::kSucceeded);
  const Eigen::Vector3d spot_B = robot.s.X_WB.inverse() * frames.spot_W;
  EXPECT_NEAR(std::atan2(spot_B.y(), spot_B.x()), 0.25, 0.021);
  EXPECT_NEAR(robot.s.X_WB.translation().norm(), 0.0, 1e-12);  // yaw only
}

TEST(CapabilityController, BasePlanarStopsAtTheOffsetFromTheSpot) {
  Frames frames;
  frames.spot_W = Eigen::Vector3d(2.0, 0.5, 0.8);
  CapabilityController c(Params(), &frames);
  IdealRobot robot;
  ActionRequest r;
  r.capability = Capability::kBasePlanar;
  r.angular_mode = AxisMode::kKeep;
  r.final_goal_distance = Eigen::Vector3d(-0.85, 0.38, 0);
  const int id = c.Submit(r);
  ASSERT_EQ(RunUntilDone(c, robot, id), RequestStatus::kSucceeded);
  const Eigen::Vector3d spot_B = robot.s.X_WB.inverse() * frames.spot_W;
  EXPECT_NEAR(spot_B.x(), 0.85, 0.021);
  EXPECT_NEAR(spot_B.y(), -0.38, 0.021);
}

TEST(CapabilityController, SquatAndGazeFollowTheSpotHeight) {
  Frames frames;
  frames.spot_W = Eigen::Vector3d(1.5, 0.0, 0.4);
  CapabilityController c(Params(), &frames);
  IdealRobot robot;
  ActionRequest squat;
  squat.capability = Capability::kSquat;
  squat.final_goal_distance = Eigen::Vector3d(0, 0, 0.3);
  const int s = c.Submit(squat);
  ASSERT_EQ(RunUntilDone(c, robot, s), RequestStatus::kSucceeded);
  EXPECT_NEAR(robot.s.squat_height_B, 0.7, 0.021);
  ActionRequest gaze;
  gaze.capability = Capability::kGaze;
  gaze.angular_mode = AxisMode::kSet;
  gaze.linear_mode = AxisMode::kNone;
  const int g = c.Submit(gaze);
  c.Update(robot.s);
  EXPECT_EQ(c.Status(g), RequestStatus::kSucceeded);  // tracking started ...
  for (int k = 0; k < 500; ++k) robot.Apply(c, kDt), c.Update(robot.s);  // ... and goes on
  const Eigen::Vector3d p_C = robot.s.X_BC.inverse() * frames.spot_W;
  EXPECT_NEAR(p_C.y() / p_C.z(), 0.0, 1e-3);  // at the image's vertical centre
  EXPECT_LT(robot.head_pitch, -0.3);          // looking down at the floor spot
}

TEST(CapabilityController, GripperClosesUntilShutOrStalled) {
  Frames frames;
  CapabilityController c(Params(), &frames);
  IdealRobot robot;
  ActionRequest close;
  close.capability = Capability::kLeftGripper;
  close.goal_frame = "close";
  const int id = c.Submit(close);
  for (int k = 0; k < 30; ++k) c.Update(robot.s), robot.Apply(c, kDt);
  EXPECT_EQ(c.Status(id), RequestStatus::kRunning);
  robot.s.gripper_stalled[0] = true;  // fingers on the object
  c.Update(robot.s);
  EXPECT_EQ(c.Status(id), RequestStatus::kSucceeded);
  ActionRequest open = close;
  open.goal_frame = "open";
  robot.s.gripper_stalled[0] = false;
  EXPECT_EQ(RunUntilDone(c, robot, c.Submit(open)), RequestStatus::kSucceeded);
  EXPECT_GE(robot.s.gripper_opening[0], 0.98);
}

TEST(CapabilityController, BadRequestsAreRefusedWithTheReason) {
  Frames frames;
  CapabilityController c(Params(), &frames);
  std::string error;
  ActionRequest r;
  r.goal_frame = "nowhere";
  EXPECT_EQ(c.Submit(r, &error), 0);
  EXPECT_NE(error.find("unknown goal_frame 'nowhere'"), std::string::npos) << error;
  r.goal_frame = "laser_spot";
  r.linear_mode = r.angular_mode = AxisMode::kNone;
  EXPECT_EQ(c.Submit(r, &error), 0);
  EXPECT_NE(error.find("both None"), std::string::npos) << error;
  ActionRequest yaw;
  yaw.capability = Capability::kBaseYaw;
  EXPECT_EQ(c.Submit(yaw, &error), 0);
  EXPECT_NE(error.find("BaseYaw"), std::string::npos) << error;
  ActionRequest grip;
  grip.capability = Capability::kRightGripper;
  grip.goal_frame = "squeeze";
  EXPECT_EQ(c.Submit(grip, &error), 0);
  EXPECT_NE(error.find("\"open\" or \"close\""), std::string::npos) << error;
  EXPECT_THROW(CapabilityController(Params(), nullptr), std::invalid_argument);
}

TEST(CapabilityController, NonFiniteMeasurementsHoldEverything) {
  Frames frames;
  CapabilityController c(Params(), &frames);
  IdealRobot robot;
  ActionRequest r;
  r.capability = Capability::kLeftArm;
  const int id = c.Submit(r);
  robot.s.X_BE[0].translation().x() = NAN;
  c.Update(robot.s);
  EXPECT_TRUE(c.Command(Capability::kLeftArm).twist_B.allFinite());
  EXPECT_EQ(c.Command(Capability::kLeftArm).twist_B.norm(), 0.0);
  EXPECT_EQ(c.Status(id), RequestStatus::kRunning);
}

}  // namespace
}  // namespace marionette::locomanip
