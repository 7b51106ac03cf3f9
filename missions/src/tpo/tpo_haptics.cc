#include "tpo_haptics.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace marionette {
namespace {

constexpr double kSendPeriod_s = 0.02;  // 50 Hz

}  // namespace

HapticLinkParams ParseHapticsOption(const std::string& text) {
  HapticLinkParams p;
  if (text.rfind("udp:", 0) == 0) {
    p.board[0] = p.board[1] = ParseHapticsTarget(text, "--haptics");
    return p;
  }
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    const auto eq = part.find('=');
    const std::string arm = eq == std::string::npos ? "" : part.substr(0, eq);
    if (arm != "left" && arm != "right")
      throw std::invalid_argument("--haptics '" + text +
                                  "': expected udp:HOST:PORT (both arms) or left=udp:HOST:PORT,right=udp:HOST:PORT");
    p.board[arm == "left" ? 0 : 1] = ParseHapticsTarget(part.substr(eq + 1), "--haptics " + arm);
  }
  return p;
}

TpoHaptics::TpoHaptics(const std::string& option, const HapticMappingParams& mapping, std::string locomotion_control_point,
                       bool wall_clock)
    : feedback_(mapping),
      link_(ParseHapticsOption(option)),
      locomotion_(std::move(locomotion_control_point)),
      wall_clock_(wall_clock) {}

void TpoHaptics::Poll(double now, const TpoController& tpo, double gripper_opening, std::vector<OperatorEvent>* events) {
  // Real boards live in wall-clock time (heartbeats, 0.5 s loss): a simulation running faster
  // than real time must not take the gap between two heartbeats for a lost board.
  link_.Poll(wall_clock_ ? std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count()
                         : now);
  const auto& inputs = tpo.inputs();
  const auto& cps = tpo.params().control_points;
  // What the operator's other channels changed (a recording's activations, the simulated
  // person) is the buttons' starting point.
  for (int side = 0; side < 2; ++side) {
    toggles_.force_on[side] = inputs[side].active;
    if (inputs[side].control_point >= 0 && cps[inputs[side].control_point].name != locomotion_)
      rope_home_[side] = cps[inputs[side].control_point].name;
  }
  toggles_.left_on_base = inputs[0].control_point >= 0 && cps[inputs[0].control_point].name == locomotion_;
  if (!gripper_commanded_) toggles_.gripper_closed = gripper_opening < 0.5;
  for (int side = 0; side < 2; ++side) {
    const HapticArmStatus& s = link_.status(side == 0 ? HapticArm::kLeft : HapticArm::kRight);
    // A lost board's buttons are not read at all: a button held through a dropout must not
    // fire again when the board comes back.
    if (!s.connected) continue;
    std::array<ButtonActionEvent, 2> actions;
    const int n = feedback_.OnButtons(side == 0 ? HapticArm::kLeft : HapticArm::kRight, s.buttons, &toggles_, &outputs_, &actions);
    for (int k = 0; k < n; ++k) {
      ++actions_;
      const InputSide input = side == 0 ? InputSide::kLeft : InputSide::kRight;
      OperatorEvent e;
      e.t = now;
      e.side = input;
      switch (actions[k].action) {
        case ButtonAction::kToggleForce:
          e.type = actions[k].engaged ? OperatorEventType::kActivate : OperatorEventType::kDeactivate;
          events->push_back(e);
          break;
        case ButtonAction::kToggleControlPoint:
          e.side = InputSide::kLeft;  // L2: the left rope
          e.type = OperatorEventType::kSetControlPoint;
          e.control_point = actions[k].engaged ? locomotion_ : rope_home_[0];
          if (!e.control_point.empty()) events->push_back(e);
          break;
        case ButtonAction::kToggleGripper:
          gripper_commanded_ = true;
          break;
        default:
          break;
      }
    }
  }
}

void TpoHaptics::Send(double now, const TpoController& tpo, const KinematicData& data, double gripper_force_n,
                      const std::array<double, 2>& external_force_n) {
  const auto& inputs = tpo.inputs();
  const auto& cps = tpo.params().control_points;
  HapticInputs in;
  for (int side = 0; side < 2; ++side) {
    const TpoInputStatus& input = inputs[side];
    in.virtual_force_n[side] = input.active && !input.stale ? input.force.f_B.norm() : 0.0;
    if (input.control_point >= 0) {
      const ControlPointParams& cp = cps[input.control_point];
      const Eigen::Vector3d p = FramePose(data, cp.link, RigidTransform{Eigen::Matrix3d::Identity(), cp.p_LP}).translation;
      // A rope moved to another control point starts its speed afresh (the jump between two
      // points is no motion).
      if (last_t_ >= 0 && now > last_t_ && last_control_point_[side] == input.control_point) {
        const double v = (p - last_point_[side]).norm() / (now - last_t_);
        speed_[side] += 0.1 * (v - speed_[side]);  // ~10 cycles of smoothing
      } else if (last_control_point_[side] != input.control_point) {
        speed_[side] = 0.0;
      }
      last_point_[side] = p;
    }
    last_control_point_[side] = input.control_point;
    in.controlled_speed[side] = speed_[side];
    in.external_force_n[side] = external_force_n[side];
  }
  last_t_ = now;
  in.gripper_force_n = gripper_force_n;
  if (now + 1e-9 < next_send_) return;
  next_send_ = now + kSendPeriod_s;
  feedback_.Update(in, &outputs_);
  if (!feedback_on_) {
    for (auto& arm : outputs_.squeeze) arm.fill(0.0);
    for (auto& arm : outputs_.vibrate) arm.fill(HapticPattern::kNone);
  }
  link_.Send(now, outputs_);  // with the button acks recorded since the last send
  for (auto& arm : outputs_.vibrate) arm.fill(HapticPattern::kNone);
}

void TpoHaptics::AddSummary(nlohmann::json* s) const {
  (*s)["haptic_messages_sent"] = link_.messages_sent();
  (*s)["haptic_button_actions"] = actions_;
  for (int side = 0; side < 2; ++side) {
    const HapticArmStatus& st = link_.status(side == 0 ? HapticArm::kLeft : HapticArm::kRight);
    (*s)["haptics"][side == 0 ? "left" : "right"] = {
        {"sent", st.sent}, {"received", st.received.accepted}, {"dropped", st.received.dropped()},
        {"connected_at_end", st.connected}};
  }
}

}  // namespace marionette
