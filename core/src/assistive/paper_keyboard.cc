#include "marionette/core/assistive/paper_keyboard.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marionette {

std::array<KeyboardButton, kKeyboardButtons> PaperKeyboardParams::DefaultButtons(const Eigen::Vector2d& size) {
  std::array<KeyboardButton, kKeyboardButtons> b;
  const char* names[2][5] = {{"+x", "+y", "+z", "+yaw", "open"}, {"-x", "-y", "-z", "-yaw", "close"}};
  for (int row = 0; row < 2; ++row) {
    const double sign = row == 0 ? 1.0 : -1.0;
    for (int col = 0; col < 5; ++col) {
      KeyboardButton& k = b[row * 5 + col];
      k.name = names[row][col];
      k.centre_K = Eigen::Vector2d((col - 2) * size.x(), (row == 0 ? 0.5 : -0.5) * size.y());
      if (col < 3) {
        k.action = KeyAction::kLinear;
        k.direction = sign * Eigen::Vector3d::Unit(col);
      } else if (col == 3) {
        k.action = KeyAction::kYaw;
        k.sign = sign;
      } else {
        k.action = row == 0 ? KeyAction::kGripperOpen : KeyAction::kGripperClose;
      }
    }
  }
  return b;
}

void ValidatePaperKeyboardParams(const PaperKeyboardParams& p) {
  auto positive = [](double v, const std::string& name) {
    if (!std::isfinite(v) || v <= 0.0)
      throw std::invalid_argument("keyboard." + name + ": expected a positive number, got " + std::to_string(v));
  };
  positive(p.button_size.x(), "button_size[0]");
  positive(p.button_size.y(), "button_size[1]");
  positive(p.press_s, "press_s");
  positive(p.linear_speed, "linear_speed");
  positive(p.yaw_speed, "yaw_speed");
  positive(p.plane_tolerance_m, "plane_tolerance_m");
  positive(p.lost_after_s, "lost_after_s");
  if (!p.X_WK.matrix().allFinite()) throw std::invalid_argument("keyboard.pose: expected finite numbers");
  const Eigen::Matrix3d R = p.X_WK.linear();
  if (!(R.transpose() * R).isIdentity(1e-6) || R.determinant() < 0.0)
    throw std::invalid_argument("keyboard.pose: the rotation is not a rotation (orthonormal, determinant +1)");
  for (int i = 0; i < kKeyboardButtons; ++i) {
    const KeyboardButton& k = p.buttons[i];
    const std::string where = "keyboard.buttons[" + std::to_string(i) + "] '" + k.name + "'";
    if (!k.centre_K.allFinite()) throw std::invalid_argument(where + ": centre: expected finite numbers");
    if (k.action == KeyAction::kLinear && std::abs(k.direction.norm() - 1.0) > 1e-6)
      throw std::invalid_argument(where + ": direction: expected a unit vector");
    if (k.action == KeyAction::kYaw && k.sign != 1.0 && k.sign != -1.0)
      throw std::invalid_argument(where + ": sign: expected +1 or -1");
    for (int j = 0; j < i; ++j) {
      const Eigen::Vector2d d = (p.buttons[j].centre_K - k.centre_K).cwiseAbs();
      if (d.x() < p.button_size.x() - 1e-9 && d.y() < p.button_size.y() - 1e-9)
        throw std::invalid_argument(where + ": overlaps button " + std::to_string(j) + " '" + p.buttons[j].name + "'");
    }
  }
}

PaperKeyboard::PaperKeyboard(const PaperKeyboardParams& params) : params_(params) {
  ValidatePaperKeyboardParams(params_);
  X_KW_ = params_.X_WK.inverse(Eigen::Isometry);
}

bool PaperKeyboard::InPlane(const Eigen::Vector3d& spot_W, Eigen::Vector2d* on_sheet) const {
  if (!spot_W.allFinite()) return false;
  const Eigen::Vector3d p_K = X_KW_ * spot_W;
  if (std::abs(p_K.z()) > params_.plane_tolerance_m) return false;
  *on_sheet = p_K.head<2>();
  return true;
}

int PaperKeyboard::ButtonAt(const Eigen::Vector3d& spot_W) const {
  Eigen::Vector2d p;
  if (!InPlane(spot_W, &p)) return -1;
  for (int i = 0; i < kKeyboardButtons; ++i) {
    const Eigen::Vector2d d = (p - params_.buttons[i].centre_K).cwiseAbs();
    if (d.x() <= 0.5 * params_.button_size.x() && d.y() <= 0.5 * params_.button_size.y()) return i;
  }
  return -1;
}

bool PaperKeyboard::OnSheet(const Eigen::Vector3d& spot_W) const {
  Eigen::Vector2d p;
  if (!InPlane(spot_W, &p)) return false;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e9), hi = Eigen::Vector2d::Constant(-1e9);
  for (const KeyboardButton& k : params_.buttons) {
    lo = lo.cwiseMin(k.centre_K - 0.5 * params_.button_size);
    hi = hi.cwiseMax(k.centre_K + 0.5 * params_.button_size);
  }
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

double PaperKeyboard::progress(double t) const {
  if (candidate_ < 0 || pressed_) return candidate_ < 0 ? 0.0 : 1.0;
  return std::clamp((t - candidate_since_) / params_.press_s, 0.0, 1.0);
}

KeyboardCommand PaperKeyboard::Update(double t, const Eigen::Vector3d* spot_W) {
  KeyboardCommand command;
  if (spot_W && !spot_W->allFinite()) spot_W = nullptr;
  if (!std::isfinite(t) || t < last_t_ || t - last_t_ > params_.lost_after_s) {  // a clock we cannot trust
    candidate_ = -1;
    pressed_ = false;
    last_seen_ = -1e9;
  }
  if (!std::isfinite(t)) return command;
  last_t_ = t;
  if (spot_W) last_seen_ = t;
  const bool gone = !spot_W && t - last_seen_ >= params_.lost_after_s;
  const int at = spot_W ? ButtonAt(*spot_W) : gone ? -1 : candidate_;
  if (at != candidate_) {  // left the button (or into another): start over, nothing pressed
    candidate_ = at;
    candidate_since_ = t;
    pressed_ = false;
  }
  if (candidate_ < 0) return command;
  const KeyboardButton& k = params_.buttons[candidate_];
  if (!pressed_ && spot_W && t - candidate_since_ >= params_.press_s) {
    pressed_ = true;
    if (k.action == KeyAction::kGripperOpen) command.gripper = 1;
    if (k.action == KeyAction::kGripperClose) command.gripper = -1;
  }
  if (!pressed_) return command;
  command.button = candidate_;
  if (k.action == KeyAction::kLinear) command.linear_T = params_.linear_speed * k.direction;
  if (k.action == KeyAction::kYaw) command.yaw_rate = k.sign * params_.yaw_speed;
  return command;
}

}  // namespace marionette
