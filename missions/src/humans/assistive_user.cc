#include "assistive_user.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace marionette {
namespace {

// After they turn the head away from a button the robot goes on this long: the spot takes about
// 0.35 s to leave the button (a minimum-jerk turn), then a camera frame and its latency.
constexpr double kLeaveButton_s = 0.45;

double Wrap(double a, double period) {
  a = std::fmod(a + 0.5 * period, period);
  if (a < 0) a += period;
  return a - 0.5 * period;
}

}  // namespace

AssistiveUserHabits AssistiveUserHabits::ForUser(int user, std::uint64_t seed) {
  // Profiles: 1 steady and precise, 2 quick and less careful, 3 slow with more tremor, 4 the most
  // tremor and the slowest reactions. 2 and 3 carry objects by pointing (as in the thesis).
  struct Profile {
    double tremor, sweep, offset, reaction, tolerance, yaw_tolerance;
    bool pointing;
    double wrong, away;
  };
  static const std::array<Profile, 4> profiles = {{
      {1.2e-3, 0.50, 0.005, 0.30, 0.008, 0.10, false, 0.05, 0.15},
      {1.8e-3, 0.65, 0.008, 0.35, 0.011, 0.15, true, 0.12, 0.25},
      {2.2e-3, 0.40, 0.010, 0.45, 0.010, 0.14, true, 0.15, 0.20},
      {2.8e-3, 0.35, 0.012, 0.50, 0.012, 0.16, false, 0.20, 0.30},
  }};
  if (user < 1 || user > 4) throw std::invalid_argument("--user " + std::to_string(user) + ": expected 1, 2, 3 or 4");
  const Profile& p = profiles[user - 1];
  std::mt19937_64 rng(seed * 2654435761u + user);
  std::uniform_real_distribution<double> around(0.85, 1.15);
  AssistiveUserHabits h;
  h.user = user;
  h.tremor_rms_rad = p.tremor * around(rng);
  h.sweep_speed_m_s = p.sweep * around(rng);
  h.aim_offset_m = p.offset * around(rng);
  h.reaction_s = p.reaction * around(rng);
  h.position_tolerance_m = p.tolerance * around(rng);
  h.yaw_tolerance_rad = p.yaw_tolerance * around(rng);
  h.transport_by_pointing = p.pointing;
  h.wrong_glance_probability = p.wrong;
  h.look_away_probability = p.away;
  return h;
}

AssistiveUser::AssistiveUser(AssistiveRig* rig, const AssistiveUserHabits& habits, std::uint64_t seed)
    : rig_(rig), habits_(habits), rng_(seed * 48271 + 17) {
  lap_W_ = rig_->laser().params().hand_W + Eigen::Vector3d(0.0, 0.15, -0.85);  // the knees: out of the camera's view
}

double AssistiveUser::thinking_s() const { return 0.4 + 1.5 * habits_.reaction_s; }

void AssistiveUser::Log(const std::string& what) {
  char t[32];
  std::snprintf(t, sizeof t, "%.2f ", rig_->time());
  log_.push_back(t + what);
}

void AssistiveUser::LookAt(const Eigen::Vector3d& p_W) {
  std::normal_distribution<double> n(0.0, habits_.aim_offset_m);
  rig_->laser().AimAt(rig_->time(), p_W + Eigen::Vector3d(n(rng_), n(rng_), 0.0));
}

void AssistiveUser::Rest(double seconds) {
  Log("rest");
  rig_->laser().AimAt(rig_->time(), lap_W_);
  rig_->RunUntil(seconds, {});
}

void AssistiveUser::MaybeLookAway() {
  if (std::uniform_real_distribution<double>(0, 1)(rng_) < habits_.look_away_probability)
    Rest(std::uniform_real_distribution<double>(1.0, 3.0)(rng_));
  else
    Rest(thinking_s());
}

Eigen::Vector3d AssistiveUser::ButtonCentre(const std::string& name) const {
  const PaperKeyboardParams& k = rig_->config().keyboard;
  for (const KeyboardButton& b : k.buttons)
    if (b.name == name) return k.X_WK * Eigen::Vector3d(b.centre_K.x(), b.centre_K.y(), 0.0005);
  throw std::invalid_argument("AssistiveUser: the keyboard has no button '" + name + "'");
}

bool AssistiveUser::PointAt(const Eigen::Vector3d& target_W, double timeout_s) {
  for (int attempt = 0; attempt < 2; ++attempt) {
    Log("point at " + std::to_string(target_W.x()).substr(0, 6) + ", " + std::to_string(target_W.y()).substr(0, 6));
    LookAt(target_W);
    const Eigen::Vector3d start = rig_->TipPosition();
    Eigen::Vector3d last = start;
    double still_since = -1.0, next_look = rig_->time() + 0.1;
    bool moved = false;
    const bool arrived = rig_->RunUntil(timeout_s, [&] {
      if (rig_->time() < next_look) return false;
      next_look += 0.1;
      const Eigen::Vector3d p = rig_->TipPosition();
      moved = moved || (p - start).norm() > 0.03;
      const bool still = (p - last).norm() < 0.0005;  // under 5 mm/s
      last = p;
      if (!moved || !still) {
        still_since = -1.0;
        return false;
      }
      if (still_since < 0) still_since = rig_->time();
      return rig_->time() - still_since >= 0.5;
    });
    if (arrived) return true;
    Rest(1.5);  // nothing happened: look away, then try once more
  }
  return false;
}

bool AssistiveUser::Hold(const std::string& button, const std::function<bool()>& done, double timeout_s) {
  // A glance at a neighbouring button first, now and then (too short to press it).
  if (std::uniform_real_distribution<double>(0, 1)(rng_) < habits_.wrong_glance_probability) {
    const Eigen::Vector3d wrong = ButtonCentre(button) + Eigen::Vector3d(0.105, 0.0, 0.0) *
                                                            (ButtonCentre(button).x() > rig_->config().keyboard.X_WK.translation().x() ? -1 : 1);
    Log("glance next to " + button);
    LookAt(wrong);
    rig_->RunUntil(0.25 + 0.35 * std::uniform_real_distribution<double>(0, 1)(rng_), {});
  }
  Log("look at " + button);
  LookAt(ButtonCentre(button));
  const bool ok = rig_->RunUntil(timeout_s, done);
  if (!ok) Log("gave up on " + button);
  if (ok) rig_->RunUntil(habits_.reaction_s, {});  // they see it, then turn the head
  return ok;
}

bool AssistiveUser::Gripper(bool open) {
  const double start = rig_->GripperOpening();
  double last = start, stable_since = -1.0, next_look = rig_->time() + 0.1;
  const bool ok = Hold(open ? "open" : "close", [&] {
    if (rig_->time() < next_look) return false;
    next_look += 0.1;
    const double o = rig_->GripperOpening();
    const bool changed = open ? o > start + 0.2 || o > 0.8 : o < start - 0.05;
    const bool stable = std::abs(o - last) < 0.005;
    last = o;
    if (!changed || !stable) {
      stable_since = -1.0;
      return false;
    }
    if (stable_since < 0) stable_since = rig_->time();
    return rig_->time() - stable_since >= 0.3;
  }, 8.0);
  Rest(thinking_s());
  return ok;
}

bool AssistiveUser::Drive(const std::string& plus, const std::string& minus, const std::function<double()>& error,
                          double tolerance, double speed, const std::function<bool()>& watch) {
  std::uniform_real_distribution<double> judgement(0.8, 1.2);
  const double press_s = rig_->config().keyboard.press_s;
  // The smallest step a press makes: they leave as soon as it has pressed (counting the second).
  const double min_step = speed * (0.08 + kLeaveButton_s);
  for (int attempt = 0; attempt < 8; ++attempt) {
    if (watch && !watch()) {
      Log("it is not in the gripper any more");
      return false;
    }
    const double e = error();
    if (std::abs(e) <= std::max(tolerance, 0.6 * min_step)) return true;
    const double sign = e > 0 ? 1.0 : -1.0;
    const std::string& button = sign > 0 ? plus : minus;
    // They stop looking at the button when what is left will pass while they react and turn.
    const double lead = speed * (habits_.reaction_s + kLeaveButton_s) * judgement(rng_);
    if (std::abs(e) > lead + min_step) {
      const double timeout = std::abs(e) / speed + press_s + 4.0;
      // They also give up when what they watch does not come closer (it is not moving with the
      // gripper: the object slipped out, something blocks it).
      double best = std::abs(e), best_at = rig_->time() + press_s + 1.0;
      bool stalled = false;
      Hold(button, [&] {
        const double now = sign * error();
        if (now < best - 0.2 * speed) best = now, best_at = rig_->time();
        stalled = rig_->time() - best_at > 2.5 || (watch && !watch());
        return now <= lead || stalled;
      }, timeout);
      if (stalled) {
        Log("it does not follow " + button);
        Rest(thinking_s());
        return false;
      }
    } else {
      // A short tap: look until the press has taken and a little more, then turn away.
      const double extra = std::max(0.08, std::abs(e) / speed - kLeaveButton_s) * judgement(rng_);
      Log("tap " + button);
      LookAt(ButtonCentre(button));
      const double until = rig_->laser().sweep_end_s() + press_s + extra;
      rig_->RunUntil(std::max(0.0, until - rig_->time()), {});
    }
    Rest(thinking_s());
  }
  return std::abs(error()) <= std::max(tolerance, 0.6 * min_step);
}

bool AssistiveUser::AlignYaw(double yaw, double period) {
  // "+yaw" turns the gripper about its own axis, which points down: clockwise seen from above.
  return Drive("-yaw", "+yaw", [&] { return Wrap(yaw - rig_->TipYaw(), period); }, habits_.yaw_tolerance_rad,
               rig_->config().keyboard.yaw_speed);
}

bool AssistiveUser::CentreOver(const Eigen::Vector2d& xy, const std::function<Eigen::Vector3d()>& point,
                               const std::function<bool()>& watch) {
  const double v = rig_->config().keyboard.linear_speed, tol = habits_.position_tolerance_m;
  const auto at = [&] { return point ? point() : rig_->TipPosition(); };
  for (int round = 0; round < 2; ++round) {
    const bool x = Drive("+x", "-x", [&] { return xy.x() - at().x(); }, tol, v, watch);
    if (watch && !watch()) return false;
    const bool y = Drive("+y", "-y", [&] { return xy.y() - at().y(); }, tol, v, watch);
    if (watch && !watch()) return false;
    if (x && y && (at().head<2>() - xy).cwiseAbs().maxCoeff() <= std::max(tol, 0.6 * v * 0.53)) return true;
  }
  return false;
}

bool AssistiveUser::MoveTipTo(double z, double tolerance_m, const std::function<bool()>& watch) {
  return Drive("+z", "-z", [&] { return z - rig_->TipPosition().z(); }, tolerance_m, rig_->config().keyboard.linear_speed, watch);
}

}  // namespace marionette
