#pragma once
// R · Rot(±e_k, q) for a joint whose axis is a coordinate axis of its frame (Joint::aligned_axis):
// only the other two columns of R turn, a third of a general 3x3 product. Shared by forward
// kinematics and the dynamics' Newton–Euler pass (both per cycle, so inline).

#include <cmath>

#include <Eigen/Core>

namespace marionette {

// `axis_sign_times_q`: the signed angle, axis_J[k] · q.
inline void RotateAboutAlignedAxis(const Eigen::Matrix3d& R, int k, double axis_sign_times_q, Eigen::Matrix3d* out) {
  const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  const double c = std::cos(axis_sign_times_q), s = std::sin(axis_sign_times_q);
  out->col(k) = R.col(k);
  out->col(k1) = c * R.col(k1) + s * R.col(k2);
  out->col(k2) = c * R.col(k2) - s * R.col(k1);
}

}  // namespace marionette
