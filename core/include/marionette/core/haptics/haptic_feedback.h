#pragma once
// Wearable haptics for TPO [T 5.2]: what each belt squeezes (thesis Table 5.1 by default) and
// what each ring button does (Table 5.2), with the vibration acknowledgements. Pure logic: the
// controller feeds it the cycle's forces and the boards' debounced buttons, and sends the
// squeeze values and patterns it returns (adapters/haptics, protocol in docs/haptics-protocol.md).
//
// Per cycle: Update() neither allocates nor throws.

#include <array>
#include <cstdint>
#include <string>

namespace marionette {

enum class HapticArm : std::uint8_t { kLeft = 0, kRight = 1 };
enum class HapticPlace : std::uint8_t { kForearm = 0, kFinger = 1 };
enum class HapticPattern : std::uint8_t { kNone, kEngaged, kDisengaged, kAlert };

// What a belt's squeeze follows.
enum class SqueezeSource : std::uint8_t {
  kNone,
  kVirtualForce,   // that arm's TPO virtual force magnitude, only while the controlled part moves
  kGripperForce,   // the gripper's grasp force
  kExternalForce,  // the end-effector's estimated external force magnitude (that arm's)
};

struct BeltMapping {
  SqueezeSource source = SqueezeSource::kNone;
  double full_scale_n = 50.0;  // force giving squeeze 1 (the user's calibrated maximum)
  double deadband_n = 0.0;     // forces below give no squeeze
};

// What a ring button does on its press (released -> pressed edge).
enum class ButtonAction : std::uint8_t {
  kNone,
  kToggleForce,         // this arm's TPO force on/off
  kToggleGripper,       // the gripper open/close
  kToggleControlPoint,  // this arm's rope: end-effector <-> locomotion (base)
};

struct HapticMappingParams {
  // [arm][place]
  std::array<std::array<BeltMapping, 2>, 2> belts{};
  // [arm][button B1, B2]
  std::array<std::array<ButtonAction, 2>, 2> buttons{};
  // Where each toggle's acknowledgement vibrates: [arm] for the force toggle; the gripper and
  // control-point toggles each at one (arm, place).
  std::array<HapticPlace, 2> force_ack_place{HapticPlace::kForearm, HapticPlace::kForearm};
  HapticArm gripper_ack_arm = HapticArm::kRight;
  HapticPlace gripper_ack_place = HapticPlace::kFinger;
  HapticArm control_point_ack_arm = HapticArm::kLeft;
  HapticPlace control_point_ack_place = HapticPlace::kFinger;
  // The controlled part counts as moving above this speed (m/s).
  double moving_speed = 0.01;
};

// The thesis's Table 5.1 / 5.2 mapping: forearms = virtual force (full scale 0.4: the TPO Suit's
// f = k_cam · displacement, an operator's hand 0.22 m from its reference at k_cam 1.8), right
// finger = gripper force (30 N), left finger = left end-effector external force (40 N); R1 / L1
// force toggles, R2 gripper, L2 control point.
HapticMappingParams ThesisHapticMapping();

// Empty when valid, else what is wrong ("belts.left.forearm.full_scale_n must be > 0").
std::string ValidateHapticMapping(const HapticMappingParams& params);

// The cycle's inputs, per arm.
struct HapticInputs {
  std::array<double, 2> virtual_force_n{};     // |F| of the arm's TPO input (0 when inactive)
  std::array<double, 2> controlled_speed{};    // m/s of the part the arm's rope moves
  std::array<double, 2> external_force_n{};    // |f_ext| at the arm's end-effector (estimated)
  double gripper_force_n = 0.0;                // the gripper's grasp force
};

struct HapticOutputs {
  std::array<std::array<double, 2>, 2> squeeze{};  // [arm][place] in [0, 1]
  // A pattern to start this cycle ([arm][place]); kNone = nothing new.
  std::array<std::array<HapticPattern, 2>, 2> vibrate{};
};

// The TPO-side state the buttons toggle; the controller applies the actions it is told.
struct HapticToggleState {
  std::array<bool, 2> force_on{};  // [arm]
  bool gripper_closed = false;
  bool left_on_base = false;       // the left rope on the locomotion control point
};

struct ButtonActionEvent {
  HapticArm arm = HapticArm::kLeft;
  ButtonAction action = ButtonAction::kNone;
  bool engaged = false;  // the new state: force on, gripper closed, rope on the base
};

class HapticFeedback {
 public:
  explicit HapticFeedback(const HapticMappingParams& params);  // throws std::invalid_argument if invalid

  // The belts' squeeze for this cycle (the vibration starts OnButtons recorded are left for
  // the caller to send and clear).
  void Update(const HapticInputs& inputs, HapticOutputs* out) const;

  // A board's debounced buttons (true = pressed); returns the number of actions (0..2) written
  // to `events`, and records their acknowledgements in `out->vibrate`. A lost board's buttons
  // read as released (no action; a press needs a release first).
  int OnButtons(HapticArm arm, const std::array<bool, 2>& pressed, HapticToggleState* state, HapticOutputs* out,
                std::array<ButtonActionEvent, 2>* events);

  const HapticMappingParams& params() const { return params_; }

 private:
  HapticMappingParams params_;
  std::array<std::array<bool, 2>, 2> was_pressed_{};
};

const char* ToString(ButtonAction action);
const char* ToString(SqueezeSource source);

}  // namespace marionette
