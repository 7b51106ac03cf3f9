#include "marionette/core/autonomy/bimanual_grasp.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

namespace marionette {
namespace {

void Require(bool ok, const std::string& field, double value, const char* expected) {
  if (!ok) throw std::invalid_argument("bimanual grasp: " + field + " = " + std::to_string(value) + ", expected " + expected);
}

}  // namespace

void ValidateBimanualGraspParams(const BimanualGraspParams& p) {
  Require(std::isfinite(p.safety_gain) && p.safety_gain > 1.0, "safety_gain (k)", p.safety_gain, "> 1");
  Require(std::isfinite(p.static_friction) && p.static_friction > 0.0, "static_friction (mu_s)", p.static_friction, "> 0");
  Require(std::isfinite(p.gravity) && p.gravity > 0.0, "gravity", p.gravity, "> 0");
  const char* axis[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    Require(std::isfinite(p.damping[i]) && p.damping[i] > 0.0, std::string("damping.") + axis[i], p.damping[i], "> 0 (N s/m)");
    Require(std::isfinite(p.stiffness[i]) && p.stiffness[i] >= 0.0, std::string("stiffness.") + axis[i], p.stiffness[i],
            ">= 0 (N/m)");
  }
  Require(std::isfinite(p.max_correction_speed) && p.max_correction_speed > 0.0, "max_correction_speed",
          p.max_correction_speed, "> 0 (m/s)");
}

double RequiredGraspForce(const BimanualGraspParams& p, double mass_kg) {
  return p.safety_gain * mass_kg * p.gravity / (2.0 * p.static_friction);
}

Eigen::Matrix3d ObjectFrame(const Eigen::Vector3d& p_left, const Eigen::Vector3d& p_right) {
  Eigen::Vector3d y = p_left - p_right;
  const double n = y.norm();
  y = n > 1e-9 ? Eigen::Vector3d(y / n) : Eigen::Vector3d::UnitY();
  Eigen::Vector3d z = Eigen::Vector3d::UnitZ() - y.z() * y;
  if (z.norm() < 1e-6) z = Eigen::Vector3d::UnitX() - y.x() * y;  // contacts one above the other
  z.normalize();
  Eigen::Matrix3d R;
  R.col(0) = y.cross(z);
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

void MassEstimator::Add(const Eigen::Vector3d& f_left, const Eigen::Vector3d& f_right) {
  const double m = -(f_left.z() + f_right.z()) / gravity_;
  ++n_;
  const double delta = m - mean_;
  mean_ += delta / n_;
  m2_ += delta * (m - mean_);
}

double MassEstimator::std_kg() const { return n_ > 1 ? std::sqrt(m2_ / (n_ - 1)) : 0.0; }

CooperativeTransport::CooperativeTransport(const BimanualGraspParams& params) : params_(params) {
  ValidateBimanualGraspParams(params_);
}

void CooperativeTransport::Start(const Eigen::Vector3d& p_left, const Eigen::Vector3d& p_right,
                                 const Eigen::Matrix3d& R_WB) {
  right_from_left_B_ = R_WB.transpose() * (p_right - p_left);
}

HandVelocities CooperativeTransport::Velocities(const Eigen::Vector3d& xdot, double f_bar, const Eigen::Vector3d& f_left,
                                                const Eigen::Vector3d& f_right, const Eigen::Vector3d& p_left,
                                                const Eigen::Vector3d& p_right, const Eigen::Matrix3d& R_WB,
                                                bool use_stiffness) const {
  HandVelocities out;
  out.R_b = ObjectFrame(p_left, p_right);
  const Eigen::Vector3d fl_b = out.R_b.transpose() * f_left, fr_b = out.R_b.transpose() * f_right;
  out.force_error_left_b = Eigen::Vector3d(0.0, fl_b.y() - f_bar, 0.0);
  out.force_error_right_b = Eigen::Vector3d(0.0, fr_b.y() + f_bar, 0.0);
  const Eigen::Vector3d p_d_right = p_left + R_WB * right_from_left_B_;
  auto correction = [&](const Eigen::Vector3d& error_b, const Eigen::Vector3d& position_error) {
    Eigen::Vector3d c = (out.R_b * error_b + (use_stiffness ? Eigen::Vector3d(params_.stiffness.cwiseProduct(position_error))
                                                            : Eigen::Vector3d::Zero()))
                            .cwiseQuotient(params_.damping);
    const double n = c.norm();
    if (n > params_.max_correction_speed) c *= params_.max_correction_speed / n;
    return c;
  };
  // The follower's position error only across the squeeze axis (x_b, z_b): along y_b the force
  // law alone sets the grasp width (else the two fight and the pair drifts sideways).
  const Eigen::Vector3d y_b = out.R_b.col(1);
  Eigen::Vector3d follower_error = p_d_right - p_right;
  follower_error -= y_b * y_b.dot(follower_error);
  out.left = xdot + correction(out.force_error_left_b, Eigen::Vector3d::Zero());
  out.right = xdot + correction(out.force_error_right_b, follower_error);
  return out;
}

}  // namespace marionette
