#pragma once
// PointingOperator: the scripted person of the laser missions, holding a laser pointer.
//
// The hand (emitter position) stands still; the person aims at points in the world. A new aim
// is reached with a minimum-jerk sweep (the way a person moves a pointer: fast in the middle,
// slow at both ends), a path is swept at constant speed, and on top of the aim sits
// physiological hand tremor: a band-limited random rotation of the beam (default 1.5 mrad RMS
// per axis, about 8 Hz bandwidth), i.e. a few millimetres of jitter at 2 m. The laser can be
// switched off and on. Every event is timestamped, so missions can measure the robot's
// reaction to it.
//
// Time is the simulation time; Pose(t) must be called with non-decreasing t.

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Geometry>

namespace marionette {

struct PointingOperatorParams {
  Eigen::Vector3d hand_W = Eigen::Vector3d(0, 0, 1.4);  // where the pointer is held
  double tremor_rms_rad = 1.5e-3;                        // per axis
  double tremor_bandwidth_hz = 8.0;
  double sweep_speed_m_s = 0.6;   // average speed of an aim change (its duration follows)
  double min_sweep_s = 0.4;
};

class PointingOperator {
 public:
  PointingOperator(const PointingOperatorParams& params, std::uint64_t seed);

  // Aims at `target_W` at once (the person raises the pointer already aimed).
  void SetAim(const Eigen::Vector3d& target_W);
  // Sweeps the aim from where it is now to `target_W`, starting at `t` (minimum jerk).
  void AimAt(double t, const Eigen::Vector3d& target_W);
  // Sweeps along `points_W` (the first is where the sweep starts from the current aim) at
  // `speed_m_s`, starting at t. The aim rests at the last point.
  void FollowPath(double t, const std::vector<Eigen::Vector3d>& points_W, double speed_m_s);
  void SetLaserOn(bool on) { on_ = on; }
  // The person moved: the pointer is held at `hand_W` from now on (the aim stays).
  void SetHand(const Eigen::Vector3d& hand_W) { params_.hand_W = hand_W; }
  bool laser_on() const { return on_; }
  // When the current sweep ends (the aim rests from then on).
  double sweep_end_s() const { return end_s_; }
  // The aim point without tremor at time t.
  Eigen::Vector3d AimPoint(double t) const;
  // The emitter pose at time t (beam along +z), tremor included.
  Eigen::Isometry3d Pose(double t);
  const PointingOperatorParams& params() const { return params_; }

 private:
  PointingOperatorParams params_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  bool on_ = true;
  // Current sweep: a polyline with arc-length parametrisation; minimum jerk for single aims.
  std::vector<Eigen::Vector3d> path_;
  std::vector<double> arc_;
  double start_s_ = 0.0, end_s_ = 0.0;
  bool minimum_jerk_ = true;
  // Tremor: two first-order filtered noises (rad), updated in 1 ms steps.
  Eigen::Vector2d tremor_ = Eigen::Vector2d::Zero();
  double tremor_time_s_ = 0.0;
};

}  // namespace marionette
