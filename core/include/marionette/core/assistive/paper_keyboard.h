#pragma once
// PaperKeyboard: the assistive laser interface's keyboard mode (thesis §8.2, Fig. 8.3). A sheet
// at a known pose with ten buttons of 0.105 x 0.099 m: +-x, +-y, +-z linear end-effector
// velocity and +-yaw about the gripper axis (directions in the table frame: x along the table's
// width, y along its length, z up), gripper open and gripper close. A button is pressed when the
// spot stays inside it for `press_s`; a motion button then commands its velocity for as long as
// the spot stays in it and stops when it leaves; a gripper button acts once per press.
//
// Per-cycle state is explicit; Update neither allocates nor throws.

#include <array>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace marionette {

enum class KeyAction { kLinear, kYaw, kGripperOpen, kGripperClose };

struct KeyboardButton {
  std::string name;                      // "+x", "-yaw", "open", ...
  KeyAction action = KeyAction::kLinear;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // kLinear: unit axis in the table frame
  double sign = 1.0;                                     // kYaw: +1 / -1
  Eigen::Vector2d centre_K = Eigen::Vector2d::Zero();    // on the sheet, from its centre (m)
};

constexpr int kKeyboardButtons = 10;

struct PaperKeyboardParams {
  // The sheet's frame in the world: origin at its centre, x and y in its plane, z its normal.
  Eigen::Isometry3d X_WK = Eigen::Isometry3d::Identity();
  Eigen::Vector2d button_size = Eigen::Vector2d(0.105, 0.099);  // m, along the sheet's x, y
  double press_s = 1.0;             // s in a button to press it (thesis: 1 s)
  double linear_speed = 0.025;      // m/s (thesis)
  double yaw_speed = 0.25;          // rad/s (thesis)
  double plane_tolerance_m = 0.03;  // a spot this far off the sheet's plane is not on it
  double lost_after_s = 0.3;        // s without a spot (a missed detection) before it counts as gone
  // Default layout: two rows of five, columns x, y, z, yaw, gripper; the + row (open) at +y.
  std::array<KeyboardButton, kKeyboardButtons> buttons = DefaultButtons();
  static std::array<KeyboardButton, kKeyboardButtons> DefaultButtons(const Eigen::Vector2d& size = {0.105, 0.099});
};
// Throws std::invalid_argument naming the field: non-positive sizes, times or speeds, a pose whose
// rotation is not a rotation, a linear button without a unit direction, a yaw button whose sign
// is not +-1, overlapping buttons.
void ValidatePaperKeyboardParams(const PaperKeyboardParams& params);

struct KeyboardCommand {
  int button = -1;              // the button pressed now (-1: none)
  Eigen::Vector3d linear_T = Eigen::Vector3d::Zero();  // m/s, table frame
  double yaw_rate = 0.0;        // rad/s about the gripper axis
  int gripper = 0;              // on the cycle of a press: +1 open, -1 close; else 0
};

class PaperKeyboard {
 public:
  explicit PaperKeyboard(const PaperKeyboardParams& params = {});

  // Which button the world point `spot_W` is in (-1: none, or off the sheet).
  int ButtonAt(const Eigen::Vector3d& spot_W) const;
  // Whether the point lies on the sheet (any button or between them), for routing spots.
  bool OnSheet(const Eigen::Vector3d& spot_W) const;
  // One spot sample at `t` (null or non-finite: no spot; one missing for less than lost_after_s
  // keeps the button as it was, but a press completes only on a cycle with a spot). A time that
  // is not finite, goes back, or jumps by more than lost_after_s starts over (nothing moves).
  // The command for this cycle.
  KeyboardCommand Update(double t, const Eigen::Vector3d* spot_W);
  // 0..1 of the press in progress (for drawing), 0 without one.
  double progress(double t) const;
  const PaperKeyboardParams& params() const { return params_; }

 private:
  bool InPlane(const Eigen::Vector3d& spot_W, Eigen::Vector2d* on_sheet) const;

  PaperKeyboardParams params_;
  int candidate_ = -1;        // the button the spot is in
  double candidate_since_ = 0.0;
  double last_seen_ = -1e9;
  double last_t_ = -1e9;
  Eigen::Isometry3d X_KW_ = Eigen::Isometry3d::Identity();  // the sheet's pose, inverted once
  bool pressed_ = false;      // candidate_ pressed (held)
};

}  // namespace marionette
