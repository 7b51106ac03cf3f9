#pragma once
// BoardServer: wearable haptics boards behind one UDP socket — the firmware's own HapticBoard
// logic (patterns, belt calibration, debouncing, loose belts after the link timeout) for the
// left and/or right arm, answering the controller that commands them (docs/haptics-protocol.md).
// `marionette haptics device` runs it on the wall clock; the haptic-bottle mission runs one on
// the simulation clock as the simulated operator's wearables, pressing its buttons and reading
// what its belts and motors do. Step() neither blocks nor allocates.

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "marionette/transport/udp_socket.h"
#include "marionette_fw/haptic_board.h"

namespace marionette {

class BoardServer {
 public:
  // Boards for the arms in `serves` ([left, right]), listening on address:port (0: ephemeral).
  BoardServer(const std::string& address, int port, std::array<bool, 2> serves,
              const marionette_fw::HapticBoardConfig& config = {});

  // One loop at `now_ms` (the boards' clock): reads the queued commands (at most 256), steps
  // each board with its raw button pins `pressed[arm][button]`, sends the due state messages.
  void Step(std::uint32_t now_ms, const std::array<std::array<bool, 2>, 2>& pressed);

  // The charge the boards report, in [0, 1] (default 0.9).
  void SetBattery(float charge) { battery_ = charge; }

  int port() const { return socket_.port(); }
  bool serves(int arm) const { return boards_[arm] != nullptr; }
  const marionette_fw::HapticBoard& board(int arm) const { return *boards_[arm]; }
  // The arm's outputs after the last Step (servo angles, motors, link).
  const marionette_fw::BoardOutputs& outputs(int arm) const { return outputs_[arm]; }
  // Seconds-since-start of the first accepted command (< 0: none yet), in the Step clock.
  double first_command_s() const { return first_command_ms_ < 0 ? -1.0 : first_command_ms_ / 1000.0; }
  std::uint32_t unrouted() const { return unrouted_; }

 private:
  UdpSocket socket_;
  std::array<std::unique_ptr<marionette_fw::HapticBoard>, 2> boards_;
  std::array<marionette_fw::BoardOutputs, 2> outputs_{};
  UdpEndpoint controller_{};
  long long first_command_ms_ = -1;
  std::uint32_t unrouted_ = 0;
  float battery_ = 0.9f;
};

}  // namespace marionette
