#pragma once
// DwellGoalSelector: the assistive laser interface's environment mode (thesis §8.2). A spot held
// still — within `radius_m` of where the hold began — for `dwell_s` becomes an end-effector goal
// (the mean of the held positions); a new hold elsewhere gives a new goal (the caller replans);
// pointing away from an accepted goal, before the robot reached it, for `cancel_after_s`
// cancels it. A lost spot (no detection) for `lost_after_s` abandons the hold in progress but
// never cancels a goal (a blink, an occlusion).
//
// Per-cycle state is explicit; Update neither allocates nor throws.

#include <Eigen/Core>

namespace marionette {

struct DwellGoalParams {
  double dwell_s = 3.0;         // s, thesis: 3 s
  double radius_m = 0.04;       // m, thesis: 0.04 m
  double cancel_after_s = 1.0;  // s pointing away from an accepted goal
  double lost_after_s = 0.3;    // s without a spot: the hold starts again
};
// Throws std::invalid_argument naming the field for a non-finite or non-positive value.
void ValidateDwellGoalParams(const DwellGoalParams& params);

enum class DwellEventType { kNone, kGoal, kCancel };
struct DwellEvent {
  DwellEventType type = DwellEventType::kNone;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();  // kGoal: where
};

class DwellGoalSelector {
 public:
  explicit DwellGoalSelector(const DwellGoalParams& params = {});

  // One spot sample at time `t` (s, non-decreasing); `spot` null = no spot this cycle. Returns
  // kGoal on the cycle a hold completes, kCancel on the cycle pointing away cancels the goal.
  // `selectable` false: the spot is somewhere that is no goal (the paper keyboard): it starts no
  // hold, and counts as pointing away. A non-finite spot is none; a time that is not finite or
  // goes back starts the hold over.
  DwellEvent Update(double t, const Eigen::Vector3d* spot, bool selectable = true);
  // The robot reached the goal: pointing away no longer cancels it (the user may look at the
  // keyboard or elsewhere).
  void GoalReached() { goal_pending_ = false; }

  bool has_goal() const { return goal_pending_; }
  const Eigen::Vector3d& goal() const { return goal_; }
  // 0..1 of the hold in progress (for drawing the dwell; 1 while the hold that gave the goal
  // goes on), 0 without one.
  double progress(double t) const;
  const DwellGoalParams& params() const { return params_; }

 private:
  DwellGoalParams params_;
  bool holding_ = false;       // a hold in progress
  bool emitted_ = false;       // this hold already gave its goal
  double hold_start_ = 0.0, last_seen_ = -1e9;
  Eigen::Vector3d anchor_ = Eigen::Vector3d::Zero(), sum_ = Eigen::Vector3d::Zero();
  int count_ = 0;
  bool goal_pending_ = false;  // accepted, not reached, not cancelled
  Eigen::Vector3d goal_ = Eigen::Vector3d::Zero();
  double away_since_ = -1.0;
  bool away_ = false;
  double last_t_ = -1e9;
};

}  // namespace marionette
