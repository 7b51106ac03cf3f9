#pragma once
// TpoConfig: the TelePhysicalOperation set-up of one robot, read from YAML (see
// data/robots/centauro_like/tpo.yaml): TPO Suit parameters, control points (by link or MJCF
// site and joint names), joint admittance M, K, D and equilibrium, initial control points.
// Names are resolved against the robot model by the caller (missions::ResolveTpoConfig).
// LoadTpoConfig throws std::invalid_argument "FILE:LINE: field: problem (expected ...)".

#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace marionette {

struct TpoControlPointConfig {
  std::string name;
  bool cartesian = false;
  std::string site;                       // attach at an MJCF site, or
  std::string link;                       // at `point` on a link
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  std::vector<std::string> joints;        // joints this control point may move
  Eigen::Vector3d linear_gain = Eigen::Vector3d::Zero();  // Cartesian: m/(N·s), base frame
  double yaw_gain = 0.0;                  // Cartesian: rad/(N·s) per N of lateral force
  Eigen::Matrix<double, 6, 1> task_rows = Eigen::Matrix<double, 6, 1>::Zero();
  std::string twin;
  int line = 0;                           // for messages
};

struct TpoAdmittanceConfig {
  double mass = 0.06, stiffness = 0.0, damping = 0.6;
};

// Manipulability-aware arm/base sharing (VTR, thesis §6.2; core/autonomy/vtr_force_shaper.h).
struct TpoVtrConfig {
  bool present = false;                   // the file has a vtr section
  bool enabled = false;                   // on from the start (a mission or the user switches it)
  std::vector<std::string> control_points;  // shaped control points (end-effectors)
  Eigen::Vector3d d = Eigen::Vector3d::Constant(0.2);       // thresholds per base axis x, y, z
  Eigen::Vector3d delta = Eigen::Vector3d::Constant(0.04);
  bool normalised = false;                // thresholds on β / β_max (then d ± Δ within [0, 1])
  Eigen::Vector3d base_gain = Eigen::Vector3d(0.8, 0.8, 0.3);  // K_ν for postural control points
  std::string planar_control_point;       // takes (ν_x, ν_y): the locomotion control point
  std::string height_control_point;       // takes ν_z: the squat control point
  int line = 0;
};

struct TpoConfig {
  std::filesystem::path source;
  double k_cam = 1.8;
  double dead_zone_m = 0.02;
  double filter_time_constant_s = 0.05;
  double stale_timeout_s = 0.1;
  Eigen::Vector3d operator_to_robot_rpy = Eigen::Vector3d::Zero();
  double stop_time_s = 0.2;
  std::string base_link;
  std::array<std::string, 2> initial_control_point;  // left, right
  TpoAdmittanceConfig admittance_default;
  std::map<std::string, TpoAdmittanceConfig> admittance_joints;
  std::string equilibrium_posture;                   // robot.yaml posture name ("" = start pose)
  std::vector<TpoControlPointConfig> control_points;
  TpoVtrConfig vtr;
};

TpoConfig LoadTpoConfig(const std::filesystem::path& path);

}  // namespace marionette
