#include "marionette/core/laser/spot_filter.h"

#include <cmath>
#include <stdexcept>

namespace marionette {

SpotFilter::SpotFilter(const SpotFilterParams& params) : params_(params) {
  if (!(params.bandwidth > 0) || !std::isfinite(params.bandwidth))
    throw std::invalid_argument("spot filter: bandwidth must be finite and > 0 rad/s");
  if (!(params.damping > 0) || !std::isfinite(params.damping))
    throw std::invalid_argument("spot filter: damping must be finite and > 0");
}

void SpotFilter::Reset(const Eigen::Vector3d& p) {
  x_ = p;
  v_.setZero();
}

const Eigen::Vector3d& SpotFilter::Step(const Eigen::Vector3d& u, double dt) {
  if (!u.allFinite() || !std::isfinite(dt) || dt <= 0) return x_;
  const double w = params_.bandwidth, z = params_.damping;
  if (dt * w > 20.0) {  // long gap: the filter would have settled on u
    Reset(u);
    return x_;
  }
  const double max_step = 0.1 / w;
  const int n = static_cast<int>(std::ceil(dt / max_step));
  const double h = dt / n;
  auto accel = [&](const Eigen::Vector3d& x, const Eigen::Vector3d& v) -> Eigen::Vector3d {
    return w * w * (u - x) - 2.0 * z * w * v;
  };
  for (int i = 0; i < n; ++i) {  // classic Runge-Kutta 4 on (x, v)
    const Eigen::Vector3d k1x = v_, k1v = accel(x_, v_);
    const Eigen::Vector3d k2x = v_ + 0.5 * h * k1v, k2v = accel(x_ + 0.5 * h * k1x, v_ + 0.5 * h * k1v);
    const Eigen::Vector3d k3x = v_ + 0.5 * h * k2v, k3v = accel(x_ + 0.5 * h * k2x, v_ + 0.5 * h * k2v);
    const Eigen::Vector3d k4x = v_ + h * k3v, k4v = accel(x_ + h * k3x, v_ + h * k3v);
    x_ += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v_ += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return x_;
}

}  // namespace marionette
