#pragma once
// HapticBoard: the logic of one arm's wearable board (an ESP32 driving the forearm band and the
// ring: two squeeze servos, two vibration motors, two ring buttons), free of any OS or hardware
// call so that it runs unchanged on the board and in host tests. The sketch
// (firmware/sketch/marionette_haptics/) feeds it datagrams, the clock and the button pins, and
// writes its outputs to the servos, the motors and the UDP socket.
//
// Safety: with no valid command for `link_timeout_ms` the belts go loose and the motors stop;
// invalid, replayed and other-arm datagrams change nothing (they are counted).

#include <cstddef>
#include <cstdint>

#include "marionette_fw/feedback.h"
#include "marionette_fw/protocol.h"

namespace marionette_fw {

struct HapticBoardConfig {
  Arm arm = Arm::kRight;
  BeltCalibration forearm, finger;
  PatternTiming patterns;
  std::uint16_t debounce_ms = 20;
  std::uint16_t heartbeat_ms = 100;      // device message period without button changes (10 Hz)
  std::uint16_t link_timeout_ms = 500;   // no valid command this long: loose and quiet
};

struct BoardOutputs {
  float forearm_deg = 0.0f, finger_deg = 0.0f;  // servo angles
  bool forearm_motor = false, finger_motor = false;
  bool link_up = false;
};

class HapticBoard {
 public:
  explicit HapticBoard(const HapticBoardConfig& config);

  // One received datagram. Returns why it was dropped (kOk: applied).
  ParseStatus OnDatagram(const char* data, std::size_t length, std::uint32_t now_ms);

  // One loop: raw button pins (true = pressed), battery in [0, 1] (< 0: no gauge). Fills
  // `outputs`; when a device message is due (a debounced button changed, or the heartbeat),
  // writes it into `tx` and returns its length, else 0.
  std::size_t Step(std::uint32_t now_ms, bool raw_b1, bool raw_b2, float battery, BoardOutputs* outputs, char* tx,
                   std::size_t tx_capacity);

  const LinkCounters& counters() const { return counters_; }
  // The last accepted command's squeeze (0 once the link is lost).
  float squeeze_forearm() const { return squeeze_forearm_; }
  float squeeze_finger() const { return squeeze_finger_; }
  bool link_up(std::uint32_t now_ms) const;

 private:
  HapticBoardConfig config_;
  SeqGate gate_;
  LinkCounters counters_;
  VibrationPlayer forearm_vibration_, finger_vibration_;
  SqueezeServo forearm_servo_, finger_servo_;
  Debouncer b1_, b2_;
  float squeeze_forearm_ = 0.0f, squeeze_finger_ = 0.0f;
  bool heard_ = false;
  std::uint32_t last_command_ms_ = 0;
  bool sent_ = false, last_b1_ = false, last_b2_ = false;
  std::uint32_t last_sent_ms_ = 0, seq_ = 0;
};

}  // namespace marionette_fw
