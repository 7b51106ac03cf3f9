#include "marionette/mujoco/mujoco_robot_io.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marionette {

MujocoRobotIo::MujocoRobotIo(Simulation* sim, MujocoRobotIoParams params)
    : sim_(sim), params_(std::move(params)) {
  const mjModel* m = sim_->model();
  if (params_.gains.size() != params_.joints.size())
    throw std::invalid_argument("MujocoRobotIo: " + std::to_string(params_.gains.size()) + " gains for " +
                                std::to_string(params_.joints.size()) + " joints");
  for (const std::string& name : params_.joints) {
    const int j = sim_->JointId(name);
    const int a = sim_->ActuatorId(name);
    qpos_.push_back(m->jnt_qposadr[j]);
    dof_.push_back(m->jnt_dofadr[j]);
    actuator_.push_back(a);
    const bool limited = m->jnt_limited[j];
    lower_.push_back(limited ? m->jnt_range[2 * j] : -mjMAXVAL);
    upper_.push_back(limited ? m->jnt_range[2 * j + 1] : mjMAXVAL);
  }
  if (!params_.base_joints[0].empty()) {
    for (int i = 0; i < 3; ++i) {
      const int j = sim_->JointId(params_.base_joints[i]);
      base_qpos_[i] = m->jnt_qposadr[j];
      base_dof_[i] = m->jnt_dofadr[j];
      base_actuator_[i] = sim_->ActuatorId(params_.base_joints[i]);
    }
  }
  if (!params_.gripper_joint.empty()) {
    gripper_qpos_ = m->jnt_qposadr[sim_->JointId(params_.gripper_joint)];
    gripper_actuator_ = sim_->ActuatorId(params_.gripper_joint);
    gripper_force_limit_ = std::abs(m->actuator_forcerange[2 * gripper_actuator_ + 1]);
  }
  const JointTorqueSensorParams& sensor = params_.torque_sensor;
  if (!(sensor.noise_std_nm >= 0) || !(sensor.bias_max_nm >= 0) || !(sensor.resolution_nm >= 0) ||
      !std::isfinite(sensor.noise_std_nm + sensor.bias_max_nm + sensor.resolution_nm))
    throw std::invalid_argument("MujocoRobotIo: torque sensor noise, bias and resolution must be finite and >= 0");
  sensor_rng_.seed(sensor.seed);
  std::uniform_real_distribution<double> bias(-sensor.bias_max_nm, sensor.bias_max_nm);
  for (std::size_t i = 0; i < params_.joints.size(); ++i) sensor_bias_.push_back(bias(sensor_rng_));
  const int n = static_cast<int>(params_.joints.size());
  command_.q_ref.resize(n);
  for (int i = 0; i < n; ++i) command_.q_ref[i] = sim_->data()->qpos[qpos_[i]];
  command_.qdot_ref = Eigen::VectorXd::Zero(n);
  command_.tau_feedforward = Eigen::VectorXd::Zero(n);
  command_.gripper_opening = 1.0;
}

void MujocoRobotIo::Read(RobotState* state) {
  const mjModel* m = sim_->model();
  const mjData* d = sim_->data();
  const int n = static_cast<int>(qpos_.size());
  state->time_s = d->time;
  state->q.resize(n);
  state->qdot.resize(n);
  state->tau.resize(n);
  for (int i = 0; i < n; ++i) {
    state->q[i] = d->qpos[qpos_[i]];
    state->qdot[i] = d->qvel[dof_[i]];
    // Transmitted to the link: motor torque at the joint, less rotor inertia and joint losses.
    const int v = dof_[i];
    double tau = d->qfrc_actuator[v] + d->qfrc_passive[v] - m->dof_armature[v] * d->qacc[v];
    const JointTorqueSensorParams& sensor = params_.torque_sensor;
    tau += sensor_bias_[i] + sensor.noise_std_nm * sensor_noise_(sensor_rng_);
    if (sensor.resolution_nm > 0) tau = sensor.resolution_nm * std::round(tau / sensor.resolution_nm);
    state->tau[i] = tau;
  }
  if (has_base()) {
    const double yaw = d->qpos[base_qpos_[2]];
    state->base_pose = Eigen::Vector3d(d->qpos[base_qpos_[0]], d->qpos[base_qpos_[1]], yaw);
    const double vx = d->qvel[base_dof_[0]], vy = d->qvel[base_dof_[1]];
    state->base_twist = Eigen::Vector3d(std::cos(yaw) * vx + std::sin(yaw) * vy,
                                        -std::sin(yaw) * vx + std::cos(yaw) * vy, d->qvel[base_dof_[2]]);
  }
  if (has_gripper()) {
    const double range = params_.gripper_open - params_.gripper_closed;
    state->gripper_opening = std::clamp((d->qpos[gripper_qpos_] - params_.gripper_closed) / range, 0.0, 1.0);
    state->gripper_effort = d->actuator_force[gripper_actuator_];
  }
  (void)m;
}

void MujocoRobotIo::Write(const RobotCommand& command) {
  ++statistics_.commands;
  const int n = static_cast<int>(qpos_.size());
  const bool sizes_ok = command.q_ref.size() == n && command.qdot_ref.size() == n &&
                        (command.tau_feedforward.size() == n || command.tau_feedforward.size() == 0);
  const bool finite = sizes_ok && command.q_ref.allFinite() && command.qdot_ref.allFinite() &&
                      command.tau_feedforward.allFinite() && command.base_twist.allFinite() &&
                      std::isfinite(command.gripper_opening) && std::isfinite(command.gripper_max_effort);
  if (!finite) {
    // Drop it: hold the previous references with zero velocity, stop the base.
    ++statistics_.rejected_non_finite;
    command_.qdot_ref.setZero();
    command_.base_twist.setZero();
    last_command_time_ = sim_->data()->time;
    return;
  }
  bool clamped = false;
  for (int i = 0; i < n; ++i) {
    const double q = std::clamp(command.q_ref[i], lower_[i], upper_[i]);
    clamped |= q != command.q_ref[i];
    command_.q_ref[i] = q;
    command_.qdot_ref[i] = command.qdot_ref[i];
    command_.tau_feedforward[i] = command.tau_feedforward.size() ? command.tau_feedforward[i] : 0.0;
  }
  if (clamped) ++statistics_.clamped;
  command_.base_twist = command.base_twist;
  command_.gripper_opening = std::clamp(command.gripper_opening, 0.0, 1.0);
  command_.gripper_max_effort = std::clamp(command.gripper_max_effort, 0.0, 1.0);
  last_command_time_ = sim_->data()->time;
}

void MujocoRobotIo::ApplyControls() {
  const mjModel* m = sim_->model();
  mjData* d = sim_->data();
  const bool stale = last_command_time_ < 0 || d->time - last_command_time_ > params_.command_timeout_s;
  for (std::size_t i = 0; i < qpos_.size(); ++i) {
    const JointGains& g = params_.gains[i];
    const double qdot_ref = stale ? 0.0 : command_.qdot_ref[i];
    double tau = g.kp * (command_.q_ref[i] - d->qpos[qpos_[i]]) + g.kd * (qdot_ref - d->qvel[dof_[i]]) +
                 command_.tau_feedforward[i];
    if (params_.gravity_compensation) tau += d->qfrc_bias[dof_[i]];
    const int a = actuator_[i];
    const double gear = m->actuator_gear[6 * a] != 0 ? m->actuator_gear[6 * a] : 1.0;
    double ctrl = tau / gear;
    if (m->actuator_ctrllimited[a]) ctrl = std::clamp(ctrl, m->actuator_ctrlrange[2 * a], m->actuator_ctrlrange[2 * a + 1]);
    d->ctrl[a] = ctrl;
  }
  if (has_base()) {
    const Eigen::Vector3d twist = stale ? Eigen::Vector3d::Zero() : command_.base_twist;
    const double yaw = d->qpos[base_qpos_[2]];
    const double vx = std::cos(yaw) * twist.x() - std::sin(yaw) * twist.y();
    const double vy = std::sin(yaw) * twist.x() + std::cos(yaw) * twist.y();
    const double v[3] = {vx, vy, twist.z()};
    for (int i = 0; i < 3; ++i) d->ctrl[base_actuator_[i]] = v[i];
  }
  if (has_gripper()) {
    const int a = gripper_actuator_;
    d->ctrl[a] = params_.gripper_closed + command_.gripper_opening * (params_.gripper_open - params_.gripper_closed);
    sim_->model()->actuator_forcerange[2 * a] = -gripper_force_limit_ * command_.gripper_max_effort;
    sim_->model()->actuator_forcerange[2 * a + 1] = gripper_force_limit_ * command_.gripper_max_effort;
  }
}

void MujocoRobotIo::SetJointPositions(const Eigen::Ref<const Eigen::VectorXd>& q) {
  mjData* d = sim_->data();
  for (std::size_t i = 0; i < qpos_.size(); ++i) {
    d->qpos[qpos_[i]] = q[static_cast<Eigen::Index>(i)];
    d->qvel[dof_[i]] = 0.0;
    command_.q_ref[static_cast<Eigen::Index>(i)] = q[static_cast<Eigen::Index>(i)];
  }
  command_.qdot_ref.setZero();
  sim_->Forward();
}

}  // namespace marionette
