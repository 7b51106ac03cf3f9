#pragma once
// When a simulation step is due in wall time so that simulation time advances at
// `factor` simulation seconds per wall second:
//   t_due = t_wall,0 + (t_sim - t_sim,0) / factor,
// counted from an anchor (t_wall,0, t_sim,0) set at the first step, after Restart(), when the
// factor changes, when simulation time goes backwards (a reset), and when the simulation has
// fallen more than max_lag_s behind (it then continues at the factor from where it is, instead
// of racing to catch up; SetMaxLag). factor 0 = no pacing (every step is due at once).
// Pure computation on the times it is given (no clock reads, no sleeps); not thread-safe.

#include <chrono>

namespace marionette {

class RealTimePacer {
 public:
  using Clock = std::chrono::steady_clock;

  explicit RealTimePacer(double max_lag_s = 0.1) : max_lag_s_(max_lag_s) {}

  // Precondition: factor >= 0 and finite (checked by the caller).
  void SetFactor(double factor) {
    factor_ = factor;
    anchored_ = false;
  }
  double factor() const { return factor_; }

  // How far behind the simulation may fall and still catch up; more than the longest pause
  // between steps (e.g. a slow frame) so that such pauses are made up for.
  void SetMaxLag(double max_lag_s) { max_lag_s_ = max_lag_s; }

  // Forgets the anchor, e.g. after a pause: the next step is due at once.
  void Restart() { anchored_ = false; }

  // Wall time at which simulation time `sim_time_s` is due; `now` when it is due already.
  Clock::time_point DueTime(double sim_time_s, Clock::time_point now) {
    if (factor_ <= 0.0) return now;
    if (!anchored_ || sim_time_s < sim_anchor_s_) {
      Anchor(sim_time_s, now);
      return now;
    }
    const auto due = wall_anchor_ + Seconds((sim_time_s - sim_anchor_s_) / factor_);
    if (due < now - Seconds(max_lag_s_)) {
      Anchor(sim_time_s, now);
      return now;
    }
    return due < now ? now : due;
  }

 private:
  static Clock::duration Seconds(double seconds) {
    return std::chrono::round<Clock::duration>(std::chrono::duration<double>(seconds));
  }

  void Anchor(double sim_time_s, Clock::time_point now) {
    anchored_ = true;
    sim_anchor_s_ = sim_time_s;
    wall_anchor_ = now;
  }

  double max_lag_s_;
  double factor_ = 1.0;
  bool anchored_ = false;
  double sim_anchor_s_ = 0.0;
  Clock::time_point wall_anchor_{};
};

}  // namespace marionette
