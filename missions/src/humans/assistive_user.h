#pragma once
// AssistiveUser: the simulated person of the assistive missions (thesis §8.3) — both arms
// impaired, a laser on the head, watching the robot. They act only through where the laser
// points: a dwell on a place, a look at a keyboard button held until what they see is right,
// a look at their lap to rest (the spot then leaves the camera's view).
//
// Four users with different habits (ForUser(1..4), drawn around each user's profile from the
// seed): head tremor, how fast they turn their head, a systematic aim offset, reaction time, how
// precisely they align before they are satisfied, whether they carry objects by pointing at the
// destination or with the keyboard, how often they glance at a wrong button first (under the
// 1 s press time, so it presses nothing) and how often they look away to rest between steps.
// They judge motions ahead by their reaction time (a person stops a button early when they see
// the gripper nearly there), and correct an overshoot with the opposite button.
//
// What they see is the simulator's world (the gripper, the objects): the robot never does.

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "../assistive/assistive_rig.h"

namespace marionette {

struct AssistiveUserHabits {
  int user = 1;
  double tremor_rms_rad = 1.5e-3;
  double sweep_speed_m_s = 0.5;
  double aim_offset_m = 0.006;        // systematic error of where they think they point
  double reaction_s = 0.35;
  double position_tolerance_m = 0.008;
  double yaw_tolerance_rad = 0.08;
  bool transport_by_pointing = false;  // environment mode to the destination (else keyboard)
  double wrong_glance_probability = 0.1;
  double look_away_probability = 0.2;
  // Drawn around user `user`'s profile (1..4) from `seed`; throws std::invalid_argument otherwise.
  static AssistiveUserHabits ForUser(int user, std::uint64_t seed);
};

class AssistiveUser {
 public:
  AssistiveUser(AssistiveRig* rig, const AssistiveUserHabits& habits, std::uint64_t seed);

  // Looks at their lap (no spot on the table) for `seconds`.
  void Rest(double seconds);
  // Maybe rests a moment between steps (their habit).
  void MaybeLookAway();
  // Points at `target_W` and holds it until the arm, having moved, stops again (it arrived);
  // false when it did not within `timeout_s` (the user then rests and tries once more).
  bool PointAt(const Eigen::Vector3d& target_W, double timeout_s = 20.0);
  // Looks at `button` until `done()` is seen (then looks away), at most `timeout_s`.
  bool Hold(const std::string& button, const std::function<bool()>& done, double timeout_s);
  // Opens or closes the gripper: looks at the button until it is seen moving and settles.
  bool Gripper(bool open);
  // Keyboard motions until what they see is within their tolerance, correcting overshoots:
  // the tip's yaw to `yaw` modulo `period`, its x and y over `xy`, its height to `z`.
  bool AlignYaw(double yaw, double period);
  // `point`: what they line up over xy (default the tip; the gap between the jaws to grasp, the
  // carried object to put it down).
  // `watch` (optional): what must stay true meanwhile (the object still in the jaws); they stop
  // and give up when it is not.
  bool CentreOver(const Eigen::Vector2d& xy, const std::function<Eigen::Vector3d()>& point = {},
                  const std::function<bool()>& watch = {});
  bool MoveTipTo(double z, double tolerance_m, const std::function<bool()>& watch = {});

  const AssistiveUserHabits& habits() const { return habits_; }
  double thinking_s() const;  // a pause before the next step
  // What they did, "t action" per line (for the summary).
  const std::vector<std::string>& log() const { return log_; }

 private:
  Eigen::Vector3d ButtonCentre(const std::string& name) const;
  void Log(const std::string& what);
  void LookAt(const Eigen::Vector3d& p_W);
  // Holds a motion button while `remaining()` (signed distance to go along the button's
  // direction, m or rad) stays above what will pass during their reaction.
  bool Drive(const std::string& plus, const std::string& minus, const std::function<double()>& error, double tolerance,
             double speed, const std::function<bool()>& watch = {});

  AssistiveRig* rig_;
  AssistiveUserHabits habits_;
  std::mt19937_64 rng_;
  Eigen::Vector3d lap_W_;
  std::vector<std::string> log_;
};

}  // namespace marionette
