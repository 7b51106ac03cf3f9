// The laser-guided action modules and conditions as behavior-tree leaves, driving the
// Controller: RUNNING until the controller succeeds, FAILURE on refused requests, abort on halt,
// conditions on where the spot is, UserRequesting on the blackboard.
#include <gtest/gtest.h>

#include <map>
#include <optional>

#include "../bt/bt_test_helpers.h"
#include "marionette/core/locomanip/action_nodes.h"

namespace marionette::locomanip {
namespace {

using bt::NodeStatus;
using bt::testing::N;

class Spot final : public FrameSource {
 public:
  int Find(std::string_view name) const override { return name == "laser_spot" ? 0 : -1; }
  bool PoseInWorld(int id, Eigen::Isometry3d* X) const override {
    if (id != 0 || !visible) return false;
    *X = Eigen::Isometry3d::Identity();
    X->translation() = p_W;
    return true;
  }
  Eigen::Vector3d p_W{0.7, 0.1, 1.0};
  bool visible = true;
};

struct Rig {
  Spot spot;
  CapabilityController controller{CapabilityControllerParams{}, &spot};
  bt::testing::Harness h;
  RobotSnapshot robot;
  Rig() {
    RegisterLocomanipNodes(h.factory, controller);
    robot.X_BE[0].translation() = Eigen::Vector3d(0.5, 0.3, 1.0);
  }
  // Tick, then ten control cycles of an ideal left arm.
  NodeStatus Tick() {
    const NodeStatus s = h.Tick();
    for (int k = 0; k < 10; ++k) {
      controller.Update(robot);
      const CapabilityCommand& c = controller.Command(Capability::kLeftArm);
      if (c.active) robot.X_BE[0].translation() += c.twist_B.head<3>() * controller.params().dt;
    }
    return s;
  }
};

TEST(LocomanipNodes, ArmActionRunsUntilTheControllerSucceeds) {
  Rig rig;
  rig.h.Build(N("LeftArm", {{"command_mode", "Track"}, {"linear_mode", "Set"}, {"angular_mode", "None"},
                            {"final_goal_distance", "-0.1;0;0"}, {"linear_error_norm", "0.01"}}));
  int ticks = 0;
  NodeStatus s = NodeStatus::kRunning;
  while (s == NodeStatus::kRunning && ticks < 500) s = rig.Tick(), ++ticks;
  EXPECT_EQ(s, NodeStatus::kSuccess);
  EXPECT_GT(ticks, 5);
  EXPECT_LT((rig.robot.X_BE[0].translation() - Eigen::Vector3d(0.6, 0.1, 1.0)).norm(), 0.011);
}

TEST(LocomanipNodes, HaltAbortsTheRequestAndStopsTheCapability) {
  Rig rig;
  rig.h.Build(N("LeftArm", {}));
  EXPECT_EQ(rig.Tick(), NodeStatus::kRunning);
  EXPECT_TRUE(rig.controller.Command(Capability::kLeftArm).active);
  rig.h.tree->HaltTree();
  EXPECT_FALSE(rig.controller.Command(Capability::kLeftArm).active);  // at once, before any Update
  EXPECT_EQ(rig.controller.Command(Capability::kLeftArm).twist_B.norm(), 0.0);
}

TEST(LocomanipNodes, RefusedRequestsFailAndBadPortTextIsAnError) {
  Rig rig;
  rig.h.Build(N("LeftArm", {{"linear_mode", "None"}, {"angular_mode", "None"}}));
  EXPECT_EQ(rig.Tick(), NodeStatus::kFailure);
  Rig other;
  other.h.Build(N("BasePlanar", {{"goal_frame", "moon"}}));
  EXPECT_EQ(other.Tick(), NodeStatus::kFailure);
  Rig bad;
  bad.h.Build(N("Squat", {{"final_goal_distance", "1;2"}}));
  try {
    bad.Tick();
    ADD_FAILURE();
  } catch (const bt::NodeExecutionError& e) {
    EXPECT_NE(std::string(e.what()).find("final_goal_distance"), std::string::npos) << e.what();
  }
}

TEST(LocomanipNodes, ConditionsLookAtTheSpotInTheBaseFrame) {
  Rig rig;
  rig.controller.Update(rig.robot);
  auto tick = [&](bt::NodeDescription node) {
    Rig r;
    r.spot.p_W = rig.spot.p_W;
    r.h.Build(std::move(node));
    r.controller.Update(r.robot);
    return r.h.Tick();
  };
  EXPECT_EQ(tick(N("IsGoalInArmXYRange", {{"x_range", "0.3;0.9"}, {"y_range", "-0.5;0.5"}})), NodeStatus::kSuccess);
  EXPECT_EQ(tick(N("IsGoalInArmXYRange", {{"x_range", "0.8;0.9"}, {"y_range", "-0.5;0.5"}})), NodeStatus::kFailure);
  EXPECT_EQ(tick(N("IsGoalInArmZRange", {{"z_range", "0.9;1.1"}})), NodeStatus::kSuccess);
  EXPECT_EQ(tick(N("IsGoalInArmZRange", {{"z_range", "1.2;1.5"}})), NodeStatus::kFailure);
  // atan2(0.1, 0.7) = 0.142 rad
  EXPECT_EQ(tick(N("IsGoalInFront", {{"offset", "0.28"}, {"yaw_error", "0.1"}})), NodeStatus::kFailure);
  EXPECT_EQ(tick(N("IsGoalInFront", {{"offset", "0.1"}, {"yaw_error", "0.1"}})), NodeStatus::kSuccess);
  // Measured from the squat frame: the goal at z 1.0 with the pelvis at 0.7 is 0.3 above it, and
  // lowering the pelvis moves the range down with it.
  auto tick_squat = [&](double squat_height, const char* range) {
    Rig r;
    r.spot.p_W = rig.spot.p_W;
    r.robot.squat_height_B = squat_height;
    r.h.Build(N("IsGoalInArmZRange", {{"z_range", range}, {"reference", "squat"}}));
    r.controller.Update(r.robot);
    return r.h.Tick();
  };
  EXPECT_EQ(tick_squat(0.7, "0.2;0.4"), NodeStatus::kSuccess);
  EXPECT_EQ(tick_squat(0.9, "0.2;0.4"), NodeStatus::kFailure);
  EXPECT_EQ(tick_squat(0.9, "0.0;0.15"), NodeStatus::kSuccess);
  Rig bad_reference;
  bad_reference.h.Build(N("IsGoalInArmZRange", {{"z_range", "0;1"}, {"reference", "pelvis"}}));
  EXPECT_THROW(bad_reference.h.Tick(), bt::NodeExecutionError);
  Rig lost;
  lost.spot.visible = false;
  lost.h.Build(N("IsGoalInArmZRange", {{"z_range", "0;3"}}));
  EXPECT_EQ(lost.h.Tick(), NodeStatus::kFailure);
  Rig bad;
  bad.h.Build(N("IsGoalInArmZRange", {{"z_range", "2;1"}}));
  EXPECT_THROW(bad.h.Tick(), bt::NodeExecutionError);
}

TEST(LocomanipNodes, UserRequestingReadsTheBlackboard) {
  Rig rig;
  rig.h.Build(N("UserRequesting", {{"request", "grasp"}}));
  EXPECT_EQ(rig.h.Tick(), NodeStatus::kFailure);  // nothing requested yet
  rig.h.bb().Set<std::string>("user_request", "open");
  EXPECT_EQ(rig.h.Tick(), NodeStatus::kFailure);
  rig.h.bb().Set<std::string>("user_request", "grasp");
  EXPECT_EQ(rig.h.Tick(), NodeStatus::kSuccess);
}

TEST(LocomanipNodes, UserRequestingWithoutARequestIsTheGateOfTheTopTree) {
  Rig rig;
  rig.h.Build(N("UserRequesting", {}));
  EXPECT_EQ(rig.h.Tick(), NodeStatus::kFailure);  // no entry
  for (const char* none : {"", "none", "stop"}) {
    rig.h.bb().Set<std::string>("user_request", none);
    EXPECT_EQ(rig.h.Tick(), NodeStatus::kFailure) << none;
  }
  for (const char* any : {"grasp", "open", "track"}) {
    rig.h.bb().Set<std::string>("user_request", any);
    EXPECT_EQ(rig.h.Tick(), NodeStatus::kSuccess) << any;
  }
}

}  // namespace
}  // namespace marionette::locomanip
