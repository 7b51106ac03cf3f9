#include "marionette/operator_input/scripted_pose_source.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace marionette {
namespace {

// Grid points this close to the last keyframe count as landing on it (rounding of n / rate).
constexpr double kTimeTolerance = 1e-9;

std::string Entry(int side, std::size_t k) {
  return std::string("keyframes.") + ToString(static_cast<InputSide>(side)) + "[" + std::to_string(k) + "]";
}

}  // namespace

ScriptedPoseSource::ScriptedPoseSource(ScriptedPoseSourceParams params) : params_(std::move(params)) {
  const double rate = params_.sample_rate_hz;
  if (!std::isfinite(rate) || rate <= 0.0) {
    throw std::invalid_argument("ScriptedPoseSource: sample_rate_hz is " + std::to_string(rate) +
                                ", expected a finite number > 0");
  }
  // Keyframes: finite, increasing in time, unit quaternions.
  for (int side = 0; side < kNumInputs; ++side) {
    std::vector<PoseKeyframe>& keyframes = params_.keyframes[side];
    for (std::size_t k = 0; k < keyframes.size(); ++k) {
      PoseKeyframe& frame = keyframes[k];
      if (!std::isfinite(frame.t))
        throw std::invalid_argument("ScriptedPoseSource: " + Entry(side, k) + ".t is not finite");
      if (k > 0 && !(frame.t > keyframes[k - 1].t)) {
        throw std::invalid_argument("ScriptedPoseSource: " + Entry(side, k) + ".t = " +
                                    std::to_string(frame.t) + ", expected > the previous keyframe's " +
                                    std::to_string(keyframes[k - 1].t));
      }
      if (!frame.p_OI.allFinite())
        throw std::invalid_argument("ScriptedPoseSource: " + Entry(side, k) + ".p_OI is not finite");
      const double norm = frame.q_OI.norm();
      if (!std::isfinite(norm) || norm < 1e-9)
        throw std::invalid_argument("ScriptedPoseSource: " + Entry(side, k) + ".q_OI is not a rotation");
      frame.q_OI.normalize();
    }
    // Samples on the grid t_0 + n / rate, plus the last keyframe when the grid misses it.
    if (keyframes.empty()) continue;
    const double span = keyframes.back().t - keyframes.front().t;
    std::size_t count = static_cast<std::size_t>(std::floor(span * rate + kTimeTolerance)) + 1;
    if (keyframes.front().t + static_cast<double>(count - 1) / rate < keyframes.back().t - kTimeTolerance)
      ++count;
    num_samples_[side] = count;
    end_time_ = std::max(end_time_, keyframes.back().t);
  }
  // Events: time-ordered, complete.
  for (std::size_t i = 0; i < params_.events.size(); ++i) {
    const OperatorEvent& event = params_.events[i];
    const std::string entry = "ScriptedPoseSource: events[" + std::to_string(i) + "]";
    if (!std::isfinite(event.t)) throw std::invalid_argument(entry + ".t is not finite");
    if (i > 0 && event.t < params_.events[i - 1].t) {
      throw std::invalid_argument(entry + ".t = " + std::to_string(event.t) +
                                  ", expected >= the previous event's " +
                                  std::to_string(params_.events[i - 1].t));
    }
    if (event.type == OperatorEventType::kSetControlPoint && event.control_point.empty())
      throw std::invalid_argument(entry + ": a control point event without a control_point name");
    end_time_ = std::max(end_time_, event.t);
  }
}

double ScriptedPoseSource::SampleTime(int side, std::size_t n) const {
  const std::vector<PoseKeyframe>& keyframes = params_.keyframes[side];
  return std::min(keyframes.front().t + static_cast<double>(n) / params_.sample_rate_hz,
                  keyframes.back().t);
}

RigidTransform ScriptedPoseSource::PoseAt(InputSide side, double t) const {
  const std::vector<PoseKeyframe>& keyframes = params_.keyframes[Index(side)];
  if (keyframes.empty()) {
    std::fprintf(stderr, "ScriptedPoseSource::PoseAt: side %s has no keyframes\n", ToString(side));
    std::abort();
  }
  // Segment k..k+1 holding t (clamped at both ends).
  RigidTransform X_OI;
  if (t <= keyframes.front().t || keyframes.size() == 1) {
    X_OI.translation = keyframes.front().p_OI;
    X_OI.rotation = keyframes.front().q_OI.toRotationMatrix();
    return X_OI;
  }
  if (t >= keyframes.back().t) {
    X_OI.translation = keyframes.back().p_OI;
    X_OI.rotation = keyframes.back().q_OI.toRotationMatrix();
    return X_OI;
  }
  const auto after = std::upper_bound(keyframes.begin(), keyframes.end(), t,
                                      [](double time, const PoseKeyframe& frame) { return time < frame.t; });
  const PoseKeyframe& a = *(after - 1);
  const PoseKeyframe& b = *after;
  // Linear position, spherical-linear orientation.
  const double s = (t - a.t) / (b.t - a.t);
  X_OI.translation = a.p_OI + s * (b.p_OI - a.p_OI);
  X_OI.rotation = a.q_OI.slerp(s, b.q_OI).toRotationMatrix();
  return X_OI;
}

bool ScriptedPoseSource::Poll(double now, std::vector<WristPoseSample>* samples,
                              std::vector<OperatorEvent>* events) {
  bool remaining = false;
  for (int side = 0; side < kNumInputs; ++side) {
    // This side's grid samples due by now.
    std::size_t& n = next_sample_[side];
    while (n < num_samples_[side] && SampleTime(side, n) <= now) {
      WristPoseSample sample;
      sample.t = SampleTime(side, n);
      sample.side = static_cast<InputSide>(side);
      sample.X_OI = PoseAt(sample.side, sample.t);
      samples->push_back(sample);
      ++n;
    }
    remaining = remaining || n < num_samples_[side];
  }
  while (next_event_ < params_.events.size() && params_.events[next_event_].t <= now)
    events->push_back(params_.events[next_event_++]);
  return remaining || next_event_ < params_.events.size();
}

void ScriptedPoseSource::Rewind() {
  next_sample_.fill(0);
  next_event_ = 0;
}

}  // namespace marionette
