#include "marionette/missions/pointing_operator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marionette {
namespace {

constexpr double kTremorStep_s = 1e-3;

}  // namespace

PointingOperator::PointingOperator(const PointingOperatorParams& params, std::uint64_t seed)
    : params_(params), rng_(seed) {
  if (!(params.tremor_rms_rad >= 0) || !(params.tremor_bandwidth_hz > 0) || !(params.sweep_speed_m_s > 0))
    throw std::invalid_argument("PointingOperator: tremor_rms_rad >= 0, tremor_bandwidth_hz > 0 and sweep_speed_m_s > 0 expected");
  path_ = {params.hand_W + Eigen::Vector3d::UnitX()};
  arc_ = {0.0};
}

Eigen::Vector3d PointingOperator::AimPoint(double t) const {
  if (path_.size() == 1 || t >= end_s_) return path_.back();
  if (t <= start_s_) return path_.front();
  double s = (t - start_s_) / (end_s_ - start_s_);  // 0..1 of the time
  if (minimum_jerk_) s = s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
  const double length = s * arc_.back();
  const auto it = std::upper_bound(arc_.begin(), arc_.end(), length);
  const std::size_t i = std::min<std::size_t>(std::max<std::ptrdiff_t>(it - arc_.begin(), 1), arc_.size() - 1);
  const double segment = arc_[i] - arc_[i - 1];
  const double f = segment > 0 ? (length - arc_[i - 1]) / segment : 1.0;
  return path_[i - 1] + f * (path_[i] - path_[i - 1]);
}

void PointingOperator::SetAim(const Eigen::Vector3d& target_W) {
  path_ = {target_W};
  arc_ = {0.0};
  start_s_ = end_s_ = 0.0;
}

void PointingOperator::AimAt(double t, const Eigen::Vector3d& target_W) {
  const Eigen::Vector3d from = AimPoint(t);
  path_ = {from, target_W};
  arc_ = {0.0, (target_W - from).norm()};
  start_s_ = t;
  end_s_ = t + std::max(params_.min_sweep_s, arc_.back() / params_.sweep_speed_m_s);
  minimum_jerk_ = true;
}

void PointingOperator::FollowPath(double t, const std::vector<Eigen::Vector3d>& points_W, double speed_m_s) {
  if (points_W.empty() || !(speed_m_s > 0)) throw std::invalid_argument("PointingOperator::FollowPath: points and a positive speed expected");
  const Eigen::Vector3d from = AimPoint(t);  // before the current path is cleared
  path_.clear();
  arc_.clear();
  path_.push_back(from);
  arc_.push_back(0.0);
  for (const Eigen::Vector3d& p : points_W) {
    arc_.push_back(arc_.back() + (p - path_.back()).norm());
    path_.push_back(p);
  }
  start_s_ = t;
  end_s_ = t + arc_.back() / speed_m_s;
  minimum_jerk_ = false;
}

Eigen::Isometry3d PointingOperator::Pose(double t) {
  // Tremor: first-order low-pass filtered white noise with the requested RMS.
  const double a = std::exp(-2.0 * M_PI * params_.tremor_bandwidth_hz * kTremorStep_s);
  const double b = params_.tremor_rms_rad * std::sqrt(1.0 - a * a);
  if (tremor_time_s_ == 0.0 && t > 0.0) tremor_time_s_ = t;  // no catching up from 0
  for (; tremor_time_s_ < t; tremor_time_s_ += kTremorStep_s)
    tremor_ = a * tremor_ + b * Eigen::Vector2d(normal_(rng_), normal_(rng_));
  const Eigen::Vector3d aim = AimPoint(t);
  Eigen::Vector3d z = aim - params_.hand_W;
  if (z.norm() < 1e-6) z = Eigen::Vector3d::UnitX();
  z.normalize();
  const Eigen::Vector3d helper = std::abs(z.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x = helper.cross(z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R;
  R << x, y, z;
  Eigen::Isometry3d X_WE = Eigen::Isometry3d::Identity();
  X_WE.translation() = params_.hand_W;
  X_WE.linear() = R * (Eigen::AngleAxisd(tremor_.x(), Eigen::Vector3d::UnitX()) *
                       Eigen::AngleAxisd(tremor_.y(), Eigen::Vector3d::UnitY())).toRotationMatrix();
  return X_WE;
}

}  // namespace marionette
