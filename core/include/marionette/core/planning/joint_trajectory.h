#pragma once
// JointTrajectory: a piecewise-linear joint path timed within per-joint velocity and
// acceleration limits (the time parameterisation after planning and shortcutting).
//
// Each segment between waypoints is one straight line in joint space, travelled with a
// trapezoidal (or, when short, triangular) speed profile along the line, starting and ending at
// rest. The profile of a segment is the fastest one for which every joint stays within its
// `velocity` and `acceleration` limits (the joint with the largest |Δq|/limit sets it), so the
// trajectory never exceeds a limit and passes exactly through every waypoint — the geometry the
// collision checker validated is the geometry executed. Stopping at the waypoints costs some
// time at each corner; after shortcutting a path has few of them.
//
// Sample() neither allocates nor throws; the constructor validates its input.

#include <vector>

#include <Eigen/Core>

namespace marionette {

class JointTrajectory {
 public:
  JointTrajectory() = default;
  // `waypoints`: at least one, all the same size n as the limits; limits finite and > 0.
  // `start_s`: when the trajectory starts. Throws std::invalid_argument naming the waypoint or
  // joint that is wrong.
  JointTrajectory(std::vector<Eigen::VectorXd> waypoints, const Eigen::VectorXd& velocity_limit,
                  const Eigen::VectorXd& acceleration_limit, double start_s = 0.0);

  bool empty() const { return waypoints_.empty(); }
  double start_s() const { return start_s_; }
  double end_s() const { return start_s_ + (segment_end_.empty() ? 0.0 : segment_end_.back()); }
  double duration() const { return end_s() - start_s_; }
  const std::vector<Eigen::VectorXd>& waypoints() const { return waypoints_; }

  // Position and velocity at time t (clamped to the start/end; at rest outside). q and qdot must
  // be sized n.
  void Sample(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot) const;
  // Index of the segment (0-based; waypoints i -> i+1) travelled at time t.
  int SegmentAt(double t) const;

 private:
  struct Profile {
    double accel_s = 0.0;   // duration of the acceleration (and deceleration) phase
    double cruise_s = 0.0;  // duration at peak speed
    double peak = 0.0;      // peak speed along the segment, in segment fractions per second
    double accel = 0.0;     // acceleration along the segment, fractions per second²
  };
  // Fraction s of the segment done and its rate at time tau into the segment.
  static void Evaluate(const Profile& p, double tau, double* s, double* sdot);

  std::vector<Eigen::VectorXd> waypoints_;
  std::vector<Profile> profiles_;
  std::vector<double> segment_end_;  // end time of each segment, relative to start_s_
  double start_s_ = 0.0;
};

}  // namespace marionette
