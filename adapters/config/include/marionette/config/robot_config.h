#pragma once
// RobotConfig: what a controller needs to know about a robot beyond its kinematic description —
// which joints are position-controlled and their velocity/acceleration limits and joint
// impedance gains, the planar base and gripper joints, and IK tuning. Read from YAML and
// validated once at load; see data/robots/*/robot.yaml for the format.
//
// LoadRobotConfig throws std::invalid_argument "FILE:LINE: field: problem (expected ...)".

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace marionette {

struct JointConfig {
  std::string name;
  double velocity = 0.0;      // rad/s or m/s, > 0
  double acceleration = 0.0;  // rad/s² or m/s², > 0
  double kp = 0.0;            // joint impedance stiffness (simulation / robot low level)
  double kd = 0.0;            // joint impedance damping
  bool ik = true;             // may the whole-body IK move it
};

struct EndEffectorConfig {
  std::string site;  // MJCF site (or link) that marks the tool point
};

struct RobotConfig {
  std::filesystem::path source;
  std::string name;
  std::string root_body;                          // robot subtree root in MJCF worlds
  std::array<std::string, 3> base_joints{};       // planar base x, y, yaw ("" if none)
  Eigen::Vector3d base_velocity = Eigen::Vector3d::Zero();      // m/s, m/s, rad/s
  Eigen::Vector3d base_acceleration = Eigen::Vector3d::Zero();  // m/s², m/s², rad/s²
  std::string gripper_joint;
  double gripper_closed = 0.0, gripper_open = 1.0;  // joint values
  std::vector<JointConfig> joints;                 // position-controlled joints, RobotIo order
  std::map<std::string, Eigen::VectorXd> postures; // named joint configurations (joints order)
  std::map<std::string, EndEffectorConfig> end_effectors;
  double ik_damping = 0.05;
  double ik_singular_threshold = 0.08;
  double position_margin = 0.01;                   // kept from each joint limit, rad or m
  double self_collision_safe_distance = 0.02;     // m kept between robot links
  double self_collision_activation = 0.05;        // m: closer pairs get a constraint
  double self_collision_gain = 5.0;               // 1/s
  bool avoid_static_obstacles = false;            // also keep links away from world-welded bodies
  // Joint torque sensors (N·m): white noise RMS, per-joint constant bias bound, quantisation
  // (robot.yaml `torque_sensors:`; defaults: the CENTAURO arm's, see JointTorqueSensorParams).
  double torque_sensor_noise_std = 0.05;
  double torque_sensor_bias_max = 0.2;
  double torque_sensor_resolution = 0.005;
  double velocity_fraction = 0.95;                 // IK plans within this fraction of the
                                                   // velocity limits (tracking headroom)

  const JointConfig* FindJoint(const std::string& name) const;
  // Index in `joints` (RobotIo order); throws naming the joint and the file if absent.
  int JointIndex(const std::string& name) const;
  // Throws naming the posture and the file.
  const Eigen::VectorXd& Posture(const std::string& name) const;
};

RobotConfig LoadRobotConfig(const std::filesystem::path& path);

}  // namespace marionette
