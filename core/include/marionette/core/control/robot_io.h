#pragma once
// RobotIo: the seam between Marionette's controllers and a robot (simulated or real).
//
// A robot exposes
//   - position-controlled joints (names fixed at construction; vectors below use that order):
//     measured q (rad|m), q̇ (rad/s|m/s), τ (N·m|N, from joint torque sensing); commanded
//     references q_ref, q̇_ref and an optional feed-forward torque;
//   - an optional planar mobile base: odometry pose (x, y, yaw) in the odometry frame and a
//     commanded twist (v_x, v_y, ω_z) in the base frame;
//   - an optional 1-DoF gripper: measured opening in [0, 1] (0 closed, 1 fully open) and
//     commanded opening with a maximum grasp effort.
// Implementations must never forward a non-finite value to the hardware: a command with any
// non-finite entry is dropped (the robot holds the previous references with zero velocity) and
// counted. They also clamp references into the joint limits.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace marionette {

struct RobotState {
  double time_s = 0.0;
  Eigen::VectorXd q, qdot, tau;                          // joints
  Eigen::Vector3d base_pose = Eigen::Vector3d::Zero();   // x, y (m), yaw (rad) in odometry frame
  Eigen::Vector3d base_twist = Eigen::Vector3d::Zero();  // v_x, v_y (m/s), ω_z (rad/s), base frame
  double gripper_opening = 0.0;                          // 0 closed .. 1 open
  double gripper_effort = 0.0;                           // N·m on the powered jaw
};

struct RobotCommand {
  Eigen::VectorXd q_ref, qdot_ref, tau_feedforward;      // joints
  Eigen::Vector3d base_twist = Eigen::Vector3d::Zero();  // v_x, v_y, ω_z in the base frame
  double gripper_opening = 1.0;                          // 0 closed .. 1 open
  double gripper_max_effort = 1.0;                       // fraction of the gripper's rated effort
};

struct RobotIoStatistics {
  long commands = 0;
  long rejected_non_finite = 0;  // commands dropped because an entry was NaN/Inf
  long clamped = 0;              // commands with a reference clamped into the limits
};

class RobotIo {
 public:
  virtual ~RobotIo() = default;
  // Names of the position-controlled joints, in vector order.
  virtual const std::vector<std::string>& joint_names() const = 0;
  virtual bool has_base() const = 0;
  virtual bool has_gripper() const = 0;
  // Fills `state` (vectors sized to joint_names().size()).
  virtual void Read(RobotState* state) = 0;
  virtual void Write(const RobotCommand& command) = 0;
  virtual const RobotIoStatistics& statistics() const = 0;

  // A command of the right size that holds the current state.
  RobotCommand HoldCommand(const RobotState& state) const {
    RobotCommand c;
    c.q_ref = state.q;
    c.qdot_ref = Eigen::VectorXd::Zero(state.q.size());
    c.tau_feedforward = Eigen::VectorXd::Zero(state.q.size());
    c.gripper_opening = state.gripper_opening;
    return c;
  }
};

}  // namespace marionette
