#pragma once
// LaserRig: the plumbing the laser-guided missions share (thesis ch. 7), closed loop:
//
//   scripted person (PointingOperator) -> laser cast into the world, spot drawn into the
//   rendered head-camera image, D435-like depth noise -> spot detector (SpotNet by default) ->
//   SpotPipeline (depth -> odometry frame with the measured kinematics -> robot-body filter ->
//   tracker) -> frame "laser_spot" -> behavior tree (XML, our engine, locomanip leaves) ->
//   CapabilityController -> WholeBodyMapping -> whole-body IK -> RobotIo -> physics.
//
// Rates: physics and IK 1 kHz; camera (render + detection) `camera_rate_hz`, results reach the
// tracker `perception_latency_s` after capture (capture, transfer, inference); tree and
// controller every `tree_period_s`.
// Goal frames for the trees: "laser_spot" and every MJCF site on the robot (e.g. "right_tip",
// "pelvis_site"), both from the robot's own estimate (tracker, measured kinematics).
// The operator's discrete requests (grasp, open, track, stop) go to the root blackboard entry
// `user_request`. Every RUNNING interval of every action node is logged (plots, active times).

#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "marionette/core/laser/spot_pipeline.h"
#include "marionette/core/locomanip/capability_controller.h"
#include "marionette/missions/mission.h"
#include "marionette/missions/mission_recorder.h"
#include "marionette/missions/pointing_operator.h"
#include "marionette/missions/simulated_robot.h"

namespace marionette {

struct LaserRigParams {
  std::filesystem::path tree;         // behavior tree XML (BehaviorTree.CPP v4)
  std::string camera = "head_camera";
  std::string camera_site = "head_camera_site";  // the same frame on the robot's kinematics
  int camera_width = 1280;
  int camera_height = 720;
  double camera_rate_hz = 30.0;
  double perception_latency_s = 0.04;
  double tree_period_s = 0.01;
  std::string squat_site = "pelvis_site";  // RobotSnapshot::squat_height_B
  std::string operator_body = "person";    // the beam passes through it (the pointer is in its hand); "" = none
  std::string detector = "nn";             // "nn" (SpotNet, data/models/spotnet.pt) or "hsv"
  SpotPipelineParams perception;
  locomanip::CapabilityControllerParams controller;
  PointingOperatorParams pointer;
  std::vector<std::string> held_joints = {"torso_yaw"};
};

// One RUNNING interval of an action node.
struct ActionInterval {
  std::string node;  // node name (its registration ID when unnamed)
  double begin_s = 0.0, end_s = -1.0;  // end < begin: still running
};

class LaserRig {
 public:
  LaserRig(const MissionOptions& options, const std::filesystem::path& world, LaserRigParams params,
           std::vector<std::string> extra_columns = {});
  ~LaserRig();

  SimulatedRobot& robot() { return *robot_; }
  PointingOperator& pointer() { return *pointer_; }
  MissionRecorder& recorder() { return *recorder_; }
  locomanip::CapabilityController& controller() { return *controller_; }
  const SpotEstimate& spot() const { return pipeline_->estimate(); }
  double time() const;

  // Call once the scene is placed: loads the tree, builds the recorder.
  void Start();
  // The operator's discrete request (root blackboard `user_request`).
  void SetUserRequest(const std::string& request);
  // The request as the tree left it (a subtree's _onSuccess resets it to "none").
  std::string UserRequest() const;
  // The operator starts moving the spot on purpose now: the robot's response is timed from the
  // moment the aim has moved 2 cm (spot_to_motion_latency_ms) until a capability's command
  // changes by 0.01 m/s (or rad/s).
  void MarkSpotMoved();
  // One 1 ms control cycle; false when the viewer window was closed.
  bool Cycle(const std::vector<double>& extra = {});
  // Cycles until `done()` (checked every cycle) or `seconds` have passed; true when done.
  bool RunUntil(double seconds, const std::function<bool()>& done, const std::vector<double>* extra = nullptr);
  void SetCycleHook(std::function<void()> hook) { cycle_hook_ = std::move(hook); }

  // Where the beam landed in the last camera frame: the dot the person sees (simulator); nullopt
  // while the laser is off or the beam hits nothing.
  std::optional<Eigen::Vector3d> LaserDot() const;
  // World position of a robot site (simulator), e.g. the end-effector tip.
  Eigen::Vector3d SitePosition(const std::string& site) const;
  const std::vector<ActionInterval>& action_intervals() const { return intervals_; }
  // Summary fields: perception, detections_per_s, detector timing, spot_to_motion_latency_ms,
  // per-action active time, tree and lost-spot counts.
  void AddLaserSummary(nlohmann::json* summary) const;
  // Writes the last head-camera image (as the detector saw it) with the detection marked: a
  // green ring when detected, a red one at the best candidate otherwise.
  void SaveCameraImage(const std::filesystem::path& png) const;
  // Intervals of the named action nodes, for PlotSpec::intervals.
  std::vector<ShadedInterval> Shading(const std::vector<std::string>& nodes) const;

 private:
  class Frames;

  void Perceive();
  void DeliverPerception();
  void TickTree();
  void Snapshot(locomanip::RobotSnapshot* snapshot) const;
  void TrackResponse();
  std::vector<double> Row() const;

  MissionOptions options_;
  LaserRigParams params_;
  std::unique_ptr<SimulatedRobot> robot_;
  std::unique_ptr<PointingOperator> pointer_;
  std::unique_ptr<MissionRecorder> recorder_;
  std::vector<std::string> extra_columns_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<RobotBodyFilter> body_filter_;
  std::unique_ptr<SpotPipeline> pipeline_;
  std::unique_ptr<Frames> frames_;
  std::unique_ptr<locomanip::CapabilityController> controller_;
  std::function<void()> cycle_hook_;
  std::vector<ActionInterval> intervals_;
  std::vector<double> row_;
  double next_frame_s_ = 0.0;
  double next_tick_s_ = 0.0;
};

}  // namespace marionette
