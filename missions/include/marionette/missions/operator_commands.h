#pragma once
// OperatorCommands: how the simulated TPO operator gives the four extra inputs of the thesis's
// haptics study (Table 5.3: right force on/off, left force on/off, gripper open/close, left
// control point end-effector <-> base) and how it knows they were carried out, in each of the
// study's conditions:
//   A  no wearable: it says the word; a second person hears it, clicks it at the control node
//      after a reaction time and answers "Ok"; the operator goes on when it hears the "Ok".
//   B  ring buttons, no feedback: it presses the button (reach, hold), then looks at the monitor
//      or the robot until it sees the change (force arrow colour, control point, jaws moving);
//      a press that did not take is pressed again.
//   C  ring buttons and haptic feedback: as B, but the acknowledgement pulse on the right place
//      (Table 5.1) tells it the command took, sooner than a look would.
// It perceives only through those channels: the robot as seen (delayed by the visual delay),
// the boards' motors and belts as felt, the helper's voice. The grasp is judged the same way:
// felt through the right finger belt (C) or seen when the jaws have looked still for a while.

#include <array>
#include <deque>
#include <functional>
#include <random>
#include <string>

namespace marionette {

enum class HapticCondition { kA, kB, kC };
// "A", "B", "C"; throws std::invalid_argument naming --condition otherwise.
HapticCondition ParseHapticCondition(const std::string& text);
const char* ConditionName(HapticCondition condition);

enum class TpoCommand { kRightForce, kLeftForce, kGripper, kChange };
const char* CommandWord(TpoCommand command);  // the spoken word: "Right", "Left", "Gripper", "Change"

// The person's timing; Draw() gives one seeded trial's values.
struct CommandTiming {
  double speech_s = 0.5;            // saying the word
  double helper_reaction_s = 1.0;   // the second person hears, understands and clicks
  double ok_s = 0.35;               // "Ok" said and heard
  double press_reach_s = 0.3;       // the finger finds the ring button
  double press_hold_s = 0.15;       // held down
  double tactile_reaction_s = 0.15; // a pulse or a squeeze felt and acted on
  double glance_s = 0.5;            // a look at the monitor or the robot to check a change
  double visual_delay_s = 0.25;     // what the operator sees is this old
  double look_timeout_s = 1.5;      // looking this long without seeing the change: press again
  double grasp_settle_s = 1.0;      // jaws seen still this long: grasped (without feeling it)
  static CommandTiming Draw(std::mt19937_64* rng);
};

// What there is to perceive this cycle.
struct CommandPerception {
  // Seen (the robot and the RViz monitor):
  std::array<bool, 2> force_active{};  // [left, right] arrow drawn active
  bool left_on_base = false;           // the left arrow on the base
  double gripper_opening = 1.0;        // jaws, 0 closed .. 1 open
  bool object_resting = false;         // the carried object sits on where it goes
  bool object_fallen = false;          // ... or fell
  bool target_pressed = false;         // the button the hand presses gave way
  // Felt (the boards' motors and belts; all zero without boards): [arm][place: forearm, finger]
  std::array<std::array<bool, 2>, 2> vibrating{};
  std::array<std::array<double, 2>, 2> squeeze{};
};

class OperatorCommands {
 public:
  OperatorCommands(HapticCondition condition, const CommandTiming& timing);

  // Every cycle, first: what there is to see and feel now (kept for the visual delay). Step and
  // GraspSensed act on what was observed.
  void Observe(double now, const CommandPerception& perceived);

  // Starts a command (the previous one must be done).
  void Issue(TpoCommand command, double now);
  // Every cycle. `execute` carries out a spoken command (A's second person). Returns true on
  // the cycle the operator takes the current command as done.
  bool Step(double now, const std::function<void(TpoCommand)>& execute);
  bool busy() const { return state_ != State::kIdle; }
  // The operator's view of whether the last command failed (pressed 3 times, never saw it).
  bool gave_up() const { return gave_up_; }

  // The grasp: true once the operator believes the closed gripper holds the object.
  void StartGraspWait(double now);
  bool GraspSensed(double now);

  // The robot as the operator sees it now: the visual_delay_s old view (the oldest one kept
  // while the history is shorter; Observe() first).
  const CommandPerception& Seen(double now) const;

  // The ring buttons as pressed now [arm][button] (B, C; released in A).
  const std::array<std::array<bool, 2>, 2>& pressed() const { return pressed_; }
  HapticCondition condition() const { return condition_; }
  int commands() const { return commands_; }
  int presses() const { return presses_; }
  int repeated_presses() const { return repeats_; }
  int spoken() const { return spoken_; }
  const CommandTiming& timing() const { return timing_; }

 private:
  enum class State { kIdle, kSpeaking, kHelper, kOk, kReaching, kHolding, kConfirming };
  const CommandPerception& Felt() const;  // the latest observation (touch has no delay)
  bool SeenDone(const CommandPerception& seen) const;
  bool FeltAck(const CommandPerception& felt) const;

  HapticCondition condition_;
  CommandTiming timing_;
  State state_ = State::kIdle;
  TpoCommand command_ = TpoCommand::kRightForce;
  double until_ = 0.0;           // end of the current state's wait
  double released_at_ = 0.0;     // button released
  double ack_felt_at_ = -1.0;    // pulse felt
  CommandPerception before_;     // the robot as seen when the command was issued
  int tries_ = 0;
  bool gave_up_ = false;
  std::array<std::array<bool, 2>, 2> pressed_{};
  std::deque<std::pair<double, CommandPerception>> seen_;
  // Grasp wait.
  double still_since_ = -1.0, last_opening_ = 1.0, last_opening_t_ = -1.0, squeeze_felt_at_ = -1.0;
  int commands_ = 0, presses_ = 0, repeats_ = 0, spoken_ = 0;
};

}  // namespace marionette
