#include "marionette/core/control/whole_body_controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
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
  if (!(params_.base_hold_gain >= 0) || !std::isfinite(params_.base_hold_gain) || !(params_.max_base_lead >= 0) ||
      !std::isfinite(params_.max_base_lead))
    throw std::invalid_argument("WholeBodyController: base_hold_gain and max_base_lead must be finite and >= 0");
  params_.bounds.dt = params_.dt;
  q_ = model.NeutralConfiguration();
  q_ref_ = q_;
  qdot_ = Eigen::VectorXd::Zero(n);
  qdot_previous_ = qdot_;
  lower_.resize(n);
  upper_.resize(n);
  prescribed_qdot_ = Eigen::VectorXd::Zero(n);
  q_measured_ = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  qdot_measured_ = q_measured_;
  prescribed_.assign(n, 0);
  brake_time_ = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  J_a_.resize(3, n);
  J_b_.resize(3, n);
  distance_row_.resize(n);
  q_min_ = model.LowerLimits();
  q_max_ = model.UpperLimits();
}

void WholeBodyController::Reset(const RobotState& state) {
  for (std::size_t i = 0; i < params_.io_joint_q.size(); ++i)
    q_ref_[params_.io_joint_q[i]] = state.q[static_cast<Eigen::Index>(i)];
  qdot_.setZero();
  qdot_previous_.setZero();
  Update(state);
  base_ref_ = base_measured_;
  base_correction_.setZero();
}

void WholeBodyController::Update(const RobotState& state) {
  // Measured joints, for the anti-windup bound in Solve().
  for (std::size_t i = 0; i < params_.io_joint_q.size() && static_cast<Eigen::Index>(i) < state.q.size(); ++i) {
    q_measured_[params_.io_joint_q[i]] = state.q[static_cast<Eigen::Index>(i)];
    qdot_measured_[params_.io_joint_q[i]] =
        static_cast<Eigen::Index>(i) < state.qdot.size() ? state.qdot[static_cast<Eigen::Index>(i)]
                                                         : std::numeric_limits<double>::quiet_NaN();
  }
  q_ = q_ref_;
  if (params_.base_q[0] >= 0) {
    for (int k = 0; k < 3; ++k) q_[params_.base_q[k]] = state.base_pose[k];
    q_ref_[params_.base_q[0]] = state.base_pose[0];
    q_ref_[params_.base_q[1]] = state.base_pose[1];
    q_ref_[params_.base_q[2]] = state.base_pose[2];
    if (state.base_pose.allFinite()) base_measured_ = state.base_pose;
  }
  base_yaw_ = params_.base_q[2] >= 0 ? state.base_pose[2] : 0.0;
  ForwardKinematics(model_, q_, &data_);
  ik_.ClearTasks();
  std::fill(prescribed_.begin(), prescribed_.end(), 0);
  brake_time_.setConstant(std::numeric_limits<double>::quiet_NaN());
}

void WholeBodyController::Brake(int q_index, double time_to_rest) {
  if (q_index < 0 || q_index >= model_.num_q()) return;
  brake_time_[q_index] = std::isfinite(time_to_rest) ? std::max(time_to_rest, params_.dt) : params_.dt;
}

void WholeBodyController::HoldMeasured(int q_index) {
  HoldBaseAxisMeasured(q_index);
  if (q_index < 0 || q_index >= model_.num_q() || !std::isfinite(q_measured_[q_index])) return;
  q_ref_[q_index] = q_measured_[q_index];
  q_[q_index] = q_measured_[q_index];
}

void WholeBodyController::HoldBaseAxisMeasured(int q_index) {
  for (int k = 0; k < 3; ++k)
    if (params_.base_q[k] >= 0 && params_.base_q[k] == q_index) base_ref_[k] = base_measured_[k];
}

bool WholeBodyController::AddDistanceConstraint(int link_a, const Eigen::Vector3d& p_a, int link_b,
                                                const Eigen::Vector3d& p_b, const Eigen::Vector3d& n_ab, double distance,
                                                double safe_distance, double gain) {
  if (link_a < 0 || link_a >= model_.num_links() || link_b >= model_.num_links() || !n_ab.allFinite() ||
      !std::isfinite(distance))
    return false;
  // d(distance)/dt = n · (v_b − v_a); the row asks −n · (J_b − J_a) q̇ <= gain (d − d_safe).
  PointLinearJacobian(model_, data_, link_a, data_.X_RL[link_a].Inverse() * p_a, J_a_);
  if (link_b >= 0) {
    PointLinearJacobian(model_, data_, link_b, data_.X_RL[link_b].Inverse() * p_b, J_b_);
  } else {
    J_b_.setZero();
  }
  distance_row_.noalias() = n_ab.transpose() * J_a_;
  distance_row_.noalias() -= n_ab.transpose() * J_b_;
  // Approach speed bound: exponential near the safe distance, and never faster than what can
  // still be braked at max_approach_deceleration (like the joint-limit braking distance).
  const double gap = distance - safe_distance;
  double bound = gain * gap;
  if (gap > 0) bound = std::min(bound, std::sqrt(2.0 * params_.max_approach_deceleration * gap));
  // Inside the safe distance the pair is pushed apart gently: a single bad distance (deep
  // penetration reports happen between thin boxes) must not make the robot jump.
  bound = std::max(bound, -params_.max_separation_speed);
  return ik_.AddRowTask(/*priority=*/-1, distance_row_, bound, /*upper_bound_only=*/true);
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
  // Anti-windup: a reference may not run further than max_reference_lead ahead of its joint
  // (held back by a contact, say); it may always come back towards it.
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(q_measured_[i])) continue;
    const double lead = params_.max_reference_lead;
    const double up = (q_measured_[i] + lead - q_[i]) / params_.dt;
    const double down = (q_measured_[i] - lead - q_[i]) / params_.dt;
    upper_[i] = std::max(std::min(upper_[i], up), std::min(0.0, upper_[i]));
    lower_[i] = std::min(std::max(lower_[i], down), std::max(0.0, lower_[i]));
    if (lower_[i] > upper_[i]) lower_[i] = upper_[i] = 0.5 * (lower_[i] + upper_[i]);
  }
  // Stops: the velocity ramps down linearly to reach rest in the time left; at rest the joint is
  // held where it settles.
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(brake_time_[i])) continue;
    const double v = qdot_previous_[i];
    const double step = std::max(std::abs(v) * params_.dt / brake_time_[i], params_.acceleration_limit[i] * params_.dt);
    const double v_next = std::abs(v) <= step ? 0.0 : v - std::copysign(step, v);
    // At rest as commanded: the reference follows the joint while it still moves (no spring
    // pulling it back from where its tracking lag carried it), then holds it there, stiffly.
    if (v_next == 0.0 && !(std::abs(qdot_measured_[i]) <= params_.stop_settle_speed)) HoldMeasured(i);
    lower_[i] = upper_[i] = v_next;
  }
  for (int i = 0; i < n; ++i) {
    if (std::isfinite(brake_time_[i])) continue;
    if (prescribed_[i]) {
      // Joint-velocity task at priority 0 (safety constraints are at -1).
      distance_row_.setZero();
      distance_row_[i] = 1.0;
      if (!ik_.AddRowTask(0, distance_row_, std::clamp(prescribed_qdot_[i], lower_[i], upper_[i]), false))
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
    // Base position hold: the reference moves with the IK's base velocity, the odometry error
    // (bounded by max_base_lead, yaw wrapped) is corrected on top.
    // Only an axis the IK keeps still is held: a moving axis follows its odometry, so the hold
    // never pushes a base that an obstacle (or a distance constraint) stops harder than the IK
    // asks. The correction is rate-limited by the axis' acceleration limit.
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
      const int qi = params_.base_q[k];
      double correction = 0.0;
      if (std::abs(qdot_[qi]) > 1e-9) {
        base_ref_[k] = base_measured_[k] + qdot_[qi] * params_.dt;
      } else {
        double error = base_ref_[k] - base_measured_[k];
        if (k == 2) error = std::remainder(error, 2.0 * M_PI);
        error = std::clamp(error, -params_.max_base_lead, params_.max_base_lead);
        base_ref_[k] = base_measured_[k] + error;
        correction = params_.base_hold_gain * error;
      }
      const double step = params_.acceleration_limit[qi] * params_.dt;
      correction = std::clamp(correction, base_correction_[k] - step, base_correction_[k] + step);
      base_correction_[k] = correction;
      v[k] = std::clamp(qdot_[qi] + correction, -params_.velocity_limit[qi], params_.velocity_limit[qi]);
    }
    const double c = std::cos(base_yaw_), s = std::sin(base_yaw_);
    command->base_twist = Eigen::Vector3d(c * v.x() + s * v.y(), -s * v.x() + c * v.y(), v.z());
  } else {
    command->base_twist.setZero();
  }
  return result;
}

}  // namespace marionette
