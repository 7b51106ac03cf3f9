#include "marionette_fw/feedback.h"

#include <cmath>

namespace marionette_fw {

void VibrationPlayer::Start(Pattern pattern, std::uint32_t now_ms) {
  pattern_ = pattern;
  start_ms_ = now_ms;
}

bool VibrationPlayer::MotorOn(std::uint32_t now_ms) {
  if (pattern_ == Pattern::kNone) return false;
  const std::uint32_t t = now_ms - start_ms_;
  int pulses = 1;
  std::uint32_t on = timing_.short_on_ms, gap = timing_.short_gap_ms;
  if (pattern_ == Pattern::kDisengaged) pulses = 2;
  if (pattern_ == Pattern::kAlert) { pulses = 3; on = timing_.long_on_ms; gap = timing_.long_gap_ms; }
  const std::uint32_t period = on + gap;
  if (t >= pulses * period - gap) {  // the last pulse has ended
    pattern_ = Pattern::kNone;
    return false;
  }
  return t % period < on;
}

bool ValidCalibration(const BeltCalibration& c) {
  auto angle = [](float a) { return std::isfinite(a) && a >= 0.0f && a <= 180.0f; };
  return angle(c.loose_deg) && angle(c.max_deg) && std::abs(c.max_deg - c.loose_deg) >= 1.0f &&
         std::isfinite(c.max_speed_deg_s) && c.max_speed_deg_s >= 0.0f;
}

float SqueezeServo::Update(float squeeze, std::uint32_t now_ms) {
  float s = std::isfinite(squeeze) ? squeeze : 0.0f;
  s = s < 0.0f ? 0.0f : s > 1.0f ? 1.0f : s;
  const float target = calibration_.loose_deg + s * (calibration_.max_deg - calibration_.loose_deg);
  if (calibration_.max_speed_deg_s <= 0.0f) {
    angle_ = target;
  } else if (started_) {  // the first call starts from the loose belt
    const float step = calibration_.max_speed_deg_s * static_cast<float>(now_ms - last_ms_) * 1e-3f;
    const float e = target - angle_;
    angle_ += e > step ? step : e < -step ? -step : e;
  }
  started_ = true;
  last_ms_ = now_ms;
  return angle_;
}

bool Debouncer::Update(bool raw, std::uint32_t now_ms) {
  if (raw != candidate_) {
    candidate_ = raw;
    since_ms_ = now_ms;
  }
  if (candidate_ != state_ && static_cast<std::uint32_t>(now_ms - since_ms_) >= stable_ms_) state_ = candidate_;
  return state_;
}

}  // namespace marionette_fw
