#include "marionette/haptics/haptic_link.h"

#include <array>
#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "marionette/haptics/board_server.h"
#include "marionette_fw/haptic_board.h"

namespace marionette {
namespace {

namespace fw = marionette_fw;

// A right-arm board on loopback: the firmware's HapticBoard behind a UDP socket (BoardServer),
// belts without a slew limit.
struct LoopbackBoard {
  BoardServer server{"127.0.0.1", 0, {false, true}, [] {
                       fw::HapticBoardConfig c;
                       c.forearm.max_speed_deg_s = 0.0f;
                       return c;
                     }()};
  LoopbackBoard() { server.SetBattery(0.7f); }
  UdpEndpoint endpoint() const { return ParseUdpEndpoint("127.0.0.1:" + std::to_string(server.port()), "test"); }
  fw::BoardOutputs Step(std::uint32_t ms, bool b1, bool b2) {
    server.Step(ms, {std::array<bool, 2>{false, false}, std::array<bool, 2>{b1, b2}});
    return server.outputs(1);
  }
};

void Wait() { std::this_thread::sleep_for(std::chrono::milliseconds(2)); }

TEST(HapticLink, SqueezeReachesTheBoardAndButtonsComeBack) {
  LoopbackBoard right;
  HapticLinkParams params;
  params.board[1] = right.endpoint();
  HapticLink link(params);
  HapticOutputs out;
  out.squeeze[1] = {0.5, 0.25};
  out.vibrate[1][0] = HapticPattern::kEngaged;
  link.Send(1.0, out);
  Wait();
  fw::BoardOutputs board = right.Step(1000, false, false);
  EXPECT_TRUE(board.link_up);
  EXPECT_FLOAT_EQ(board.forearm_deg, 10.0f + 0.5f * 140.0f);
  EXPECT_TRUE(board.forearm_motor);
  EXPECT_EQ(link.messages_sent(), 1u);  // the left arm has no board: nothing sent for it
  // The board's heartbeat, then a press (debounced 20 ms) arrive at the controller.
  for (std::uint32_t ms = 1001; ms <= 1030; ms += 5) {
    link.Send(ms / 1000.0, out);
    Wait();
    right.Step(ms, true, false);
  }
  Wait();
  link.Poll(1.03);
  const HapticArmStatus& s = link.status(HapticArm::kRight);
  EXPECT_TRUE(s.connected);
  EXPECT_TRUE(s.buttons[0]);
  EXPECT_FALSE(s.buttons[1]);
  EXPECT_NEAR(s.battery, 0.7, 1e-3);
  EXPECT_GE(s.received.accepted, 2u);
  // Silent for 0.5 s: lost, the buttons read as released.
  link.Poll(1.6);
  EXPECT_FALSE(link.status(HapticArm::kRight).connected);
  EXPECT_FALSE(link.status(HapticArm::kRight).buttons[0]);
}

TEST(HapticLink, AFloodOfGarbageIsBoundedPerPollAndCounted) {
  UdpSocket attacker("127.0.0.1", 0);
  HapticLinkParams params;
  params.board[1] = ParseUdpEndpoint("127.0.0.1:" + std::to_string(attacker.port()), "test");
  params.max_datagrams_per_poll = 64;
  HapticLink link(params);
  const UdpEndpoint to = ParseUdpEndpoint("127.0.0.1:" + std::to_string(link.port()), "test");
  for (int k = 0; k < 120; ++k) {  // within the kernel's default receive buffer
    const std::string junk = k % 3 == 0 ? "{\"v\":1,\"arm\":\"right\",\"seq\":" + std::to_string(k) + ",\"buttons\":[1,0]}"
                             : k % 3 == 1 ? std::string(700, 'x')
                                          : "{\"v\":9}";
    attacker.SendTo(to, junk.data(), junk.size());
  }
  Wait();
  link.Poll(0.0);
  const HapticArmStatus& s = link.status(HapticArm::kRight);
  EXPECT_EQ(s.received.dropped(), 64u);  // one poll reads at most 64
  EXPECT_EQ(s.received.accepted, 0u);
  EXPECT_FALSE(s.connected);
  for (int k = 0; k < 10; ++k) link.Poll(0.001 * k);
  EXPECT_EQ(link.status(HapticArm::kRight).received.dropped(), 120u);
  EXPECT_FALSE(link.status(HapticArm::kRight).buttons[0]);
}

TEST(HapticLink, TargetsAreCheckedWithTheOptionName) {
  EXPECT_EQ(ParseHapticsTarget("udp:127.0.0.1:7400", "--haptics").port, 7400);
  for (const char* bad : {"127.0.0.1:7400", "udp:localhost", "udp:1.2.3:80", "udp:127.0.0.1:0", "udp:127.0.0.1:x"}) {
    try {
      ParseHapticsTarget(bad, "--haptics");
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--haptics"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace marionette
