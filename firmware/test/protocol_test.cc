#include "marionette_fw/protocol.h"

#include <cstring>
#include <string>

#include <gtest/gtest.h>

namespace marionette_fw {
namespace {

ParseStatus Command(const std::string& s, CommandMessage* m) { return ParseCommand(s.data(), s.size(), m); }
ParseStatus Device(const std::string& s, DeviceMessage* m) { return ParseDeviceMessage(s.data(), s.size(), m); }

TEST(Protocol, ParsesTheDocumentedCommand) {
  CommandMessage m;
  ASSERT_EQ(Command(R"({"v":1,"arm":"right","seq":42,"t":12.5,"squeeze":{"forearm":0.25,"finger":1},)"
                    R"("vibrate":[{"place":"forearm","pattern":"engaged"},{"place":"finger","pattern":"alert"}]})",
                    &m),
            ParseStatus::kOk);
  EXPECT_EQ(m.arm, Arm::kRight);
  EXPECT_EQ(m.seq, 42u);
  EXPECT_DOUBLE_EQ(m.t, 12.5);
  EXPECT_DOUBLE_EQ(m.squeeze_forearm, 0.25);
  EXPECT_DOUBLE_EQ(m.squeeze_finger, 1.0);
  ASSERT_EQ(m.num_vibrations, 2);
  EXPECT_EQ(m.vibrations[0].place, Place::kForearm);
  EXPECT_EQ(m.vibrations[0].pattern, Pattern::kEngaged);
  EXPECT_EQ(m.vibrations[1].place, Place::kFinger);
  EXPECT_EQ(m.vibrations[1].pattern, Pattern::kAlert);
  // Without vibrate, keys in any order, unknown keys ignored.
  ASSERT_EQ(Command(R"({"squeeze":{"finger":0,"forearm":0.5},"t":0,"seq":0,"arm":"left","v":1,"note":"x"})", &m),
            ParseStatus::kOk);
  EXPECT_EQ(m.arm, Arm::kLeft);
  EXPECT_EQ(m.num_vibrations, 0);
}

TEST(Protocol, DropsEveryMalformedCommandWithItsReason) {
  const std::string ok_tail = R"("seq":1,"t":1,"squeeze":{"forearm":0.5,"finger":0.5}})";
  struct Case {
    std::string text;
    ParseStatus expected;
  } cases[] = {
      {"not json", ParseStatus::kBadJson},
      {"[1,2]", ParseStatus::kBadJson},
      {R"({"v":1,"arm":"right",)" + ok_tail.substr(0, ok_tail.size() - 2), ParseStatus::kBadJson},
      {R"({"v":2,"arm":"right",)" + ok_tail, ParseStatus::kBadVersion},
      {R"({"v":"1","arm":"right",)" + ok_tail, ParseStatus::kBadVersion},
      {R"({"arm":"right",)" + ok_tail, ParseStatus::kBadVersion},
      {R"({"v":1,"arm":"middle",)" + ok_tail, ParseStatus::kBadField},
      {R"({"v":1,"arm":"right","arm":"left",)" + ok_tail, ParseStatus::kBadField},
      {R"({"v":1,"arm":"right","seq":-1,"t":1,"squeeze":{"forearm":0.5,"finger":0.5}})", ParseStatus::kOutOfRange},
      {R"({"v":1,"arm":"right","seq":1.5,"t":1,"squeeze":{"forearm":0.5,"finger":0.5}})", ParseStatus::kOutOfRange},
      {R"({"v":1,"arm":"right","seq":"1","t":1,"squeeze":{"forearm":0.5,"finger":0.5}})", ParseStatus::kBadField},
      {R"({"v":1,"arm":"right","seq":1,"t":-1,"squeeze":{"forearm":0.5,"finger":0.5}})", ParseStatus::kOutOfRange},
      {R"({"v":1,"arm":"right","seq":1,"t":1,"squeeze":{"forearm":1.5,"finger":0.5}})", ParseStatus::kOutOfRange},
      {R"({"v":1,"arm":"right","seq":1,"t":1,"squeeze":{"forearm":0.5,"finger":-0.1}})", ParseStatus::kOutOfRange},
      {R"({"v":1,"arm":"right","seq":1,"t":1,"squeeze":{"forearm":1e999,"finger":0}})", ParseStatus::kOutOfRange},
      {R"({"v":1,"arm":"right","seq":1,"t":1,"squeeze":{"forearm":0.5}})", ParseStatus::kBadField},
      {R"({"v":1,"arm":"right","seq":1,"t":1,"squeeze":[0.5,0.5]})", ParseStatus::kBadField},
      {R"({"v":1,"arm":"right","seq":1,"t":1})", ParseStatus::kBadField},
      {R"({"v":1,"arm":"right","seq":1,"t":1,"squeeze":{"forearm":0.5,"finger":0.5},"vibrate":{}})", ParseStatus::kBadField},
      {R"({"v":1,"arm":"right","seq":1,"t":1,"squeeze":{"forearm":0.5,"finger":0.5},"vibrate":[{"place":"knee","pattern":"engaged"}]})",
       ParseStatus::kBadField},
      {R"({"v":1,"arm":"right","seq":1,"t":1,"squeeze":{"forearm":0.5,"finger":0.5},"vibrate":[{"place":"finger","pattern":"tickle"}]})",
       ParseStatus::kBadField},
      {R"({"v":1,"arm":"right","seq":1,"t":1,"squeeze":{"forearm":0.5,"finger":0.5},"vibrate":[{"place":"finger"}]})",
       ParseStatus::kBadField},
  };
  for (const Case& c : cases) {
    CommandMessage m;
    m.seq = 777;
    EXPECT_EQ(Command(c.text, &m), c.expected) << c.text;
    EXPECT_EQ(m.seq, 777u) << "a dropped message must not touch the output: " << c.text;
  }
  std::string huge = R"({"v":1,"arm":"right",)" + ok_tail;
  huge.insert(1, std::string(600, ' '));
  CommandMessage m;
  EXPECT_EQ(Command(huge, &m), ParseStatus::kBadJson);  // over kMaxDatagram
}

TEST(Protocol, UnixTimesUnknownArraysAndDuplicateVersions) {
  CommandMessage m;
  EXPECT_EQ(Command(R"({"v":1,"arm":"left","seq":0.29e2,"t":1767000000.25,"squeeze":{"forearm":0e400,"finger":0}})", &m),
            ParseStatus::kOk);
  EXPECT_EQ(m.seq, 29u);
  std::string ext = R"({"v":1,"arm":"left","seq":1,"t":1,"squeeze":{"forearm":0,"finger":0},"ext":[)";
  for (int k = 0; k < 150; ++k) ext += k ? ",0" : "0";
  ext += "]}";
  ASSERT_LT(ext.size(), kMaxDatagram);
  EXPECT_EQ(Command(ext, &m), ParseStatus::kOk);  // unknown keys of any size within 512 bytes
  EXPECT_EQ(Command(R"({"v":1,"v":1,"arm":"left","seq":1,"t":1,"squeeze":{"forearm":0,"finger":0}})", &m),
            ParseStatus::kBadField);
}

TEST(Protocol, BuildThenParseRoundTrips) {
  CommandMessage c;
  c.arm = Arm::kLeft;
  c.seq = 4000000000u;
  c.t = 3.25;
  c.squeeze_forearm = 0.125;
  c.squeeze_finger = 0.875;
  c.num_vibrations = 1;
  c.vibrations[0] = {Place::kFinger, Pattern::kDisengaged};
  char buffer[kMaxDatagram];
  const std::size_t n = BuildCommand(c, buffer, sizeof buffer);
  ASSERT_GT(n, 0u);
  EXPECT_EQ(std::strlen(buffer), n);
  CommandMessage back;
  ASSERT_EQ(ParseCommand(buffer, n, &back), ParseStatus::kOk) << buffer;
  EXPECT_EQ(back.seq, c.seq);
  EXPECT_EQ(back.arm, Arm::kLeft);
  EXPECT_NEAR(back.squeeze_finger, 0.875, 1e-4);
  ASSERT_EQ(back.num_vibrations, 1);
  EXPECT_EQ(back.vibrations[0].pattern, Pattern::kDisengaged);
  EXPECT_EQ(BuildCommand(c, buffer, 20), 0u);  // does not fit
  c.squeeze_forearm = 1.01;
  EXPECT_EQ(BuildCommand(c, buffer, sizeof buffer), 0u);  // never sends an invalid value

  DeviceMessage d;
  d.arm = Arm::kRight;
  d.seq = 9;
  d.buttons[1] = true;
  d.has_battery = true;
  d.battery = 0.8;
  ASSERT_GT(BuildDeviceMessage(d, buffer, sizeof buffer), 0u);
  EXPECT_STREQ(buffer, R"({"v":1,"arm":"right","seq":9,"buttons":[false,true],"battery":0.800})");
  DeviceMessage e;
  ASSERT_EQ(ParseDeviceMessage(buffer, std::strlen(buffer), &e), ParseStatus::kOk);
  EXPECT_FALSE(e.buttons[0]);
  EXPECT_TRUE(e.buttons[1]);
  EXPECT_NEAR(e.battery, 0.8, 1e-9);
}

TEST(Protocol, DeviceMessagesAreCheckedToo) {
  DeviceMessage m;
  EXPECT_EQ(Device(R"({"v":1,"arm":"left","seq":3,"buttons":[true,false]})", &m), ParseStatus::kOk);
  EXPECT_FALSE(m.has_battery);
  EXPECT_EQ(Device(R"({"v":1,"arm":"left","seq":3,"buttons":[true]})", &m), ParseStatus::kBadField);
  EXPECT_EQ(Device(R"({"v":1,"arm":"left","seq":3,"buttons":[1,0]})", &m), ParseStatus::kBadField);
  EXPECT_EQ(Device(R"({"v":1,"arm":"left","seq":3,"buttons":[true,false],"battery":1.2})", &m), ParseStatus::kOutOfRange);
  EXPECT_EQ(Device(R"({"v":1,"arm":"left","seq":3,"buttons":[true,false],"battery":"full"})", &m), ParseStatus::kBadField);
}

TEST(Protocol, SeqGateDropsReplaysUntilTheLinkWasSilent) {
  SeqGate gate(500);
  EXPECT_TRUE(gate.Accept(10, 1000));
  EXPECT_FALSE(gate.Accept(10, 1010));  // replay
  EXPECT_FALSE(gate.Accept(9, 1020));   // out of order
  EXPECT_TRUE(gate.Accept(12, 1030));   // a gap is fine (lost datagrams)
  EXPECT_FALSE(gate.Accept(1, 1400));
  EXPECT_TRUE(gate.Accept(1, 1600));    // silent > 500 ms: the peer restarted
  EXPECT_TRUE(gate.Accept(2, 0xFFFFFFF0u));  // the clock wraps: silent again, accepted
  EXPECT_TRUE(gate.Accept(3, 0x00000010u));  // 32 ms later across the wrap
  EXPECT_FALSE(gate.Accept(3, 0x00000020u));
}

}  // namespace
}  // namespace marionette_fw
