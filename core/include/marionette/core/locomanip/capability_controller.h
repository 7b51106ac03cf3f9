#pragma once
// The Controller of the laser-guided interface (thesis §7.4): runs the requests of the action
// modules, one per capability, and turns each into this cycle's velocity reference — a PID per
// Cartesian task for arms, base and squat, joint space for gaze and grippers. The caller feeds
// the references to the whole-body IK (arm twists, base twist, pelvis height rate) and to the
// joint servos (head pitch, grippers).
//
// Frames: W world/odometry, B the robot base (planar: x forward, z up), C the head camera
// (optical: z forward, y down). Goal frames come from a FrameSource (the laser spot, robot
// links, fixed frames), looked up by name once at Submit and by id every cycle.
//
// Per capability, the goal of a request is the goal frame's position plus final_goal_distance
// (an offset in the base frame's axes) with orientation final_ref_orientation (base frame):
//   - LeftArm/RightArm: the end-effector pursues the goal position (linear Set), holds where it
//     was when the request started (Keep, in B) or is free (None); the same for orientation.
//   - BasePlanar: the base origin pursues the goal's (x, y) in B; angular Set turns the base to
//     final_ref_orientation's yaw relative to the goal direction, Keep holds the heading.
//   - BaseYaw: turns until the goal lies at final_ref_orientation's yaw in B (the thesis' yaw
//     offset), angular mode must be Set.
//   - Squat: the pelvis height moves so that the squat frame (RobotSnapshot::squat_height_B) is at
//     the goal height (+ offset z).
//   - Gaze: head pitch keeps the goal at the image's vertical centre; the request succeeds as
//     soon as tracking has started and the capability keeps tracking until aborted.
//   - LeftGripper/RightGripper: linear Set on goal "close" / "open" (goal_frame names the
//     action); succeeds when the opening is reached or the fingers stall on an object.
// Track re-reads the goal every cycle; Reach reads it once (fixed in W) when the request starts.
// A request succeeds when its errors are within linear_error_norm / angular_error_norm; then the
// capability holds (zero velocity). While the goal frame is unavailable (spot lost) the
// capability holds and the request stays RUNNING, resuming when the goal returns (or fails
// after goal_lost_timeout_s if that is > 0).
// Conflicts: one request per capability; BasePlanar and BaseYaw exclude each other. A new
// request preempts the running one it conflicts with (that one ends ABORTED, "preempted").
// Abort() stops the capability in the same cycle.
// Real-time: Update, Command, Abort and Status do not allocate or throw; Submit may allocate
// (a request's name lookup) and reports errors through its return value.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include <Eigen/Geometry>

#include "marionette/core/locomanip/action_request.h"

namespace marionette::locomanip {

// Goal frames by name. Implemented by the mission/robot side (laser spot estimate, forward
// kinematics, fixed frames).
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Frame id for a name, or -1 when unknown.
  virtual int Find(std::string_view name) const = 0;
  // Pose of frame `id` in W; false when not available this cycle (e.g. the spot is lost).
  virtual bool PoseInWorld(int id, Eigen::Isometry3d* X_WF) const = 0;
};

struct PidGains {
  double kp = 1.0;
  double ki = 0.0;
  double kd = 0.0;
  double max_integral = 0.1;  // |∫e| bound per axis (anti-windup)
  double max_output = 0.3;    // |u| bound per axis (m/s or rad/s)
};

struct CapabilityControllerParams {
  double dt = 0.01;  // control period, s
  PidGains arm_linear{2.0, 0.2, 0.0, 0.05, 0.25};
  PidGains arm_angular{2.0, 0.0, 0.0, 0.1, 0.6};
  PidGains base_linear{1.0, 0.0, 0.0, 0.1, 0.3};
  PidGains base_yaw{1.5, 0.0, 0.0, 0.1, 0.5};
  PidGains squat{1.5, 0.0, 0.0, 0.05, 0.1};
  PidGains gaze{3.0, 0.0, 0.0, 0.1, 1.0};
  double gripper_rate = 1.0;          // opening fraction per second
  double goal_lost_timeout_s = 0.0;   // 0 = hold forever while the goal is unavailable
};

// The robot this cycle, as the caller measures it.
struct RobotSnapshot {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();     // base in the world (odometry)
  std::array<Eigen::Isometry3d, 2> X_BE{Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};  // left, right EE
  double squat_height_B = 0.0;                               // height of the squat frame in B, m
  Eigen::Isometry3d X_BC = Eigen::Isometry3d::Identity();    // head camera in B
  std::array<double, 2> gripper_opening{1.0, 1.0};           // 0 closed .. 1 open
  std::array<bool, 2> gripper_stalled{false, false};         // fingers stopped by an object
};

enum class RequestStatus : std::uint8_t { kIdle = 0, kRunning, kSucceeded, kFailed, kAborted };
const char* ToString(RequestStatus s);

// This cycle's reference for one capability.
struct CapabilityCommand {
  bool active = false;  // the capability is commanded (else its joints are held)
  // Arms: EE twist in B (linear, angular). BasePlanar/BaseYaw: (vx, vy, 0, 0, 0, wz) in B.
  Eigen::Matrix<double, 6, 1> twist_B = Eigen::Matrix<double, 6, 1>::Zero();
  // Which rows of twist_B are references to track (Set or Keep); the others are free (None).
  std::array<bool, 6> constrained{false, false, false, false, false, false};
  double rate = 0.0;  // Squat: pelvis height rate (m/s); Gaze: head pitch rate (rad/s, + = up);
                      // grippers: opening rate (1/s, + = opening)
};

class CapabilityController {
 public:
  // Throws std::invalid_argument for a non-positive dt, negative gains or a null frame source.
  CapabilityController(const CapabilityControllerParams& params, const FrameSource* frames);

  // Starts a request. Returns its id (> 0), or 0 with `error` set (invalid request, unknown
  // goal frame, angular mode not Set for BaseYaw, gripper goal neither "open" nor "close").
  int Submit(const ActionRequest& request, std::string* error = nullptr);
  // Stops the request's capability now (its command is zeroed); the request ends ABORTED.
  // Unknown or finished ids: nothing happens.
  void Abort(int id);
  RequestStatus Status(int id) const;
  // Why a request FAILED or was ABORTED ("" otherwise). Valid until the next Submit.
  std::string_view Reason(int id) const;

  // One control cycle: errors, PIDs, statuses, commands.
  void Update(const RobotSnapshot& robot);
  const CapabilityCommand& Command(Capability c) const { return commands_[static_cast<int>(c)]; }
  // Position / orientation error norms of the capability's last cycle (for plots and tests).
  double LinearError(Capability c) const { return slots_[static_cast<int>(c)].linear_error; }
  double AngularError(Capability c) const { return slots_[static_cast<int>(c)].angular_error; }
  const CapabilityControllerParams& params() const { return params_; }
  // Where a goal frame is in the base frame, with the base pose of the last Update (for the
  // trees' conditions). False for an unknown or unavailable frame. May look the name up.
  bool GoalInBase(std::string_view frame, Eigen::Vector3d* p_B) const;
  // The squat frame's height in B of the last Update (RobotSnapshot::squat_height_B).
  double squat_height() const { return last_squat_height_; }

 private:
  struct Slot {
    int id = 0;  // 0 = free
    ActionRequest request;
    int goal_id = -1;
    RequestStatus status = RequestStatus::kIdle;
    const char* reason = "";
    bool started = false;          // the first cycle has run (Reach goal / Keep pose captured)
    bool tracking = false;         // gaze: tracking started
    bool gripper_close = false;
    Eigen::Isometry3d X_W_goal = Eigen::Isometry3d::Identity();  // Reach goal, fixed in W
    Eigen::Isometry3d X_B_keep = Eigen::Isometry3d::Identity();  // Keep reference (arm, B)
    double keep_yaw_W = 0.0;
    double lost_s = 0.0;
    Eigen::Matrix<double, 6, 1> integral = Eigen::Matrix<double, 6, 1>::Zero();
    Eigen::Matrix<double, 6, 1> previous_error = Eigen::Matrix<double, 6, 1>::Zero();
    double linear_error = 0.0, angular_error = 0.0;
  };
  struct Finished {
    int id = 0;
    RequestStatus status = RequestStatus::kIdle;
    const char* reason = "";
  };

  void End(Slot& slot, RequestStatus status, const char* reason);
  double Pid(Slot& slot, int axis, double error, const PidGains& gains);
  bool Goal(Slot& slot, const RobotSnapshot& robot, Eigen::Isometry3d* X_BG);
  void UpdateArm(Slot& slot, int side, const RobotSnapshot& robot, CapabilityCommand* command);
  void UpdateBasePlanar(Slot& slot, const RobotSnapshot& robot, CapabilityCommand* command);
  void UpdateBaseYaw(Slot& slot, const RobotSnapshot& robot, CapabilityCommand* command);
  void UpdateSquat(Slot& slot, const RobotSnapshot& robot, CapabilityCommand* command);
  void UpdateGaze(Slot& slot, const RobotSnapshot& robot, CapabilityCommand* command);
  void UpdateGripper(Slot& slot, int side, const RobotSnapshot& robot, CapabilityCommand* command);

  CapabilityControllerParams params_;
  const FrameSource* frames_;
  std::array<Slot, kNumCapabilities> slots_{};
  std::array<CapabilityCommand, kNumCapabilities> commands_{};
  std::array<Finished, 64> finished_{};  // ring of recently ended requests
  int finished_next_ = 0;
  int next_id_ = 1;
  Eigen::Isometry3d last_X_WB_ = Eigen::Isometry3d::Identity();
  double last_squat_height_ = 0.0;
};

}  // namespace marionette::locomanip
