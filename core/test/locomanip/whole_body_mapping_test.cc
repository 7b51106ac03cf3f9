// The capability commands as whole-body IK tasks, on the planar-base test robot (base x, y, yaw;
// a two-joint "left arm" ending at link "tool"): the base moves only when a base capability is
// active, an active arm moves its end-effector as commanded while the base is prescribed, and
// an aborted capability's joints are told to stop in the same control cycle.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <string>

#include "../test_robots.h"
#include "marionette/core/locomanip/whole_body_mapping.h"

namespace marionette::locomanip {
namespace {

class OneSpot final : public FrameSource {
 public:
  int Find(std::string_view name) const override { return name == "laser_spot" ? 0 : -1; }
  bool PoseInWorld(int id, Eigen::Isometry3d* X) const override {
    if (id != 0) return false;
    *X = Eigen::Isometry3d::Identity();
    X->translation() = Eigen::Vector3d(1.2, 0.0, 0.6);
    return true;
  }
};

struct Fixture {
  Fixture() : model(testing::PlanarBaseRobot()), controller(CapabilityControllerParams{}, &frames), wbc(model, Params()) {
    WholeBodyMap map;
    map.base_q = {0, 1, 2};
    map.arm_q[0] = {3, 4};
    map.ee_link[0] = model.LinkIndex("tool");
    mapping = std::make_unique<WholeBodyMapping>(model, map);
    state.q = Eigen::VectorXd::Zero(2);
    state.q << 0.3, -0.6;
    state.qdot = Eigen::VectorXd::Zero(2);
    state.tau = Eigen::VectorXd::Zero(2);
    wbc.Reset(state);
    command.q_ref = command.qdot_ref = command.tau_feedforward = Eigen::VectorXd::Zero(2);
  }
  WholeBodyParams Params() const {
    WholeBodyParams p;
    p.dt = 1e-3;
    p.io_joint_q = {3, 4};
    p.base_q = {0, 1, 2};
    p.velocity_limit = Eigen::VectorXd::Constant(5, 1.0);
    p.acceleration_limit = Eigen::VectorXd::Constant(5, 50.0);
    p.driven.assign(5, 1);
    return p;
  }
  // One control cycle: the controller at `snapshot`, the mapping, the IK.
  Eigen::VectorXd Cycle() {
    wbc.Update(state);
    RobotSnapshot snapshot;
    const RigidTransform X = wbc.data().X_RL[model.LinkIndex("tool")];
    snapshot.X_BE[0].translation() = X.translation;
    snapshot.X_BE[0].linear() = X.rotation;
    controller.Update(snapshot);
    mapping->Apply(controller, 0.0, &wbc);
    wbc.Solve(&command);
    state.q = command.q_ref;  // an ideal position-controlled robot
    return wbc.qdot();
  }
  KinematicModel model;
  OneSpot frames;
  CapabilityController controller;
  WholeBodyController wbc;
  std::unique_ptr<WholeBodyMapping> mapping;
  RobotState state;
  RobotCommand command;
};

ActionRequest ArmRequest() {
  ActionRequest r;
  r.capability = Capability::kLeftArm;
  r.command_mode = CommandMode::kTrack;
  r.linear_mode = AxisMode::kSet;
  r.angular_mode = AxisMode::kNone;
  r.goal_frame = "laser_spot";
  return r;
}

TEST(WholeBodyMapping, TheArmMovesAloneAndStopsWhenItsRequestIsAborted) {
  Fixture f;
  Eigen::VectorXd qdot = f.Cycle();
  EXPECT_EQ(qdot.norm(), 0.0);  // nothing requested: everything held
  std::string error;
  const int id = f.controller.Submit(ArmRequest(), &error);
  ASSERT_GT(id, 0) << error;
  for (int k = 0; k < 50; ++k) qdot = f.Cycle();
  EXPECT_GT(qdot.tail<2>().norm(), 0.05);   // the arm moves towards the spot
  EXPECT_EQ(qdot.head<3>().norm(), 0.0);    // the base does not (no base capability)
  f.controller.Abort(id);
  EXPECT_FALSE(f.controller.Command(Capability::kLeftArm).active);  // the command is gone at once
  const double before = qdot.tail<2>().cwiseAbs().maxCoeff();
  qdot = f.Cycle();
  // The next cycle's joint velocities fall at the acceleration limit (50 rad/s² here).
  EXPECT_LE(qdot.tail<2>().cwiseAbs().maxCoeff(), std::max(0.0, before - 50.0 * 1e-3) + 1e-9);
  for (int k = 0; k < 100; ++k) qdot = f.Cycle();
  EXPECT_NEAR(qdot.norm(), 0.0, 1e-12);
}

TEST(WholeBodyMapping, ABaseRequestDrivesTheBaseJoints) {
  Fixture f;
  ActionRequest r;
  r.capability = Capability::kBaseYaw;
  r.command_mode = CommandMode::kTrack;
  r.linear_mode = AxisMode::kNone;
  r.angular_mode = AxisMode::kSet;
  r.goal_frame = "laser_spot";
  r.final_ref_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  ASSERT_GT(f.controller.Submit(r), 0);
  Eigen::VectorXd qdot;
  for (int k = 0; k < 50; ++k) qdot = f.Cycle();
  EXPECT_GT(std::abs(qdot[2]), 0.01);          // turning
  EXPECT_EQ(qdot.tail<2>().norm(), 0.0);      // the arm is held
}

}  // namespace
}  // namespace marionette::locomanip
