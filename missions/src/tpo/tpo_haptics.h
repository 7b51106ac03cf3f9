#pragma once
// TpoHaptics: a TPO run's wearable haptics (`marionette run … --haptics udp:HOST:PORT`): every
// 20 ms of the controller's clock it sends each arm's belts their squeeze (tpo.yaml's haptics
// mapping: virtual force while the controlled part moves, gripper force, left end-effector
// force) and the acknowledgement pulses, and turns the boards' ring buttons into the operator's
// events: force on/off (activate / deactivate that input), the left rope between its
// end-effector and the locomotion control point, the gripper open/close. Without a board
// answering the run goes on as without haptics.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "marionette/core/haptics/haptic_feedback.h"
#include "marionette/core/kinematics/forward_kinematics.h"
#include "marionette/core/tpo/tpo_controller.h"
#include "marionette/haptics/haptic_link.h"

namespace marionette {

// "udp:HOST:PORT" (both arms' boards there) or "left=udp:HOST:PORT,right=udp:HOST:PORT" (either
// may be left out); throws std::invalid_argument naming --haptics.
HapticLinkParams ParseHapticsOption(const std::string& text);

class TpoHaptics {
 public:
  // `wall_clock`: the boards live in wall-clock time (real boards, `marionette haptics device`);
  // false: they step on the controller's clock (boards simulated with the mission).
  TpoHaptics(const std::string& option, const HapticMappingParams& mapping, std::string locomotion_control_point,
             bool wall_clock = true);
  // Feedback off: the belts stay loose and the motors still (buttons only; the boards are still
  // commanded at 50 Hz, so the link and the buttons work as with feedback).
  void SetFeedback(bool on) { feedback_on_ = on; }

  // Start of a cycle: the boards' buttons -> operator events (appended to `events`), and the
  // gripper opening the buttons ask for (`gripper_closed`); `gripper_opening` is the one
  // commanded now (0 closed .. 1 open: until a button commands it, R2 toggles from it).
  void Poll(double now, const TpoController& tpo, double gripper_opening, std::vector<OperatorEvent>* events);
  // End of a cycle: the belts' squeeze from this cycle's forces (sent every 20 ms).
  void Send(double now, const TpoController& tpo, const KinematicData& data, double gripper_force_n,
            const std::array<double, 2>& external_force_n);

  bool gripper_closed() const { return toggles_.gripper_closed; }
  bool gripper_commanded() const { return gripper_commanded_; }
  void AddSummary(nlohmann::json* summary) const;

 private:
  HapticFeedback feedback_;
  HapticLink link_;
  std::string locomotion_;
  std::array<std::string, 2> rope_home_;  // the control point a rope returns to from the base
  HapticToggleState toggles_;
  HapticOutputs outputs_;
  bool gripper_commanded_ = false;
  double next_send_ = 0.0;
  std::array<Eigen::Vector3d, 2> last_point_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<int, 2> last_control_point_{-1, -1};
  std::array<double, 2> speed_{};
  double last_t_ = -1.0;
  int actions_ = 0;
  bool wall_clock_ = true;
  bool feedback_on_ = true;
};

}  // namespace marionette
