#pragma once
// 3D laser-spot tracking at camera rate (thesis §7.3): gates each detection, smooths the spot
// position, and reports when the spot is lost.
//
// Per colour image the caller passes one SpotObservation: whether the detector found the spot,
// and if so its 3D point in the robot frame R (from the aligned depth, see spot_depth.h) and
// whether that point lies on the robot's own body (robot_body_filter.h). A detection is
// accepted when
//   - the colour and depth images were taken within max_stamp_skew_s of each other,
//   - the point is finite and inside the crop box (the workspace the robot should react to),
//   - it is not on the robot,
// and then updates the second-order filter (spot_filter.h). Without an accepted detection the
// estimate holds — it settles on the last accepted measurement — until lost_timeout_s has passed since the
// last accepted one; then the spot is lost and `valid` is false until the next acceptance,
// which restarts the filter at the new point (no sweep from the old one). While the robot's own
// body hides the estimate from the camera (an arm that reached the spot stands in front of it),
// the hold lasts up to max_hidden_hold_s instead: the spot is not gone, the robot covers it.
// No allocation, no throw after construction.

#include <Eigen/Geometry>

#include "marionette/core/laser/spot_filter.h"

namespace marionette {

struct SpotTrackerParams {
  SpotFilterParams filter;
  double max_stamp_skew_s = 0.02;  // colour vs depth timestamp gate
  double lost_timeout_s = 0.5;     // no accepted detection for this long: lost
  // ... unless the robot's own body hides the estimate from the camera (SpotObservation::
  // hidden_by_robot: the arm reaching the spot stands in front of it); then it is held this long.
  // Short: with the laser switched off behind the arm the robot goes on for at most this long.
  double max_hidden_hold_s = 1.5;
  // Workspace crop box in the robot frame (default: everything).
  Eigen::AlignedBox3d crop_box_R{Eigen::Vector3d::Constant(-1e9), Eigen::Vector3d::Constant(1e9)};
};

struct SpotObservation {
  double colour_stamp_s = 0.0;
  double depth_stamp_s = 0.0;
  bool detected = false;                      // the 2D detector found a spot
  bool has_point = false;                     // a 3D point could be computed from depth
  Eigen::Vector3d p_R = Eigen::Vector3d::Zero();
  bool on_robot = false;                      // the point lies on the robot's body
  // The robot's body is between the camera and the current estimate (no detection expected).
  bool hidden_by_robot = false;
};

enum class SpotRejection { kNone, kNotDetected, kNoDepth, kStampSkew, kOutsideCropBox, kOnRobot, kNonFinite };
const char* ToString(SpotRejection r);

struct SpotEstimate {
  bool valid = false;     // a spot is being tracked (seen within lost_timeout_s)
  bool fresh = false;     // this observation was accepted
  Eigen::Vector3d p_R = Eigen::Vector3d::Zero();  // filtered position, robot frame
  Eigen::Vector3d v_R = Eigen::Vector3d::Zero();  // filtered velocity
  Eigen::Vector3d raw_p_R = Eigen::Vector3d::Zero();  // last accepted measurement
  double last_seen_s = -1.0;                      // colour stamp of the last acceptance
  bool hidden = false;                            // held because the robot's body hides it
  SpotRejection rejection = SpotRejection::kNone;  // why this observation was not used
};

class SpotTracker {
 public:
  // Throws std::invalid_argument for invalid filter parameters, negative gates or an empty
  // crop box.
  explicit SpotTracker(const SpotTrackerParams& params = {});

  // One colour frame; `observation.colour_stamp_s` is the time. Stamps going backwards reset
  // the tracker (a replayed log, a restarted camera).
  const SpotEstimate& Update(const SpotObservation& observation);
  void Reset();

  const SpotEstimate& estimate() const { return estimate_; }
  const SpotTrackerParams& params() const { return params_; }

 private:
  SpotTrackerParams params_;
  SpotFilter filter_;
  SpotEstimate estimate_;
  double last_stamp_s_ = -1.0;
};

}  // namespace marionette
