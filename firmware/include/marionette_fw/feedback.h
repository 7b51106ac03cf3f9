#pragma once
// The board's actuators and buttons: vibration pattern timing, squeeze -> servo angle with the
// user's calibration, button debouncing. Times are a wrapping millisecond clock (millis()).

#include <cstdint>

#include "marionette_fw/protocol.h"

namespace marionette_fw {

// Vibration pattern timings (ms). engaged: one short pulse; disengaged: two short pulses;
// alert: three long pulses.
struct PatternTiming {
  std::uint16_t short_on_ms = 120, short_gap_ms = 120;
  std::uint16_t long_on_ms = 400, long_gap_ms = 150;
};

// Plays one pattern at a time on one vibration motor; a new pattern restarts it.
class VibrationPlayer {
 public:
  explicit VibrationPlayer(PatternTiming timing = {}) : timing_(timing) {}
  void Start(Pattern pattern, std::uint32_t now_ms);
  void Stop() { pattern_ = Pattern::kNone; }
  // Whether the motor is on at `now_ms`; the pattern ends by itself.
  bool MotorOn(std::uint32_t now_ms);
  bool playing() const { return pattern_ != Pattern::kNone; }

 private:
  PatternTiming timing_;
  Pattern pattern_ = Pattern::kNone;
  std::uint32_t start_ms_ = 0;
};

// One belt's calibration: the servo angle with the belt loose (squeeze 0) and at the user's
// largest comfortable squeeze (squeeze 1), degrees; the angle may fall in either direction.
struct BeltCalibration {
  float loose_deg = 10.0f;
  float max_deg = 150.0f;
  // Limits the servo's slew, degrees/s (0 = unlimited): a belt never snaps shut.
  float max_speed_deg_s = 600.0f;
};

// True when the calibration is usable: finite angles in [0, 180], distinct, speed >= 0.
bool ValidCalibration(const BeltCalibration& calibration);

// Squeeze in [0, 1] (clamped; NaN = loose) -> the servo angle, slew-limited.
class SqueezeServo {
 public:
  explicit SqueezeServo(BeltCalibration calibration = {}) : calibration_(calibration), angle_(calibration.loose_deg) {}
  float Update(float squeeze, std::uint32_t now_ms);
  float angle_deg() const { return angle_; }
  const BeltCalibration& calibration() const { return calibration_; }

 private:
  BeltCalibration calibration_;
  float angle_;
  bool started_ = false;
  std::uint32_t last_ms_ = 0;
};

// A push button read raw each loop; the state changes only once the raw reading has been the
// same for `stable_ms`.
class Debouncer {
 public:
  explicit Debouncer(std::uint16_t stable_ms = 20) : stable_ms_(stable_ms) {}
  // Returns the debounced state.
  bool Update(bool raw, std::uint32_t now_ms);
  bool state() const { return state_; }

 private:
  std::uint16_t stable_ms_;
  bool state_ = false, candidate_ = false;
  std::uint32_t since_ms_ = 0;
};

}  // namespace marionette_fw
