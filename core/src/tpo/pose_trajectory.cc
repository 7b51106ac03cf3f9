#include "marionette/core/tpo/pose_trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marionette {

PoseTrajectory::PoseTrajectory(std::vector<RigidTransform> waypoints, double max_speed, double max_angular_speed,
                               double min_segment_s)
    : waypoints_(std::move(waypoints)) {
  if (waypoints_.size() < 2) throw std::invalid_argument("teaching trajectory needs at least 2 poses");
  if (!(max_speed > 0) || !(max_angular_speed > 0))
    throw std::invalid_argument("teaching trajectory speeds must be > 0");
  times_.push_back(0.0);
  for (const RigidTransform& X : waypoints_) {
    Eigen::Quaterniond q(X.rotation);
    q.normalize();
    if (!orientations_.empty() && orientations_.back().dot(q) < 0) q.coeffs() = -q.coeffs();
    orientations_.push_back(q);
  }
  for (std::size_t i = 1; i < waypoints_.size(); ++i) {
    const double distance = (waypoints_[i].translation - waypoints_[i - 1].translation).norm();
    const double angle = orientations_[i - 1].angularDistance(orientations_[i]);
    // Peak speed of a quintic blend is 1.875 × the average speed.
    const double duration =
        std::max({min_segment_s, 1.875 * distance / max_speed, 1.875 * angle / max_angular_speed});
    times_.push_back(times_.back() + duration);
  }
}

PoseTrajectorySample PoseTrajectory::Evaluate(double t) const {
  PoseTrajectorySample out;
  if (times_.empty()) return out;
  t = std::clamp(t, 0.0, times_.back());
  std::size_t k = 1;
  while (k + 1 < times_.size() && t > times_[k]) ++k;
  const double T = times_[k] - times_[k - 1];
  const double u = T > 0 ? (t - times_[k - 1]) / T : 1.0;
  // Minimum-jerk time scaling s(u) = 10u³ − 15u⁴ + 6u⁵ and its derivative.
  const double s = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
  const double ds = T > 0 ? 30.0 * u * u * (1.0 - u) * (1.0 - u) / T : 0.0;
  const Eigen::Vector3d& p0 = waypoints_[k - 1].translation;
  const Eigen::Vector3d& p1 = waypoints_[k].translation;
  out.X_WP.translation = p0 + s * (p1 - p0);
  out.v_WP = ds * (p1 - p0);
  const Eigen::Quaterniond q = orientations_[k - 1].slerp(s, orientations_[k]);
  out.X_WP.rotation = q.toRotationMatrix();
  const Eigen::AngleAxisd delta(orientations_[k] * orientations_[k - 1].conjugate());
  out.w_WP = ds * delta.angle() * delta.axis();
  out.segment = static_cast<int>(k);
  return out;
}

}  // namespace marionette
