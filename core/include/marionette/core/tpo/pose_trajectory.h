#pragma once
// PoseTrajectory: a smooth trajectory through recorded end-effector poses (TPO teaching
// [T 4.3.3]). Each segment between consecutive poses is a minimum-jerk (quintic) blend —
// zero velocity and acceleration at every waypoint — for the position, and a slerp with the
// same time scaling for the orientation. Segment durations follow the larger of
// distance / max_speed and angle / max_angular_speed (at least min_segment_s).

#include <vector>

#include <Eigen/Geometry>

#include "marionette/core/kinematics/rigid_transform.h"

namespace marionette {

struct PoseTrajectorySample {
  RigidTransform X_WP;                                    // desired pose
  Eigen::Vector3d v_WP = Eigen::Vector3d::Zero();         // m/s
  Eigen::Vector3d w_WP = Eigen::Vector3d::Zero();         // rad/s
  int segment = 0;                                        // index of the waypoint being approached
};

class PoseTrajectory {
 public:
  PoseTrajectory() = default;
  // `waypoints[0]` is the start pose. Throws std::invalid_argument for fewer than 2 poses or
  // non-positive speeds.
  PoseTrajectory(std::vector<RigidTransform> waypoints, double max_speed, double max_angular_speed,
                 double min_segment_s = 0.5);

  double duration() const { return times_.empty() ? 0.0 : times_.back(); }
  // Times at which each waypoint is reached (times()[0] = 0).
  const std::vector<double>& times() const { return times_; }
  const std::vector<RigidTransform>& waypoints() const { return waypoints_; }
  // Sample at time t (clamped to [0, duration]). No allocation.
  PoseTrajectorySample Evaluate(double t) const;

 private:
  std::vector<RigidTransform> waypoints_;
  std::vector<Eigen::Quaterniond> orientations_;
  std::vector<double> times_;
};

}  // namespace marionette
