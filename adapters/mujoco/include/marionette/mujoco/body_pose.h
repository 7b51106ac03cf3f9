#pragma once
// A body's pose in the world from MuJoCo's kinematics (xpos, xmat of the last forward pass).
#include <Eigen/Geometry>

#include <mujoco/mujoco.h>

namespace marionette {

inline Eigen::Isometry3d BodyPose(const mjData* d, int body) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * body);
  X.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
  return X;
}

}  // namespace marionette
