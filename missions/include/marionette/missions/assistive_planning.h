#pragma once
// AssistivePlanning: the assistive arm's collision-free motion from assistive.yaml (thesis §8.2,
// environment mode) — the occupancy map built from the workspace camera's depth (the arm's own
// body filtered out at the configuration each image was taken in), the restricted boxes, the
// collision scene over the arm's capsules and the OMPL planner for the tool frame.
//
// The camera is fixed over the table: its pose is its calibration (the MJCF site placed like the
// camera), not something read from the simulator while running. Depth comes in as the camera
// delivers it (noisy, with holes).

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "marionette/config/assistive_config.h"
#include "marionette/missions/simulated_robot.h"
#include "marionette/planning/arm_planner.h"
#include "marionette/planning/collision_scene.h"
#include "marionette/planning/occupancy_map.h"
#include "marionette/render/rgbd_frame.h"

namespace marionette {

struct AssistivePlanningOptions {
  // false: the benchmark's baseline — plain FCL checks, no straight-line try, OMPL's unbounded
  // simplifySolution; true: the project's configuration (collision_scene.h, arm_planner.h).
  bool fast = true;
  std::uint64_t seed = 1;
};

class AssistivePlanning {
 public:
  // Throws std::invalid_argument naming the config field (unknown tool site or camera, planner).
  AssistivePlanning(const SimulatedRobot& robot, const AssistiveConfig& config, const AssistivePlanningOptions& options = {});
  ~AssistivePlanning();

  // One workspace-camera depth frame into the occupancy map; `measured` is the arm's kinematics
  // when the frame was taken. Returns the points inserted.
  int Integrate(const RgbdFrame& frame, const KinematicData& measured);
  // The goal for a pointed spot: the tool tip `height_m` above it, tool axis down, the gripper
  // turned `yaw` about the vertical.
  RigidTransform GoalAbove(const Eigen::Vector3d& spot_W, double yaw, double height_m) const;
  // Yaw about the vertical of the tool's jaw axis at a tool pose (for keeping the user's yaw).
  static double ToolYaw(const RigidTransform& X_WT);

  const Eigen::Isometry3d& X_WC() const { return X_WC_; }  // optical frame of the camera
  planning::OccupancyMap& map() { return *map_; }
  planning::CollisionScene& scene() { return *scene_; }
  planning::ArmPlanner& planner() { return *planner_; }
  const LinkFrame& tool() const { return tool_; }
  const std::vector<int>& arm_q() const { return arm_q_; }
  const AssistiveConfig& config() const { return config_; }

 private:
  AssistiveConfig config_;
  LinkFrame tool_;
  std::vector<int> arm_q_;
  Eigen::Isometry3d X_WC_ = Eigen::Isometry3d::Identity();
  std::unique_ptr<RobotBodyFilter> body_filter_;
  std::unique_ptr<planning::OccupancyMap> map_;
  std::unique_ptr<planning::CollisionScene> scene_;
  std::unique_ptr<planning::ArmPlanner> planner_;
};

}  // namespace marionette
