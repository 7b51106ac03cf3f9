#include "marionette/core/control/whole_body_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marionette {

WholeBodyController::WholeBodyController(const KinematicModel& model, WholeBodyParams params)
    : model_(model), params_(std::move(params)), ik_(model, params_.ik, params_.max_tasks), data_(model) {
  const int n = model.num_q();
  if (params_.velocity_limit.size() != n || params_.acceleration_limit.size() != n ||
      static_cast<int>(params_.driven.size()) != n)
    throw std::invalid_argument("WholeBodyController: velocity/acceleration limits and driven mask need " +
                                std::to_string(n) + " entries (one per model joint)");
  for (int i = 0; i < n; ++i) {
    const std::string& name = model.joint(model.movable_joints()[i]).name;
    if (!std::isfinite(params_.velocity_limit[i]) || params_.velocity_limit[i] <= 0)
      throw std::invalid_argument("joint '" + name + "': velocity limit must be finite and > 0");
    if (!(params_.acceleration_limit[i] > 0))
      throw std::invalid_argument("joint '" + name + "': acceleration limit must be > 0");
  }
  for (int qi : params_.io_joint_q)
    if (qi < 0 || qi >= n) throw std::invalid_argument("WholeBodyController: RobotIo joint maps to no model joint");
  for (int qi : params_.base_q)
    if (qi >= n) throw std::invalid_argument("WholeBodyController: base joint index out of range");
  if (!(params_.dt > 0)) throw std::invalid_argument("WholeBodyController: dt must be > 0");
  params_.bounds.dt = params_.dt;
  q_ = model.NeutralConfiguration();
  q_ref_ = q_;
  qdot_ = Eigen::VectorXd::Zero(n);
  qdot_previous_ = qdot_;
  lower_.resize(n);
  upper_.resize(n);
  prescribed_qdot_ = Eigen::VectorXd::Zero(n);
  prescribed_.assign(n, 0);
  q_min_ = model.LowerLimits();
  q_max_ = model.UpperLimits();
}

void WholeBodyController::Reset(const RobotState& state) {
  for (std::size_t i = 0; i < params_.io_joint_q.size(); ++i)
    q_ref_[params_.io_joint_q[i]] = state.q[static_cast<Eigen::Index>(i)];
  qdot_.setZero();
  qdot_previous_.setZero();
  Update(state);
}

void WholeBodyController::Update(const RobotState& state) {
  q_ = q_ref_;
  if (params_.base_q[0] >= 0) {
    for (int k = 0; k < 3; ++k) q_[params_.base_q[k]] = state.base_pose[k];
    q_ref_[params_.base_q[0]] = state.base_pose[0];
    q_ref_[params_.base_q[1]] = state.base_pose[1];
    q_ref_[params_.base_q[2]] = state.base_pose[2];
  }
  base_yaw_ = params_.base_q[2] >= 0 ? state.base_pose[2] : 0.0;
  ForwardKinematics(model_, q_, &data_);
  ik_.ClearTasks();
  std::fill(prescribed_.begin(), prescribed_.end(), 0);
}

void WholeBodyController::PrescribeJointVelocity(int q_index, double qdot) {
  if (q_index < 0 || q_index >= model_.num_q()) return;
  prescribed_[q_index] = 1;
  prescribed_qdot_[q_index] = std::isfinite(qdot) ? qdot : 0.0;
}

IkResult WholeBodyController::Solve(RobotCommand* command) {
  const int n = model_.num_q();
  ComputeJointVelocityBounds(params_.bounds, q_min_, q_max_, params_.velocity_limit, params_.acceleration_limit,
                             q_, qdot_previous_, lower_, upper_);
  for (int i = 0; i < n; ++i) {
    if (prescribed_[i]) {
      lower_[i] = upper_[i] = std::clamp(prescribed_qdot_[i], lower_[i], upper_[i]);
    } else if (!params_.driven[i]) {
      lower_[i] = upper_[i] = 0.0;
    }
  }
  const IkResult result = ik_.Solve(data_, lower_, upper_, qdot_);
  qdot_previous_ = qdot_;
  q_ref_ += qdot_ * params_.dt;
  // Joint references for the robot.
  for (std::size_t i = 0; i < params_.io_joint_q.size(); ++i) {
    const int qi = params_.io_joint_q[i];
    command->q_ref[static_cast<Eigen::Index>(i)] = q_ref_[qi];
    command->qdot_ref[static_cast<Eigen::Index>(i)] = qdot_[qi];
  }
  // Base: world-frame joint velocities to a twist in the base frame.
  if (params_.base_q[0] >= 0) {
    const double vx = qdot_[params_.base_q[0]], vy = qdot_[params_.base_q[1]];
    const double c = std::cos(base_yaw_), s = std::sin(base_yaw_);
    command->base_twist = Eigen::Vector3d(c * vx + s * vy, -s * vx + c * vy, qdot_[params_.base_q[2]]);
  } else {
    command->base_twist.setZero();
  }
  return result;
}

}  // namespace marionette
