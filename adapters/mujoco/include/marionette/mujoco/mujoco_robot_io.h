#pragma once
// MujocoRobotIo: RobotIo for a robot simulated in MuJoCo.
//
// It plays the robot's own low-level controllers: each position-controlled joint gets a joint
// impedance law  τ = K_p (q_ref − q) + K_d (q̇_ref − q̇) + τ_ff + g(q)  (g: MuJoCo's bias force,
// i.e. gravity/Coriolis compensation, as the real robot's model-based controller would do),
// sent to the joint's torque (motor) actuator and clamped to its ctrlrange (the effort limit).
// The measured τ is what a joint torque sensor between the gearbox and the link reads: the torque
// the joint transmits to the link, i.e. the motor torque less what the rotor's inertia
// (armature · q̈) and the joint's friction and damping take, with the sensor's bias, noise and
// quantisation (JointTorqueSensorParams). M(q) q̈ + C q̇ + g = τ + τ_ext then holds with the link
// masses only, which is what a momentum observer needs. The reading is that of the last physics
// step (one sample behind q, q̇, as a real bus delivers it).
// The base is driven by velocity actuators on the planar joints (base twist rotated into the
// world frame); the gripper by a position actuator whose force range scales with the
// commanded maximum effort.
//
// Safety: non-finite commands are dropped and counted; references are clamped into the joint
// limits; when no command arrives for `command_timeout_s` the joints hold their last reference
// with zero velocity and the base stops.
//
// Call ApplyControls() before every physics step.

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "marionette/core/control/robot_io.h"
#include "marionette/mujoco/simulation.h"

namespace marionette {

struct JointGains {
  double kp = 500.0;  // N·m/rad or N/m
  double kd = 30.0;   // N·m·s/rad or N·s/m
};

// A strain-gauge joint torque sensor. Defaults: those of the CENTAURO arm's torque sensors
// (range ±150 N·m class, 16-bit): 0.05 N·m RMS white noise, a constant bias drawn per joint
// uniformly in ±0.2 N·m (what remains after the factory offset calibration drifts), quantised
// to 0.005 N·m.
struct JointTorqueSensorParams {
  double noise_std_nm = 0.05;
  double bias_max_nm = 0.2;
  double resolution_nm = 0.005;  // 0: not quantised
  std::uint64_t seed = 1;        // draws the biases and the noise
};

struct MujocoRobotIoParams {
  std::vector<std::string> joints;       // position-controlled joints (motor actuators share the name)
  std::vector<JointGains> gains;         // per joint (same size as joints)
  bool gravity_compensation = true;
  std::array<std::string, 3> base_joints{};  // x, y, yaw joints with velocity actuators; empty = no base
  std::string gripper_joint;            // empty = no gripper; actuator has the same name
  double gripper_closed = 0.0;          // joint value when closed (rad)
  double gripper_open = 1.0;            // joint value when fully open (rad)
  double command_timeout_s = 0.05;
  JointTorqueSensorParams torque_sensor;
};

class MujocoRobotIo final : public RobotIo {
 public:
  // Throws std::invalid_argument naming the first missing joint/actuator.
  MujocoRobotIo(Simulation* sim, MujocoRobotIoParams params);

  const std::vector<std::string>& joint_names() const override { return params_.joints; }
  bool has_base() const override { return base_qpos_[0] >= 0; }
  bool has_gripper() const override { return gripper_actuator_ >= 0; }
  void Read(RobotState* state) override;
  void Write(const RobotCommand& command) override;
  const RobotIoStatistics& statistics() const override { return statistics_; }

  // Computes actuator controls for the next physics step from the latest command.
  void ApplyControls();

  // Sets joint positions directly (scenario set-up only, e.g. the initial pose) and makes the
  // current references hold it.
  void SetJointPositions(const Eigen::Ref<const Eigen::VectorXd>& q);

 private:
  Simulation* sim_;
  MujocoRobotIoParams params_;
  std::vector<int> qpos_, dof_, actuator_;
  std::vector<double> lower_, upper_;
  std::array<int, 3> base_qpos_{-1, -1, -1}, base_dof_{-1, -1, -1}, base_actuator_{-1, -1, -1};
  int gripper_qpos_ = -1, gripper_actuator_ = -1;
  double gripper_force_limit_ = 0.0;
  RobotCommand command_;
  double last_command_time_ = -1.0;
  RobotIoStatistics statistics_;
  std::vector<double> sensor_bias_;
  std::mt19937_64 sensor_rng_;
  std::normal_distribution<double> sensor_noise_{0.0, 1.0};
};

}  // namespace marionette
