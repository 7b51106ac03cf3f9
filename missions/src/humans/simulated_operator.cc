#include "marionette/missions/simulated_operator.h"

#include <cmath>

namespace marionette {

SimulatedOperator::SimulatedOperator(const OperatorModelParams& params, std::uint64_t seed)
    : params_(params), rng_(seed) {
  std::uniform_real_distribution<double> phase(0.0, 2 * M_PI);
  // Wrists at chest height in front of the body, left and right.
  wrist_[0].rest_O = Eigen::Vector3d(0.35, 0.2, 1.15);
  wrist_[1].rest_O = Eigen::Vector3d(0.35, -0.2, 1.15);
  for (Wrist& w : wrist_) w.tremor_phase = phase(rng_);
  sent_samples_.reserve(100000);
}

void SimulatedOperator::Observe(double now, InputSide side, const OperatorView& view) {
  auto& views = views_[Index(side)];
  views.emplace_back(now, view);
  // Keep a little more than the delay.
  while (views.size() > 2 && views[1].first < now - params_.reaction_delay_s - 0.05) views.pop_front();
}

const OperatorView* SimulatedOperator::DelayedView(int side, double now) const {
  const auto& views = views_[side];
  const OperatorView* seen = nullptr;
  for (const auto& [t, view] : views) {
    if (t <= now - params_.reaction_delay_s) seen = &view;
    else break;
  }
  // After a control-point switch the operator first has to see the new point.
  if (seen && views.size() && wrist_[side].switched_at >= 0 && now - params_.reaction_delay_s < wrist_[side].switched_at)
    return nullptr;
  return seen;
}

Eigen::Vector3d SimulatedOperator::DesiredDisplacement(int side, const OperatorView& view) const {
  const WristGoal& goal = goals_[side];
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  if (goal.kind == WristGoal::Kind::kPoint) {
    const Eigen::Vector3d e_W = (goal.target_W - view.point_W).cwiseProduct(goal.mask);
    r = goal.gain * (view.R_WB.transpose() * e_W);  // the operator pulls in the robot's frame
  } else if (goal.kind == WristGoal::Kind::kYaw) {
    r.y() = goal.gain * std::remainder(goal.target_yaw - view.base_yaw, 2 * M_PI);
  }
  const double norm = r.norm();
  if (norm > 1e-9 && norm < goal.min_pull_m) r *= goal.min_pull_m / norm;
  if (norm > params_.max_reach_m) r *= params_.max_reach_m / norm;
  return r;
}

double SimulatedOperator::PerceivedError(InputSide side) const {
  const OperatorView* view = DelayedView(Index(side), now_);
  if (!view) return std::numeric_limits<double>::infinity();
  const WristGoal& goal = goals_[Index(side)];
  if (goal.kind == WristGoal::Kind::kPoint) return (goal.target_W - view->point_W).cwiseProduct(goal.mask).norm();
  if (goal.kind == WristGoal::Kind::kYaw) return std::abs(std::remainder(goal.target_yaw - view->base_yaw, 2 * M_PI));
  return 0.0;
}

bool SimulatedOperator::Poll(double now, std::vector<WristPoseSample>* samples, std::vector<OperatorEvent>* events) {
  now_ = now;
  // Actions, one at a time.
  if (!queued_.empty() && now >= next_event_t_) {
    OperatorEvent e = queued_.front();
    queued_.pop_front();
    e.t = now;
    // Events that re-reference the rope: the wrist's current position becomes its rest.
    if (e.type == OperatorEventType::kActivate || e.type == OperatorEventType::kResetReference ||
        e.type == OperatorEventType::kSetControlPoint) {
      Wrist& w = wrist_[Index(e.side)];
      w.rest_O += w.r;
      w.r.setZero();
      if (e.type == OperatorEventType::kSetControlPoint) w.switched_at = now;
    }
    events->push_back(e);
    sent_events_.push_back(e);
    next_event_t_ = now + params_.event_spacing_s;
  }
  // Tracker samples at 100 Hz.
  std::normal_distribution<double> noise(0.0, 0.3 * params_.tremor_amplitude_m);
  while (next_sample_t_ <= now) {
    const double t = next_sample_t_;
    next_sample_t_ += params_.sample_period_s;
    for (int s = 0; s < kNumInputs; ++s) {
      Wrist& w = wrist_[s];
      // The wrist keeps still while the operator still has actions to do for it (switching a
      // control point, toggling a feature): a person does one thing at a time.
      bool acting = false;
      for (const OperatorEvent& e : queued_) acting |= Index(e.side) == s;
      const OperatorView* view = DelayedView(s, t);
      const Eigen::Vector3d target = acting ? w.r : view ? DesiredDisplacement(s, *view) : Eigen::Vector3d::Zero();
      // Limited wrist speed.
      Eigen::Vector3d step = target - w.r;
      const double max_step = params_.max_wrist_speed * params_.sample_period_s;
      if (step.norm() > max_step) step *= max_step / step.norm();
      w.r += step;
      // Physiological tremor (a few mm at ~8 Hz) plus sensor noise.
      const double a = params_.tremor_amplitude_m;
      const double phase = 2 * M_PI * params_.tremor_frequency_hz * t + w.tremor_phase;
      const Eigen::Vector3d tremor(a * std::sin(phase), a * std::sin(1.3 * phase + 1.0), 0.7 * a * std::sin(0.8 * phase + 2.0));
      WristPoseSample sample;
      sample.t = t;
      sample.side = static_cast<InputSide>(s);
      sample.X_OI.translation = w.rest_O + w.r + tremor + Eigen::Vector3d(noise(rng_), noise(rng_), noise(rng_));
      samples->push_back(sample);
      sent_samples_.push_back(sample);
    }
  }
  return true;
}

}  // namespace marionette
