#include "marionette_fw/haptic_board.h"

namespace marionette_fw {

HapticBoard::HapticBoard(const HapticBoardConfig& config)
    : config_(config),
      gate_(config.link_timeout_ms),
      forearm_vibration_(config.patterns),
      finger_vibration_(config.patterns),
      forearm_servo_(config.forearm),
      finger_servo_(config.finger),
      b1_(config.debounce_ms),
      b2_(config.debounce_ms) {}

bool HapticBoard::link_up(std::uint32_t now_ms) const {
  return heard_ && static_cast<std::uint32_t>(now_ms - last_command_ms_) <= config_.link_timeout_ms;
}

ParseStatus HapticBoard::OnDatagram(const char* data, std::size_t length, std::uint32_t now_ms) {
  CommandMessage m;
  const ParseStatus status = ParseCommand(data, length, &m);
  if (status != ParseStatus::kOk) {
    counters_.Count(status);
    return status;
  }
  if (m.arm != config_.arm) {
    ++counters_.wrong_arm;
    return ParseStatus::kBadField;
  }
  if (!gate_.Accept(m.seq, now_ms)) {
    ++counters_.replayed;
    return ParseStatus::kOutOfRange;
  }
  ++counters_.accepted;
  heard_ = true;
  last_command_ms_ = now_ms;
  squeeze_forearm_ = static_cast<float>(m.squeeze_forearm);
  squeeze_finger_ = static_cast<float>(m.squeeze_finger);
  for (int k = 0; k < m.num_vibrations; ++k)
    (m.vibrations[k].place == Place::kForearm ? forearm_vibration_ : finger_vibration_).Start(m.vibrations[k].pattern, now_ms);
  return ParseStatus::kOk;
}

std::size_t HapticBoard::Step(std::uint32_t now_ms, bool raw_b1, bool raw_b2, float battery, BoardOutputs* out,
                              char* tx, std::size_t tx_capacity) {
  out->link_up = link_up(now_ms);
  if (!out->link_up) {  // lost: loose belts, no buzzing
    squeeze_forearm_ = squeeze_finger_ = 0.0f;
    forearm_vibration_.Stop();
    finger_vibration_.Stop();
  }
  out->forearm_deg = forearm_servo_.Update(squeeze_forearm_, now_ms);
  out->finger_deg = finger_servo_.Update(squeeze_finger_, now_ms);
  out->forearm_motor = forearm_vibration_.MotorOn(now_ms);
  out->finger_motor = finger_vibration_.MotorOn(now_ms);
  const bool b1 = b1_.Update(raw_b1, now_ms), b2 = b2_.Update(raw_b2, now_ms);
  const bool changed = b1 != last_b1_ || b2 != last_b2_;
  const bool heartbeat = !sent_ || static_cast<std::uint32_t>(now_ms - last_sent_ms_) >= config_.heartbeat_ms;
  if (!(changed || heartbeat) || tx == nullptr) return 0;
  DeviceMessage m;
  m.arm = config_.arm;
  m.seq = ++seq_;
  m.buttons[0] = b1;
  m.buttons[1] = b2;
  m.has_battery = battery >= 0.0f && battery <= 1.0f;
  m.battery = m.has_battery ? battery : 0.0;
  const std::size_t n = BuildDeviceMessage(m, tx, tx_capacity);
  if (n == 0) return 0;
  sent_ = true;
  last_sent_ms_ = now_ms;
  last_b1_ = b1;
  last_b2_ = b2;
  return n;
}

}  // namespace marionette_fw
