#pragma once
// What a laser-guided action module asks the robot for (thesis §7.4): one capability, how to
// follow its goal, and when the goal counts as reached. Pure description: validated once when
// a request is made (Validate), never during the control cycle.
//
// Semantics (as the authors' action modules):
//   - command_mode Track: the goal frame is re-read every control cycle (follow the laser spot);
//     Reach: the goal is read once when the request starts (a relative move, e.g. "arm forward
//     by 10 cm" with goal_frame = the end-effector itself).
//   - linear_mode / angular_mode: Set pursues the goal's position / orientation, Keep holds the
//     current one, None leaves it free. Both None is meaningless and rejected.
//   - the goal is the goal frame's position plus final_goal_distance (an offset expressed in the
//     robot base frame, metres), with orientation final_ref_orientation (in the base frame);
//   - the request succeeds when the position error is below linear_error_norm (m) and the
//     orientation error below angular_error_norm (rad) on the axes that are Set.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

namespace marionette::locomanip {

enum class Capability : std::uint8_t {
  kLeftArm = 0,
  kRightArm,
  kBasePlanar,
  kBaseYaw,
  kSquat,
  kGaze,
  kLeftGripper,
  kRightGripper,
};
inline constexpr int kNumCapabilities = 8;
const char* ToString(Capability c);

enum class CommandMode : std::uint8_t { kTrack = 0, kReach };
enum class AxisMode : std::uint8_t { kSet = 0, kKeep, kNone };
const char* ToString(CommandMode m);
const char* ToString(AxisMode m);
// "Track" / "Reach", "Set" / "Keep" / "None" (case as written in the thesis and the XML).
std::optional<CommandMode> ParseCommandMode(std::string_view text);
std::optional<AxisMode> ParseAxisMode(std::string_view text);
// An orientation written as Euler angles "roll;pitch;yaw" (rad, extrinsic x-y-z, i.e.
// R = Rz(yaw) Ry(pitch) Rx(roll)) or as a quaternion "w;x;y;z" (normalised here). Separators
// ';' or ','. nullopt for anything else (wrong count, non-finite, zero quaternion).
std::optional<Eigen::Quaterniond> ParseOrientation(std::string_view text);
// "x;y;z" metres.
std::optional<Eigen::Vector3d> ParseVector3(std::string_view text);
// "a;b;..." (or ','): finite numbers, at least one; nullopt for an empty item or anything else.
std::optional<std::vector<double>> ParseNumberList(std::string_view text);

struct ActionRequest {
  Capability capability = Capability::kLeftArm;
  CommandMode command_mode = CommandMode::kTrack;
  AxisMode linear_mode = AxisMode::kSet;
  AxisMode angular_mode = AxisMode::kNone;
  std::string goal_frame = "laser_spot";
  Eigen::Vector3d final_goal_distance = Eigen::Vector3d::Zero();
  Eigen::Quaterniond final_ref_orientation = Eigen::Quaterniond::Identity();
  double linear_error_norm = 0.02;   // m
  double angular_error_norm = 0.05;  // rad
};

// Empty when the request is well formed, else what is wrong (naming the field).
std::string Validate(const ActionRequest& request);

}  // namespace marionette::locomanip
