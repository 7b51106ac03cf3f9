#pragma once
// AssistiveConfig: the assistive laser interface's set-up (thesis ch. 8) for one arm at one table,
// read from YAML (data/robots/assistive_arm/assistive.yaml): the tool frame, the paper keyboard's
// pose and timing, the dwell that makes a goal, the goal's height above the pointed surface, the
// planner, the occupancy map from the workspace camera, and the restricted boxes. Plain values
// here; the missions hand them to the planning adapter. LoadAssistiveConfig throws
// std::invalid_argument "FILE:LINE: field: problem (expected ...)".

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "marionette/core/assistive/dwell_goal.h"
#include "marionette/core/assistive/paper_keyboard.h"

namespace marionette {

struct AssistiveBoxConfig {
  std::string name;
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_size = Eigen::Vector3d::Zero();
  double yaw = 0.0;  // rad about the world z
};

struct AssistiveConfig {
  std::filesystem::path source;
  std::string tool_site = "right_tip";
  std::string camera = "workspace_camera";  // MJCF camera (and its site, "<camera>_site")
  PaperKeyboardParams keyboard;             // X_WK from keyboard.center and keyboard.yaw
  DwellGoalParams dwell;
  double approach_height_m = 0.10;          // the tool tip stops this far above the pointed spot
  double carry_height_m = 0.16;             // ... and this far while the gripper holds something
  // World z of the table top: what a held object reaches down to below the tip is measured at the
  // grasp from it, and a carry goal keeps that much (plus approach_height_m) above the spot.
  double table_height_m = 0.75;
  // Planning (planning adapter: ArmPlannerParams, CollisionSceneParams).
  std::string planner = "RRTConnect";
  double time_limit_s = 1.0;
  double check_resolution_rad = 0.02;
  double simplify_time_s = 0.004;
  double velocity_scale = 0.5;
  double padding_m = 0.01;
  // Occupancy map (planning adapter: OccupancyMapParams).
  double octomap_resolution_m = 0.02;
  int octomap_pixel_stride = 4;
  Eigen::Vector3d octomap_crop_min_W = Eigen::Vector3d(-0.7, -0.5, 0.7);
  Eigen::Vector3d octomap_crop_max_W = Eigen::Vector3d(0.7, 0.5, 1.7);
  double robot_filter_margin_m = 0.04;
  double octomap_rate_hz = 2.0;
  std::vector<AssistiveBoxConfig> boxes;
};

AssistiveConfig LoadAssistiveConfig(const std::filesystem::path& path);

}  // namespace marionette
