#include "marionette/core/locomanip/capability_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marionette::locomanip {
namespace {

constexpr double kPi = 3.14159265358979323846;

double WrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }
double YawOf(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }
int Index(Capability c) { return static_cast<int>(c); }
bool Conflict(Capability a, Capability b) {
  return (a == Capability::kBasePlanar && b == Capability::kBaseYaw) || (a == Capability::kBaseYaw && b == Capability::kBasePlanar);
}
// Rotation error as a rotation vector: R_error = R_target R_current^T.
Eigen::Vector3d RotationError(const Eigen::Matrix3d& R_target, const Eigen::Matrix3d& R_current) {
  const Eigen::AngleAxisd aa(R_target * R_current.transpose());
  return aa.angle() * aa.axis();
}

}  // namespace

const char* ToString(RequestStatus s) {
  switch (s) {
    case RequestStatus::kIdle: return "IDLE";
    case RequestStatus::kRunning: return "RUNNING";
    case RequestStatus::kSucceeded: return "SUCCESS";
    case RequestStatus::kFailed: return "FAILURE";
    case RequestStatus::kAborted: return "ABORTED";
  }
  return "?";
}

CapabilityController::CapabilityController(const CapabilityControllerParams& params, const FrameSource* frames)
    : params_(params), frames_(frames) {
  if (!frames) throw std::invalid_argument("capability controller: null frame source");
  if (!(params.dt > 0) || !std::isfinite(params.dt)) throw std::invalid_argument("capability controller: dt must be > 0");
  for (const PidGains* g : {&params.arm_linear, &params.arm_angular, &params.base_linear, &params.base_yaw, &params.squat, &params.gaze})
    if (!(g->kp >= 0) || !(g->ki >= 0) || !(g->kd >= 0) || !(g->max_integral >= 0) || !(g->max_output > 0))
      throw std::invalid_argument("capability controller: PID gains must be >= 0 and max_output > 0");
  if (!(params.gripper_rate > 0)) throw std::invalid_argument("capability controller: gripper_rate must be > 0");
  if (!(params.goal_lost_timeout_s >= 0)) throw std::invalid_argument("capability controller: goal_lost_timeout_s must be >= 0");
}

int CapabilityController::Submit(const ActionRequest& request, std::string* error) {
  auto fail = [&](std::string why) {
    if (error) *error = std::string(ToString(request.capability)) + ": " + why;
    return 0;
  };
  if (std::string problem = Validate(request); !problem.empty()) return fail(problem);
  const Capability c = request.capability;
  const bool gripper = c == Capability::kLeftGripper || c == Capability::kRightGripper;
  int goal_id = -1;
  bool close = false;
  if (gripper) {
    if (request.goal_frame != "close" && request.goal_frame != "open") return fail("goal_frame must be \"open\" or \"close\" for a gripper");
    close = request.goal_frame == "close";
  } else if (request.linear_mode == AxisMode::kSet || request.angular_mode == AxisMode::kSet || c == Capability::kGaze) {
    goal_id = frames_->Find(request.goal_frame);
    if (goal_id < 0) return fail("unknown goal_frame '" + request.goal_frame + "'");
  }
  if (c == Capability::kBaseYaw && request.angular_mode != AxisMode::kSet) return fail("angular_mode must be Set for BaseYaw");
  // Preempt the running request of this capability and any conflicting one.
  for (int k = 0; k < kNumCapabilities; ++k) {
    Slot& s = slots_[k];
    if (s.id != 0 && (k == Index(c) || Conflict(static_cast<Capability>(k), c))) {
      End(s, RequestStatus::kAborted, "preempted by a new request");
      commands_[k] = CapabilityCommand{};
    }
  }
  Slot& slot = slots_[Index(c)];
  slot = Slot{};
  slot.id = next_id_++;
  slot.request = request;
  slot.goal_id = goal_id;
  slot.status = RequestStatus::kRunning;
  slot.gripper_close = close;
  if (error) error->clear();
  return slot.id;
}

void CapabilityController::End(Slot& slot, RequestStatus status, const char* reason) {
  finished_[finished_next_] = Finished{slot.id, status, reason};
  finished_next_ = (finished_next_ + 1) % static_cast<int>(finished_.size());
  slot.id = 0;
  slot.status = RequestStatus::kIdle;
}

void CapabilityController::Abort(int id) {
  if (id <= 0) return;
  for (int k = 0; k < kNumCapabilities; ++k)
    if (slots_[k].id == id) {
      End(slots_[k], RequestStatus::kAborted, "aborted");
      commands_[k] = CapabilityCommand{};
    }
}

RequestStatus CapabilityController::Status(int id) const {
  if (id <= 0) return RequestStatus::kIdle;
  for (const Slot& s : slots_)
    if (s.id == id) return s.status;
  for (const Finished& f : finished_)
    if (f.id == id) return f.status;
  return RequestStatus::kIdle;
}

std::string_view CapabilityController::Reason(int id) const {
  for (const Finished& f : finished_)
    if (f.id == id && id > 0) return f.reason;
  return "";
}

double CapabilityController::Pid(Slot& slot, int axis, double error, const PidGains& g) {
  const double dt = params_.dt;
  double& integral = slot.integral[axis];
  integral = std::clamp(integral + error * dt, -g.max_integral, g.max_integral);
  const double derivative = slot.started ? (error - slot.previous_error[axis]) / dt : 0.0;
  slot.previous_error[axis] = error;
  const double u = g.kp * error + g.ki * integral + g.kd * derivative;
  return std::clamp(std::isfinite(u) ? u : 0.0, -g.max_output, g.max_output);
}

bool CapabilityController::Goal(Slot& slot, const RobotSnapshot& robot, Eigen::Isometry3d* X_BG) {
  // Reach: the goal read once, fixed in W. Track: read every cycle.
  if (slot.request.command_mode == CommandMode::kReach && slot.started) {
    *X_BG = robot.X_WB.inverse() * slot.X_W_goal;
    X_BG->linear() = slot.request.final_ref_orientation.toRotationMatrix();  // orientations are in B
    return true;
  }
  Eigen::Isometry3d X_WF;
  if (slot.goal_id < 0 || !frames_->PoseInWorld(slot.goal_id, &X_WF) || !X_WF.matrix().allFinite()) return false;
  Eigen::Isometry3d X_BF = robot.X_WB.inverse() * X_WF;
  X_BF.translation() += slot.request.final_goal_distance;
  X_BF.linear() = slot.request.final_ref_orientation.toRotationMatrix();
  *X_BG = X_BF;
  if (slot.request.command_mode == CommandMode::kReach) slot.X_W_goal = robot.X_WB * X_BF;
  return true;
}

void CapabilityController::UpdateArm(Slot& slot, int side, const RobotSnapshot& robot, CapabilityCommand* cmd) {
  const Eigen::Isometry3d& X_BE = robot.X_BE[side];
  if (!slot.started) slot.X_B_keep = X_BE;
  const ActionRequest& r = slot.request;
  Eigen::Isometry3d X_BG = slot.X_B_keep;
  const bool needs_goal = r.linear_mode == AxisMode::kSet || r.angular_mode == AxisMode::kSet;
  if (needs_goal && !Goal(slot, robot, &X_BG)) {
    cmd->active = true;  // hold where it is
    cmd->twist_B.setZero();
    cmd->constrained.fill(true);
    slot.lost_s += params_.dt;
    return;
  }
  slot.lost_s = 0;
  cmd->active = true;
  cmd->twist_B.setZero();
  Eigen::Vector3d e_lin = Eigen::Vector3d::Zero(), e_ang = Eigen::Vector3d::Zero();
  if (r.linear_mode != AxisMode::kNone) {
    const Eigen::Vector3d target = r.linear_mode == AxisMode::kSet ? X_BG.translation() : slot.X_B_keep.translation();
    e_lin = target - X_BE.translation();
    for (int i = 0; i < 3; ++i) cmd->twist_B[i] = Pid(slot, i, e_lin[i], params_.arm_linear);
  }
  if (r.angular_mode != AxisMode::kNone) {
    const Eigen::Matrix3d R_target = r.angular_mode == AxisMode::kSet ? X_BG.linear() : slot.X_B_keep.linear();
    e_ang = RotationError(R_target, X_BE.linear());
    for (int i = 0; i < 3; ++i) cmd->twist_B[3 + i] = Pid(slot, 3 + i, e_ang[i], params_.arm_angular);
  }
  for (int i = 0; i < 3; ++i) {
    cmd->constrained[i] = r.linear_mode != AxisMode::kNone;
    cmd->constrained[3 + i] = r.angular_mode != AxisMode::kNone;
  }
  slot.linear_error = e_lin.norm();
  slot.angular_error = e_ang.norm();
  const bool linear_done = r.linear_mode != AxisMode::kSet || slot.linear_error <= r.linear_error_norm;
  const bool angular_done = r.angular_mode != AxisMode::kSet || slot.angular_error <= r.angular_error_norm;
  if (linear_done && angular_done) slot.status = RequestStatus::kSucceeded;
}

void CapabilityController::UpdateBasePlanar(Slot& slot, const RobotSnapshot& robot, CapabilityCommand* cmd) {
  const ActionRequest& r = slot.request;
  if (!slot.started) slot.keep_yaw_W = YawOf(robot.X_WB.linear());
  Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();
  const bool needs_goal = r.linear_mode == AxisMode::kSet || r.angular_mode == AxisMode::kSet;
  cmd->active = true;
  cmd->twist_B.setZero();
  cmd->constrained = {true, true, false, false, false, true};
  if (needs_goal && !Goal(slot, robot, &X_BG)) {
    slot.lost_s += params_.dt;
    return;
  }
  slot.lost_s = 0;
  double e_x = 0, e_y = 0, e_yaw = 0;
  if (r.linear_mode == AxisMode::kSet) {
    e_x = X_BG.translation().x();
    e_y = X_BG.translation().y();
  }
  if (r.angular_mode == AxisMode::kSet) {
    const Eigen::Vector3d goal = X_BG.translation() - r.final_goal_distance;  // the goal frame itself
    e_yaw = WrapAngle(std::atan2(goal.y(), goal.x()) - YawOf(X_BG.linear()));
  } else if (r.angular_mode == AxisMode::kKeep) {
    e_yaw = WrapAngle(slot.keep_yaw_W - YawOf(robot.X_WB.linear()));
  }
  if (r.linear_mode != AxisMode::kNone) {
    cmd->twist_B[0] = Pid(slot, 0, e_x, params_.base_linear);
    cmd->twist_B[1] = Pid(slot, 1, e_y, params_.base_linear);
  }
  cmd->constrained[0] = cmd->constrained[1] = r.linear_mode != AxisMode::kNone;
  cmd->constrained[5] = r.angular_mode != AxisMode::kNone;
  if (r.angular_mode != AxisMode::kNone) cmd->twist_B[5] = Pid(slot, 5, e_yaw, params_.base_yaw);
  slot.linear_error = std::hypot(e_x, e_y);
  slot.angular_error = std::abs(e_yaw);
  const bool linear_done = r.linear_mode != AxisMode::kSet || slot.linear_error <= r.linear_error_norm;
  const bool angular_done = r.angular_mode != AxisMode::kSet || slot.angular_error <= r.angular_error_norm;
  if (linear_done && angular_done) slot.status = RequestStatus::kSucceeded;
}

void CapabilityController::UpdateBaseYaw(Slot& slot, const RobotSnapshot& robot, CapabilityCommand* cmd) {
  Eigen::Isometry3d X_BG;
  cmd->active = true;
  cmd->twist_B.setZero();
  cmd->constrained = {false, false, false, false, false, true};
  if (!Goal(slot, robot, &X_BG)) {
    slot.lost_s += params_.dt;
    return;
  }
  slot.lost_s = 0;
  const Eigen::Vector3d goal = X_BG.translation();
  const double e_yaw = WrapAngle(std::atan2(goal.y(), goal.x()) - YawOf(X_BG.linear()));
  cmd->twist_B[5] = Pid(slot, 5, e_yaw, params_.base_yaw);
  slot.linear_error = 0;
  slot.angular_error = std::abs(e_yaw);
  if (slot.angular_error <= slot.request.angular_error_norm) slot.status = RequestStatus::kSucceeded;
}

void CapabilityController::UpdateSquat(Slot& slot, const RobotSnapshot& robot, CapabilityCommand* cmd) {
  const ActionRequest& r = slot.request;
  if (!slot.started) slot.X_B_keep.translation().z() = robot.squat_height_B;
  cmd->active = true;
  cmd->rate = 0;
  double target = slot.X_B_keep.translation().z();
  if (r.linear_mode == AxisMode::kSet) {
    Eigen::Isometry3d X_BG;
    if (!Goal(slot, robot, &X_BG)) {
      slot.lost_s += params_.dt;
      return;
    }
    target = X_BG.translation().z();
  }
  slot.lost_s = 0;
  const double e = target - robot.squat_height_B;
  cmd->rate = r.linear_mode == AxisMode::kNone ? 0.0 : Pid(slot, 2, e, params_.squat);
  slot.linear_error = std::abs(e);
  if (r.linear_mode != AxisMode::kSet || slot.linear_error <= r.linear_error_norm) slot.status = RequestStatus::kSucceeded;
}

void CapabilityController::UpdateGaze(Slot& slot, const RobotSnapshot& robot, CapabilityCommand* cmd) {
  cmd->active = true;
  cmd->rate = 0;
  Eigen::Isometry3d X_BG;
  if (!Goal(slot, robot, &X_BG)) {
    slot.lost_s += params_.dt;
    return;
  }
  slot.lost_s = 0;
  // The goal in the camera frame, without the request's offset orientation (a point).
  const Eigen::Vector3d p_C = robot.X_BC.inverse() * X_BG.translation();
  if (!(p_C.z() > 1e-3)) return;  // behind the camera: hold
  const double e = std::atan2(-p_C.y(), p_C.z());  // up in the image = positive pitch
  cmd->rate = Pid(slot, 4, e, params_.gaze);
  slot.angular_error = std::abs(e);
  slot.tracking = true;
  slot.status = RequestStatus::kSucceeded;  // tracking has started; it goes on
}

void CapabilityController::UpdateGripper(Slot& slot, int side, const RobotSnapshot& robot, CapabilityCommand* cmd) {
  cmd->active = true;
  const double opening = robot.gripper_opening[side];
  const bool done = slot.gripper_close ? (opening <= 0.02 || (slot.started && robot.gripper_stalled[side])) : opening >= 0.98;
  cmd->rate = done ? 0.0 : (slot.gripper_close ? -params_.gripper_rate : params_.gripper_rate);
  slot.linear_error = slot.gripper_close ? opening : 1.0 - opening;
  if (done) slot.status = RequestStatus::kSucceeded;
}

bool CapabilityController::GoalInBase(std::string_view frame, Eigen::Vector3d* p_B) const {
  const int id = frames_->Find(frame);
  Eigen::Isometry3d X_WF;
  if (id < 0 || !frames_->PoseInWorld(id, &X_WF) || !X_WF.matrix().allFinite()) return false;
  *p_B = last_X_WB_.inverse() * X_WF.translation();
  return p_B->allFinite();
}

void CapabilityController::Update(const RobotSnapshot& robot) {
  if (robot.X_WB.matrix().allFinite()) last_X_WB_ = robot.X_WB;
  if (std::isfinite(robot.squat_height_B)) last_squat_height_ = robot.squat_height_B;
  const bool robot_ok = robot.X_WB.matrix().allFinite() && robot.X_BE[0].matrix().allFinite() &&
                        robot.X_BE[1].matrix().allFinite() && robot.X_BC.matrix().allFinite() &&
                        std::isfinite(robot.squat_height_B);
  for (int k = 0; k < kNumCapabilities; ++k) {
    Slot& slot = slots_[k];
    CapabilityCommand& cmd = commands_[k];
    if (slot.id == 0) {
      cmd = CapabilityCommand{};
      continue;
    }
    if (!robot_ok) {  // bad measurements: hold everything, decide nothing
      cmd.twist_B.setZero();
      cmd.rate = 0;
      continue;
    }
    // A request that has succeeded holds its capability (gaze keeps tracking).
    if (slot.status == RequestStatus::kSucceeded && static_cast<Capability>(k) != Capability::kGaze) {
      cmd.twist_B.setZero();
      cmd.rate = 0;
      continue;
    }
    switch (static_cast<Capability>(k)) {
      case Capability::kLeftArm: UpdateArm(slot, 0, robot, &cmd); break;
      case Capability::kRightArm: UpdateArm(slot, 1, robot, &cmd); break;
      case Capability::kBasePlanar: UpdateBasePlanar(slot, robot, &cmd); break;
      case Capability::kBaseYaw: UpdateBaseYaw(slot, robot, &cmd); break;
      case Capability::kSquat: UpdateSquat(slot, robot, &cmd); break;
      case Capability::kGaze: UpdateGaze(slot, robot, &cmd); break;
      case Capability::kLeftGripper: UpdateGripper(slot, 0, robot, &cmd); break;
      case Capability::kRightGripper: UpdateGripper(slot, 1, robot, &cmd); break;
    }
    slot.started = true;
    if (params_.goal_lost_timeout_s > 0 && slot.lost_s > params_.goal_lost_timeout_s) {
      // Failed requests stay visible through the finished ring.
      End(slot, RequestStatus::kFailed, "goal frame unavailable for longer than goal_lost_timeout_s");
      cmd = CapabilityCommand{};
    }
  }
}

}  // namespace marionette::locomanip
