#pragma once
// A rigid transform X_AB (pose of frame B measured in frame A), stored as a rotation matrix and
// a translation so that composing and applying it costs no more than necessary.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace marionette {

struct RigidTransform {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // R_AB
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();    // p_AoBo_A, metres

  static RigidTransform Identity() { return {}; }

  // X_AC = X_AB * X_BC.
  RigidTransform operator*(const RigidTransform& X_BC) const {
    return {rotation * X_BC.rotation, rotation * X_BC.translation + translation};
  }
  // p_A = X_AB * p_B.
  Eigen::Vector3d operator*(const Eigen::Vector3d& p_B) const {
    return rotation * p_B + translation;
  }
  RigidTransform Inverse() const {
    return {rotation.transpose(), -(rotation.transpose() * translation)};
  }
  bool IsIdentity(double tolerance = 0.0) const {
    return (rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= tolerance &&
           translation.cwiseAbs().maxCoeff() <= tolerance;
  }
  bool AllFinite() const { return rotation.allFinite() && translation.allFinite(); }
};

// Rotation from URDF-style fixed-axis roll, pitch, yaw: R = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw);

// Rotation of `angle` radians about the unit vector `axis` (Rodrigues).
Eigen::Matrix3d RotationAboutAxis(const Eigen::Vector3d& axis, double angle);

// Rotation vector (axis * angle, |angle| <= pi) of R; used for orientation errors.
Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R);

}  // namespace marionette
