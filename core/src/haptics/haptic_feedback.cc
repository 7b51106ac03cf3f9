#include "marionette/core/haptics/haptic_feedback.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marionette {
namespace {

const char* kArm[2] = {"left", "right"};
const char* kPlace[2] = {"forearm", "finger"};

double Squeeze(const BeltMapping& belt, double force_n) {
  if (!std::isfinite(force_n) || force_n <= belt.deadband_n) return 0.0;
  return std::clamp((force_n - belt.deadband_n) / (belt.full_scale_n - belt.deadband_n), 0.0, 1.0);
}

}  // namespace

const char* ToString(ButtonAction action) {
  switch (action) {
    case ButtonAction::kToggleForce: return "force";
    case ButtonAction::kToggleGripper: return "gripper";
    case ButtonAction::kToggleControlPoint: return "control_point";
    default: return "none";
  }
}

const char* ToString(SqueezeSource source) {
  switch (source) {
    case SqueezeSource::kVirtualForce: return "virtual_force";
    case SqueezeSource::kGripperForce: return "gripper_force";
    case SqueezeSource::kExternalForce: return "external_force";
    default: return "none";
  }
}

HapticMappingParams ThesisHapticMapping() {
  HapticMappingParams p;
  for (int arm = 0; arm < 2; ++arm) p.belts[arm][0] = {SqueezeSource::kVirtualForce, 0.4, 0.0};
  p.belts[1][1] = {SqueezeSource::kGripperForce, 30.0, 0.0};
  p.belts[0][1] = {SqueezeSource::kExternalForce, 40.0, 2.0};
  p.buttons[1] = {ButtonAction::kToggleForce, ButtonAction::kToggleGripper};
  p.buttons[0] = {ButtonAction::kToggleForce, ButtonAction::kToggleControlPoint};
  return p;
}

std::string ValidateHapticMapping(const HapticMappingParams& p) {
  for (int arm = 0; arm < 2; ++arm)
    for (int place = 0; place < 2; ++place) {
      const BeltMapping& b = p.belts[arm][place];
      const std::string name = std::string("belts.") + kArm[arm] + "." + kPlace[place];
      if (!(std::isfinite(b.full_scale_n) && b.full_scale_n > 0)) return name + ".full_scale_n must be > 0";
      if (!(std::isfinite(b.deadband_n) && b.deadband_n >= 0 && b.deadband_n < b.full_scale_n))
        return name + ".deadband_n must be in [0, full_scale_n)";
    }
  if (!(std::isfinite(p.moving_speed) && p.moving_speed >= 0)) return "moving_speed must be >= 0";
  return "";
}

HapticFeedback::HapticFeedback(const HapticMappingParams& params) : params_(params) {
  const std::string error = ValidateHapticMapping(params);
  if (!error.empty()) throw std::invalid_argument("haptic mapping: " + error);
}

void HapticFeedback::Update(const HapticInputs& in, HapticOutputs* out) const {
  for (int arm = 0; arm < 2; ++arm)
    for (int place = 0; place < 2; ++place) {
      const BeltMapping& b = params_.belts[arm][place];
      double force = 0.0;
      switch (b.source) {
        case SqueezeSource::kVirtualForce:
          force = in.controlled_speed[arm] > params_.moving_speed ? in.virtual_force_n[arm] : 0.0;
          break;
        case SqueezeSource::kGripperForce: force = in.gripper_force_n; break;
        case SqueezeSource::kExternalForce: force = in.external_force_n[arm]; break;
        default: break;
      }
      out->squeeze[arm][place] = Squeeze(b, force);
    }
}

int HapticFeedback::OnButtons(HapticArm arm, const std::array<bool, 2>& pressed, HapticToggleState* state,
                              HapticOutputs* out, std::array<ButtonActionEvent, 2>* events) {
  const int a = static_cast<int>(arm);
  int n = 0;
  for (int b = 0; b < 2; ++b) {
    const bool edge = pressed[b] && !was_pressed_[a][b];
    was_pressed_[a][b] = pressed[b];
    if (!edge) continue;
    const ButtonAction action = params_.buttons[a][b];
    bool engaged = false;
    HapticArm ack_arm = arm;
    HapticPlace ack_place = params_.force_ack_place[a];
    switch (action) {
      case ButtonAction::kToggleForce:
        engaged = state->force_on[a] = !state->force_on[a];
        break;
      case ButtonAction::kToggleGripper:
        engaged = state->gripper_closed = !state->gripper_closed;
        ack_arm = params_.gripper_ack_arm;
        ack_place = params_.gripper_ack_place;
        break;
      case ButtonAction::kToggleControlPoint:
        engaged = state->left_on_base = !state->left_on_base;
        ack_arm = params_.control_point_ack_arm;
        ack_place = params_.control_point_ack_place;
        break;
      default:
        continue;
    }
    out->vibrate[static_cast<int>(ack_arm)][static_cast<int>(ack_place)] =
        engaged ? HapticPattern::kEngaged : HapticPattern::kDisengaged;
    (*events)[n++] = {arm, action, engaged};
  }
  return n;
}

}  // namespace marionette
