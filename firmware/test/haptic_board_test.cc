#include "marionette_fw/haptic_board.h"

#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace marionette_fw {
namespace {

std::string Command(int seq, double forearm, double finger, const char* vibrate = nullptr, const char* arm = "right") {
  char b[256];
  std::snprintf(b, sizeof b, R"({"v":1,"arm":"%s","seq":%d,"t":%d.0,"squeeze":{"forearm":%g,"finger":%g}%s%s%s})", arm,
                seq, seq, forearm, finger, vibrate ? R"(,"vibrate":[)" : "", vibrate ? vibrate : "", vibrate ? "]" : "");
  return b;
}

HapticBoardConfig Config() {
  HapticBoardConfig c;
  c.arm = Arm::kRight;
  c.forearm.max_speed_deg_s = 0.0f;  // instant, to read the mapping directly
  c.finger.max_speed_deg_s = 0.0f;
  return c;
}

TEST(HapticBoard, SqueezesAndBuzzesAsCommandedThenGoesLooseWhenTheLinkIsLost) {
  HapticBoard board(Config());
  BoardOutputs out;
  char tx[128];
  std::string c = Command(1, 0.5, 1.0, R"({"place":"forearm","pattern":"engaged"})");
  ASSERT_EQ(board.OnDatagram(c.data(), c.size(), 1000), ParseStatus::kOk);
  board.Step(1001, false, false, 0.9f, &out, tx, sizeof tx);
  EXPECT_TRUE(out.link_up);
  EXPECT_FLOAT_EQ(out.forearm_deg, 80.0f);  // 10 + 0.5 * 140
  EXPECT_FLOAT_EQ(out.finger_deg, 150.0f);
  EXPECT_TRUE(out.forearm_motor);
  EXPECT_FALSE(out.finger_motor);
  board.Step(1200, false, false, 0.9f, &out, tx, sizeof tx);
  EXPECT_FALSE(out.forearm_motor);  // one short pulse
  board.Step(1501, false, false, 0.9f, &out, tx, sizeof tx);
  EXPECT_FALSE(out.link_up);  // silent for 501 ms
  EXPECT_FLOAT_EQ(out.forearm_deg, 10.0f);
  EXPECT_FLOAT_EQ(out.finger_deg, 10.0f);
}

TEST(HapticBoard, SendsButtonChangesAtOnceAndAHeartbeatAtTenHertz) {
  HapticBoard board(Config());
  BoardOutputs out;
  char tx[128];
  int messages = 0;
  std::string last;
  for (std::uint32_t t = 0; t < 1000; ++t) {
    const bool pressed = t >= 500 && t < 700;
    const std::size_t n = board.Step(t, pressed, false, -1.0f, &out, tx, sizeof tx);
    if (n == 0) continue;
    ++messages;
    last.assign(tx, n);
    if (t == 520) {  // debounced 20 ms
      EXPECT_NE(last.find(R"("buttons":[true,false])"), std::string::npos) << last;
    }
  }
  EXPECT_GE(messages, 11);  // 10 heartbeats + the press + the release
  EXPECT_LE(messages, 13);
  DeviceMessage m;
  ASSERT_EQ(ParseDeviceMessage(last.data(), last.size(), &m), ParseStatus::kOk);
  EXPECT_FALSE(m.buttons[0]);
  EXPECT_FALSE(m.has_battery);
}

TEST(HapticBoard, AHostileStreamChangesNothing) {
  HapticBoard board(Config());
  BoardOutputs out;
  std::string good = Command(100, 0.25, 0.0);
  ASSERT_EQ(board.OnDatagram(good.data(), good.size(), 0), ParseStatus::kOk);
  std::mt19937 rng(7);
  std::uint32_t t = 0;
  int sent = 0;
  for (; t < 400; ++t) {
    std::string junk(rng() % 300, '\0');
    for (char& ch : junk) ch = static_cast<char>(rng());
    board.OnDatagram(junk.data(), junk.size(), t);
    const std::string replay = Command(100 - static_cast<int>(rng() % 50), 1.0, 1.0, R"({"place":"finger","pattern":"alert"})");
    board.OnDatagram(replay.data(), replay.size(), t);
    const std::string other = Command(1000 + static_cast<int>(t), 1.0, 1.0, nullptr, "left");
    board.OnDatagram(other.data(), other.size(), t);
    const std::string mutated = Command(2000 + static_cast<int>(t), 1.0, 1.0).replace(6, 1, "2");
    board.OnDatagram(mutated.data(), mutated.size(), t);
    ++sent;
  }
  board.Step(t, false, false, -1.0f, &out, nullptr, 0);
  EXPECT_TRUE(out.link_up);
  EXPECT_FLOAT_EQ(out.forearm_deg, 45.0f);  // still the one valid command
  EXPECT_FALSE(out.finger_motor);
  EXPECT_EQ(board.counters().accepted, 1u);
  EXPECT_EQ(board.counters().dropped(), static_cast<std::uint32_t>(4 * sent));
  EXPECT_EQ(board.counters().replayed, static_cast<std::uint32_t>(sent));
  EXPECT_EQ(board.counters().wrong_arm, static_cast<std::uint32_t>(sent));
  board.Step(t + 200, false, false, -1.0f, &out, nullptr, 0);
  EXPECT_FALSE(out.link_up);  // the junk did not keep the link alive
}

}  // namespace
}  // namespace marionette_fw
