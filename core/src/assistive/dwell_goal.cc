#include "marionette/core/assistive/dwell_goal.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace marionette {

void ValidateDwellGoalParams(const DwellGoalParams& p) {
  auto positive = [](double v, const char* name) {
    if (!std::isfinite(v) || v <= 0.0)
      throw std::invalid_argument(std::string("dwell.") + name + ": expected a positive number, got " + std::to_string(v));
  };
  positive(p.dwell_s, "dwell_s");
  positive(p.radius_m, "radius_m");
  positive(p.cancel_after_s, "cancel_after_s");
  positive(p.lost_after_s, "lost_after_s");
}

DwellGoalSelector::DwellGoalSelector(const DwellGoalParams& params) : params_(params) {
  ValidateDwellGoalParams(params_);
}

double DwellGoalSelector::progress(double t) const {
  if (!holding_) return 0.0;
  if (emitted_) return 1.0;
  return std::clamp((t - hold_start_) / params_.dwell_s, 0.0, 1.0);
}

DwellEvent DwellGoalSelector::Update(double t, const Eigen::Vector3d* spot, bool selectable) {
  DwellEvent event;
  if (!std::isfinite(t) || t < last_t_) holding_ = false;  // a clock we cannot trust
  if (!std::isfinite(t)) return event;
  last_t_ = t;
  if (spot == nullptr || !spot->allFinite()) {
    if (holding_ && t - last_seen_ >= params_.lost_after_s) holding_ = false;
    away_ = false;  // a lost spot is not pointing away: the count starts again when it is back
    return event;
  }
  last_seen_ = t;
  if (!selectable) holding_ = false;
  // A hold: every sample within radius_m of where it began.
  if (selectable && (!holding_ || (*spot - anchor_).norm() > params_.radius_m)) {
    holding_ = true;
    emitted_ = false;
    hold_start_ = t;
    anchor_ = *spot;
    sum_.setZero();
    count_ = 0;
  }
  if (holding_) {
    sum_ += *spot;
    ++count_;
  }
  if (holding_ && !emitted_ && t - hold_start_ >= params_.dwell_s) {
    emitted_ = true;
    goal_ = sum_ / count_;
    goal_pending_ = true;
    away_ = false;
    event.type = DwellEventType::kGoal;
    event.goal = goal_;
    return event;
  }
  // Pointing away from a goal the robot is still going to (the hold that gave it, going on,
  // is not away even where it drifts past radius_m from the mean).
  if (goal_pending_) {
    const bool at_goal = selectable && ((holding_ && emitted_) || (*spot - goal_).norm() <= params_.radius_m);
    if (at_goal) {
      away_ = false;
    } else {
      if (!away_) {
        away_ = true;
        away_since_ = t;
      }
      if (t - away_since_ >= params_.cancel_after_s) {
        goal_pending_ = false;
        away_ = false;
        event.type = DwellEventType::kCancel;
      }
    }
  }
  return event;
}

}  // namespace marionette
