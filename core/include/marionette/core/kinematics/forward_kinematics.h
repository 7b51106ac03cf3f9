#pragma once
// Forward kinematics and geometric Jacobians on a KinematicModel.
//
// KinematicData is the per-configuration state (allocated once per model); ForwardKinematics
// fills it and the Jacobian functions read it. None of these allocate or throw once the data
// exists (indices are checked with assertions only).
//
// Jacobians are expressed in the root frame: for a point P fixed on link L,
//   [v_P; ω_L] = J(q) q̇,  J is 6 x num_q with rows linear x,y,z then angular x,y,z.
// Columns of joints that are not on the root→L chain are zero.

#include <vector>

#include <Eigen/Core>

#include "marionette/core/kinematics/kinematic_model.h"

namespace marionette {

struct KinematicData {
  explicit KinematicData(const KinematicModel& model);

  std::vector<RigidTransform> X_RL;           // pose of each link in the root frame (num_links)
  std::vector<Eigen::Vector3d> joint_axis_R;  // axis of each joint in the root frame (num_joints)
  std::vector<Eigen::Vector3d> joint_origin_R;  // joint frame origin in the root frame (num_joints)
};

// Computes all link poses for configuration q (size num_q).
void ForwardKinematics(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                       KinematicData* data);

// 6 x num_q Jacobian of point p_LP (in link frame) on link `link`. Requires ForwardKinematics.
void PointJacobian(const KinematicModel& model, const KinematicData& data, int link,
                   const Eigen::Vector3d& p_LP, Eigen::Ref<Eigen::MatrixXd> J);

// 3 x num_q linear (translational) Jacobian of point p_LP on `link`.
void PointLinearJacobian(const KinematicModel& model, const KinematicData& data, int link,
                         const Eigen::Vector3d& p_LP, Eigen::Ref<Eigen::MatrixXd> J);

// Pose of point frame: X_RP = X_RL * X_LP.
inline RigidTransform FramePose(const KinematicData& data, int link, const RigidTransform& X_LP) {
  return data.X_RL[link] * X_LP;
}

}  // namespace marionette
