#include "marionette/core/planning/joint_trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace marionette {

JointTrajectory::JointTrajectory(std::vector<Eigen::VectorXd> waypoints, const Eigen::VectorXd& velocity_limit,
                                 const Eigen::VectorXd& acceleration_limit, double start_s)
    : waypoints_(std::move(waypoints)), start_s_(start_s) {
  const Eigen::Index n = velocity_limit.size();
  if (waypoints_.empty()) throw std::invalid_argument("JointTrajectory: at least one waypoint expected");
  if (acceleration_limit.size() != n)
    throw std::invalid_argument("JointTrajectory: " + std::to_string(n) + " acceleration limits expected, got " +
                                std::to_string(acceleration_limit.size()));
  if (!std::isfinite(start_s)) throw std::invalid_argument("JointTrajectory: start time is not finite");
  for (Eigen::Index j = 0; j < n; ++j)
    if (!(velocity_limit[j] > 0) || !(acceleration_limit[j] > 0) || !std::isfinite(velocity_limit[j]) ||
        !std::isfinite(acceleration_limit[j]))
      throw std::invalid_argument("JointTrajectory: joint " + std::to_string(j) +
                                  ": finite velocity and acceleration limits > 0 expected");
  for (std::size_t i = 0; i < waypoints_.size(); ++i)
    if (waypoints_[i].size() != n || !waypoints_[i].allFinite())
      throw std::invalid_argument("JointTrajectory: waypoint " + std::to_string(i) + ": " + std::to_string(n) +
                                  " finite joint values expected");
  double t = 0.0;
  for (std::size_t i = 0; i + 1 < waypoints_.size(); ++i) {
    const Eigen::VectorXd dq = (waypoints_[i + 1] - waypoints_[i]).cwiseAbs();
    // Along the segment s in [0, 1]: joint j moves dq_j s, so ṡ <= v_j/dq_j and s̈ <= a_j/dq_j.
    double vmax = std::numeric_limits<double>::infinity(), amax = vmax;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (dq[j] <= 0) continue;
      vmax = std::min(vmax, velocity_limit[j] / dq[j]);
      amax = std::min(amax, acceleration_limit[j] / dq[j]);
    }
    Profile p;
    if (std::isfinite(vmax)) {
      p.accel = amax;
      if (vmax * vmax / amax >= 1.0) {  // triangular: never reaches the speed limit
        p.accel_s = std::sqrt(1.0 / amax);
        p.peak = amax * p.accel_s;
      } else {
        p.accel_s = vmax / amax;
        p.peak = vmax;
        p.cruise_s = (1.0 - vmax * p.accel_s) / vmax;
      }
    }
    t += 2.0 * p.accel_s + p.cruise_s;
    profiles_.push_back(p);
    segment_end_.push_back(t);
  }
}

void JointTrajectory::Evaluate(const Profile& p, double tau, double* s, double* sdot) {
  const double total = 2.0 * p.accel_s + p.cruise_s;
  if (total <= 0) {
    *s = 1.0;
    *sdot = 0.0;
    return;
  }
  tau = std::clamp(tau, 0.0, total);
  if (tau < p.accel_s) {
    *s = 0.5 * p.accel * tau * tau;
    *sdot = p.accel * tau;
  } else if (tau < p.accel_s + p.cruise_s) {
    *s = 0.5 * p.accel * p.accel_s * p.accel_s + p.peak * (tau - p.accel_s);
    *sdot = p.peak;
  } else {
    const double r = total - tau;
    *s = 1.0 - 0.5 * p.accel * r * r;
    *sdot = p.accel * r;
  }
  *s = std::clamp(*s, 0.0, 1.0);
}

int JointTrajectory::SegmentAt(double t) const {
  if (segment_end_.empty()) return 0;
  const double tau = t - start_s_;
  const auto it = std::upper_bound(segment_end_.begin(), segment_end_.end(), tau);
  return static_cast<int>(std::min<std::ptrdiff_t>(it - segment_end_.begin(), segment_end_.size() - 1));
}

void JointTrajectory::Sample(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot) const {
  if (waypoints_.empty()) return;
  if (segment_end_.empty() || t - start_s_ >= segment_end_.back()) {
    q = waypoints_.back();
    qdot.setZero();
    return;
  }
  if (t <= start_s_) {
    q = waypoints_.front();
    qdot.setZero();
    return;
  }
  const int k = SegmentAt(t);
  const double begin = k == 0 ? 0.0 : segment_end_[k - 1];
  double s = 0.0, sdot = 0.0;
  Evaluate(profiles_[k], t - start_s_ - begin, &s, &sdot);
  q = waypoints_[k] + s * (waypoints_[k + 1] - waypoints_[k]);
  qdot = sdot * (waypoints_[k + 1] - waypoints_[k]);
}

}  // namespace marionette
