#pragma once
// HapticLink: the controller's side of the wearable haptics protocol (docs/haptics-protocol.md).
// One socket (ephemeral port) sends each arm's command to its board ("udp:HOST:PORT"; both arms
// may share one board endpoint) and receives the boards' state datagrams, which a board sends
// back to where the commands come from. Everything received is validated by the firmware's
// own parser; invalid, replayed and other-arm datagrams are dropped and counted. A board silent
// for 0.5 s is lost and its buttons read as released. With no board answering, Send and Poll
// still work (TPO keeps running without haptics).
//
// Real-time: Send and Poll neither allocate nor block nor throw; Poll reads at most
// `max_datagrams_per_poll` datagrams (a flood cannot stall the control loop).

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "marionette/core/haptics/haptic_feedback.h"
#include "marionette/transport/udp_socket.h"
#include "marionette_fw/protocol.h"

namespace marionette {

struct HapticLinkParams {
  std::array<std::optional<UdpEndpoint>, 2> board;  // [left, right]; empty: that arm has no board
  double lost_after_s = 0.5;
  int max_datagrams_per_poll = 64;
};

// "udp:HOST:PORT" (a board), with `what` naming the option in errors.
UdpEndpoint ParseHapticsTarget(const std::string& text, const std::string& what);

struct HapticArmStatus {
  bool connected = false;  // heard within lost_after_s
  std::array<bool, 2> buttons{};
  double battery = -1.0;   // < 0: unknown
  marionette_fw::LinkCounters received;
  std::uint32_t sent = 0;
};

class HapticLink {
 public:
  explicit HapticLink(const HapticLinkParams& params);

  // Sends each arm's squeeze (and the patterns starting this cycle) stamped `t` (s).
  void Send(double t, const HapticOutputs& outputs);
  // Reads what the boards sent; `now` (s, the controller's clock) dates it.
  void Poll(double now);

  const HapticArmStatus& status(HapticArm arm) const { return status_[static_cast<int>(arm)]; }
  std::uint32_t messages_sent() const { return status_[0].sent + status_[1].sent; }
  int port() const { return socket_.port(); }

 private:
  HapticLinkParams params_;
  UdpSocket socket_;
  std::array<HapticArmStatus, 2> status_{};
  std::array<marionette_fw::SeqGate, 2> gates_;  // resync after lost_after_s
  std::array<double, 2> last_heard_{-1e9, -1e9};
  std::array<std::uint32_t, 2> seq_{};
};

}  // namespace marionette
