#pragma once
// SpotPipeline: one colour/depth frame's detection to the tracked 3D laser spot — the chain of
// thesis §7.3 after the 2D detector, the same for the simulator and a real RGB-D camera:
//   pixel -> point from the aligned depth (spot_depth.h) -> robot frame with the camera pose
//   from the robot's kinematics -> robot-body filter (robot_body_filter.h) -> tracker (stamp
//   gate, crop box, smoothing, lost timeout; spot_tracker.h).
// Frame R is whatever frame the camera pose and the kinematic data are given in (the robot's
// odometry frame in the missions, so that a spot on a wall stays put while the base moves).
// No allocation, no throw after construction.

#include <optional>

#include <Eigen/Geometry>

#include "marionette/core/geometry/camera_intrinsics.h"
#include "marionette/core/laser/robot_body_filter.h"
#include "marionette/core/laser/spot_depth.h"
#include "marionette/core/laser/spot_detector.h"
#include "marionette/core/laser/spot_tracker.h"

namespace marionette {

struct SpotPipelineParams {
  SpotDepthParams depth;
  SpotTrackerParams tracker;
};

// One frame as the camera delivered it.
struct SpotFrame {
  double colour_stamp_s = 0.0;
  double depth_stamp_s = 0.0;
  SpotDetection detection;
  CameraIntrinsics intrinsics;
  DepthImageView depth;
  Eigen::Isometry3d X_RC = Eigen::Isometry3d::Identity();  // optical frame in R (kinematics)
};

class SpotPipeline {
 public:
  // `body_filter` may be null (no robot in view); it must outlive the pipeline.
  explicit SpotPipeline(const SpotPipelineParams& params, const RobotBodyFilter* body_filter = nullptr);

  // `kinematics`: the robot's link poses in R at the frame's time (for the body filter; may be
  // null when there is no body filter).
  const SpotEstimate& Process(const SpotFrame& frame, const KinematicData* kinematics);
  const SpotEstimate& estimate() const { return tracker_.estimate(); }
  // The last frame's measured point in R before the tracker (nullopt: no detection or depth).
  const std::optional<Eigen::Vector3d>& last_point_R() const { return last_point_R_; }
  void Reset() { tracker_.Reset(); }

 private:
  SpotPipelineParams params_;
  const RobotBodyFilter* body_filter_;
  SpotTracker tracker_;
  std::optional<Eigen::Vector3d> last_point_R_;
};

}  // namespace marionette
