#include "marionette/haptics/haptic_link.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace marionette {
namespace {

namespace fw = marionette_fw;

fw::Pattern ToWire(HapticPattern p) {
  switch (p) {
    case HapticPattern::kEngaged: return fw::Pattern::kEngaged;
    case HapticPattern::kDisengaged: return fw::Pattern::kDisengaged;
    case HapticPattern::kAlert: return fw::Pattern::kAlert;
    default: return fw::Pattern::kNone;
  }
}

std::uint32_t Millis(double t) { return static_cast<std::uint32_t>(static_cast<std::int64_t>(std::floor(t * 1000.0))); }

}  // namespace

UdpEndpoint ParseHapticsTarget(const std::string& text, const std::string& what) {
  if (text.rfind("udp:", 0) != 0)
    throw std::invalid_argument(what + " '" + text + "': expected udp:HOST:PORT (the board's address)");
  return ParseUdpEndpoint(text.substr(4), what);
}

HapticLink::HapticLink(const HapticLinkParams& params) : params_(params), socket_("0.0.0.0", 0) {
  if (!(params.lost_after_s > 0 && params.lost_after_s <= 60))
    throw std::invalid_argument("haptic link: lost_after_s must be in (0, 60] s");
  for (int arm = 0; arm < 2; ++arm) gates_[arm] = fw::SeqGate(static_cast<std::uint32_t>(params.lost_after_s * 1000));
}

void HapticLink::Send(double t, const HapticOutputs& out) {
  for (int arm = 0; arm < 2; ++arm) {
    if (!params_.board[arm]) continue;
    fw::CommandMessage m;
    m.arm = arm == 0 ? fw::Arm::kLeft : fw::Arm::kRight;
    m.seq = ++seq_[arm];
    m.t = std::max(0.0, t);
    m.squeeze_forearm = std::isfinite(out.squeeze[arm][0]) ? std::clamp(out.squeeze[arm][0], 0.0, 1.0) : 0.0;
    m.squeeze_finger = std::isfinite(out.squeeze[arm][1]) ? std::clamp(out.squeeze[arm][1], 0.0, 1.0) : 0.0;
    for (int place = 0; place < 2; ++place)
      if (out.vibrate[arm][place] != HapticPattern::kNone)
        m.vibrations[m.num_vibrations++] = {place == 0 ? fw::Place::kForearm : fw::Place::kFinger,
                                            ToWire(out.vibrate[arm][place])};
    char buffer[fw::kMaxDatagram];
    const std::size_t n = fw::BuildCommand(m, buffer, sizeof buffer);
    if (n > 0 && socket_.SendTo(*params_.board[arm], buffer, n)) ++status_[arm].sent;
  }
}

void HapticLink::Poll(double now) {
  char buffer[fw::kMaxDatagram + 1];
  for (int k = 0; k < params_.max_datagrams_per_poll; ++k) {
    std::size_t n = 0;
    UdpEndpoint from;
    if (!socket_.Receive(buffer, sizeof buffer, &n, &from)) break;
    fw::DeviceMessage m;
    const fw::ParseStatus status = n > fw::kMaxDatagram ? fw::ParseStatus::kBadJson : fw::ParseDeviceMessage(buffer, n, &m);
    // A datagram that does not even name its arm is counted on the arm whose board sent it
    // (or the left one's counters when neither board lives there).
    int arm = status == fw::ParseStatus::kOk ? (m.arm == fw::Arm::kLeft ? 0 : 1)
                                             : (params_.board[1] && *params_.board[1] == from ? 1 : 0);
    if (status != fw::ParseStatus::kOk) {
      status_[arm].received.Count(status);
      continue;
    }
    if (!params_.board[arm]) {  // a board for an arm this run has none for
      ++status_[arm].received.wrong_arm;
      continue;
    }
    if (!gates_[arm].Accept(m.seq, Millis(now))) {
      ++status_[arm].received.replayed;
      continue;
    }
    ++status_[arm].received.accepted;
    last_heard_[arm] = now;
    status_[arm].buttons = {m.buttons[0], m.buttons[1]};
    status_[arm].battery = m.has_battery ? m.battery : -1.0;
  }
  for (int arm = 0; arm < 2; ++arm) {
    status_[arm].connected = now - last_heard_[arm] <= params_.lost_after_s;
    if (!status_[arm].connected) status_[arm].buttons = {false, false};
  }
}

}  // namespace marionette
