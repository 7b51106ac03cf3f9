#include "marionette/core/kinematics/forward_kinematics.h"

#include "marionette/core/kinematics/axis_rotation.h"

#include <cassert>
#include <cmath>

namespace marionette {

KinematicData::KinematicData(const KinematicModel& model)
    : X_RL(model.num_links()),
      joint_axis_R(model.num_joints(), Eigen::Vector3d::Zero()),
      joint_origin_R(model.num_joints(), Eigen::Vector3d::Zero()) {}

void ForwardKinematics(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                       KinematicData* data) {
  assert(q.size() == model.num_q());
  const std::vector<Joint>& joints = model.joints();
  data->X_RL[model.root_link()] = RigidTransform::Identity();
  for (int j : model.topological_joints()) {
    const Joint& joint = joints[j];
    const RigidTransform& X_RP = data->X_RL[joint.parent_link];
    // Joint frame in the root frame at q = 0 of this joint.
    const Eigen::Matrix3d R_RJ = joint.has_frame_rotation ? Eigen::Matrix3d(X_RP.rotation * joint.X_PJ.rotation) : X_RP.rotation;
    const Eigen::Vector3d p_RJ = X_RP.rotation * joint.X_PJ.translation + X_RP.translation;
    data->joint_origin_R[j] = p_RJ;
    RigidTransform& X_RC = data->X_RL[joint.child_link];
    switch (joint.type) {
      case JointType::kFixed:
        X_RC.rotation = R_RJ;
        X_RC.translation = p_RJ;
        break;
      case JointType::kRevolute:
      case JointType::kContinuous: {
        data->joint_axis_R[j] = R_RJ * joint.axis_J;
        if (joint.aligned_axis >= 0) {
          RotateAboutAlignedAxis(R_RJ, joint.aligned_axis, joint.axis_J[joint.aligned_axis] * q[joint.q_index],
                                 &X_RC.rotation);
        } else {
          X_RC.rotation = R_RJ * RotationAboutAxis(joint.axis_J, q[joint.q_index]);
        }
        X_RC.translation = p_RJ;
        break;
      }
      case JointType::kPrismatic: {
        const Eigen::Vector3d axis_R = R_RJ * joint.axis_J;
        data->joint_axis_R[j] = axis_R;
        X_RC.rotation = R_RJ;
        X_RC.translation = p_RJ + axis_R * q[joint.q_index];
        break;
      }
    }
    if (joint.has_child_offset) X_RC = X_RC * joint.X_JC;
  }
}

namespace {

template <bool kAngular, typename Matrix>
void FillJacobian(const KinematicModel& model, const KinematicData& data, int link,
                  const Eigen::Vector3d& p_LP, Matrix& J) {
  J.setZero();
  const Eigen::Vector3d p_RP = data.X_RL[link] * p_LP;
  const std::vector<Joint>& joints = model.joints();
  const std::vector<int>& movable = model.movable_joints();
  for (int qi : model.ChainQIndices(link)) {
    const int j = movable[qi];
    const Eigen::Vector3d& axis = data.joint_axis_R[j];
    if (joints[j].type == JointType::kPrismatic) {
      J.template block<3, 1>(0, qi) = axis;
    } else {
      J.template block<3, 1>(0, qi) = axis.cross(p_RP - data.joint_origin_R[j]);
      if constexpr (kAngular) J.template block<3, 1>(3, qi) = axis;
    }
  }
}

}  // namespace

void PointJacobian(const KinematicModel& model, const KinematicData& data, int link,
                   const Eigen::Vector3d& p_LP, Eigen::Ref<Eigen::MatrixXd> J) {
  assert(J.rows() == 6 && J.cols() == model.num_q());
  FillJacobian<true>(model, data, link, p_LP, J);
}

void PointLinearJacobian(const KinematicModel& model, const KinematicData& data, int link,
                         const Eigen::Vector3d& p_LP, Eigen::Ref<Eigen::MatrixXd> J) {
  assert(J.rows() == 3 && J.cols() == model.num_q());
  FillJacobian<false>(model, data, link, p_LP, J);
}

}  // namespace marionette
