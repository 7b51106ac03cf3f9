#include "marionette/haptics/board_server.h"

namespace marionette {

BoardServer::BoardServer(const std::string& address, int port, std::array<bool, 2> serves,
                         const marionette_fw::HapticBoardConfig& config)
    : socket_(address, port) {
  for (int a = 0; a < 2; ++a) {
    if (!serves[a]) continue;
    marionette_fw::HapticBoardConfig c = config;
    c.arm = a == 0 ? marionette_fw::Arm::kLeft : marionette_fw::Arm::kRight;
    boards_[a] = std::make_unique<marionette_fw::HapticBoard>(c);
  }
}

void BoardServer::Step(std::uint32_t now_ms, const std::array<std::array<bool, 2>, 2>& pressed) {
  char buffer[marionette_fw::kMaxDatagram + 1];
  std::size_t n = 0;
  UdpEndpoint from;
  for (int k = 0; k < 256 && socket_.Receive(buffer, sizeof buffer, &n, &from); ++k) {
    // Route by the datagram's own arm (one that does not parse goes to the right board's
    // counters, or the left one's); each board re-validates everything.
    const bool fits = n <= marionette_fw::kMaxDatagram;
    marionette_fw::CommandMessage parsed;
    const bool valid = fits && marionette_fw::ParseCommand(buffer, n, &parsed) == marionette_fw::ParseStatus::kOk;
    const int arm = valid ? (parsed.arm == marionette_fw::Arm::kLeft ? 0 : 1) : (boards_[1] ? 1 : 0);
    if (!boards_[arm]) {
      ++unrouted_;
      continue;
    }
    if (boards_[arm]->OnDatagram(fits ? buffer : nullptr, fits ? n : 0, now_ms) == marionette_fw::ParseStatus::kOk) {
      controller_ = from;
      if (first_command_ms_ < 0) first_command_ms_ = now_ms;
    }
  }
  for (int a = 0; a < 2; ++a) {
    if (!boards_[a]) continue;
    char tx[128];
    const std::size_t m = boards_[a]->Step(now_ms, pressed[a][0], pressed[a][1], battery_, &outputs_[a], tx, sizeof tx);
    if (m > 0 && controller_.port != 0) socket_.SendTo(controller_, tx, m);
  }
}

}  // namespace marionette
