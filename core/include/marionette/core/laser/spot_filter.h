#pragma once
// Second-order smoothing of the tracked laser spot position (thesis §7.3; the authors' code
// uses bandwidth 9 rad/s, damping 1): each axis of x follows the measurement u as
//   ẍ = ω² (u − x) − 2 ζ ω ẋ,
// a critically damped (ζ = 1) low-pass that gives a smooth reference with a velocity, without
// overshoot. Integrated with Runge-Kutta 4 in sub-steps of at most 0.1/ω, so any camera period
// is stable and accurate. No allocation.

#include <Eigen/Core>

namespace marionette {

struct SpotFilterParams {
  double bandwidth = 9.0;  // ω, rad/s (> 0)
  double damping = 1.0;    // ζ (> 0)
};

class SpotFilter {
 public:
  // Throws std::invalid_argument for a non-positive or non-finite bandwidth or damping.
  explicit SpotFilter(const SpotFilterParams& params = {});

  // Starts at `p` at rest.
  void Reset(const Eigen::Vector3d& p);
  // Advances by dt (s, >= 0) towards the measurement `u`; returns the filtered position.
  // A non-finite u or dt leaves the state unchanged.
  const Eigen::Vector3d& Step(const Eigen::Vector3d& u, double dt);

  const Eigen::Vector3d& position() const { return x_; }
  const Eigen::Vector3d& velocity() const { return v_; }
  const SpotFilterParams& params() const { return params_; }

 private:
  SpotFilterParams params_;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_ = Eigen::Vector3d::Zero();
};

}  // namespace marionette
