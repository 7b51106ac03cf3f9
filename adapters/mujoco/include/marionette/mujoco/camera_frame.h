#pragma once
// MuJoCo's camera convention next to the optical one the perception code uses.
//
// A MuJoCo camera (and a site placed like it) looks along its −z with x right and y up; the
// optical frame (core/geometry/camera_intrinsics.h) looks along +z with x right and y down.

#include <Eigen/Geometry>

#include "marionette/core/kinematics/rigid_transform.h"

namespace marionette {

// The optical frame at a MuJoCo camera/site pose X_WS (any parent frame W).
inline Eigen::Isometry3d OpticalFromMujocoCamera(const Eigen::Isometry3d& X_WS) {
  Eigen::Isometry3d X = X_WS;
  X.linear() = X_WS.linear() * Eigen::Vector3d(1, -1, -1).asDiagonal();
  return X;
}

inline Eigen::Isometry3d ToIsometry(const RigidTransform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = X.rotation;
  out.translation() = X.translation;
  return out;
}

}  // namespace marionette
