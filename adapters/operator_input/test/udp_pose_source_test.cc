#include "marionette/operator_input/udp_pose_source.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

namespace marionette {
namespace {

// Polls until `samples` + `events` hold `count` items or 2 s pass; `now` is the (injected)
// controller time handed to every Poll.
void PollFor(UdpPoseSource* source, std::size_t count, double now, std::vector<WristPoseSample>* samples,
             std::vector<OperatorEvent>* events, long rejected = -1) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (std::chrono::steady_clock::now() < deadline) {
    EXPECT_TRUE(source->Poll(now, samples, events));
    if (samples->size() + events->size() >= count && source->rejected_samples() >= rejected) return;
  }
}

UdpPoseSource Loopback() {
  UdpPoseSourceParams params;
  params.port = 0;  // ephemeral
  return UdpPoseSource(params);
}

TEST(UdpPoseSource, BindsAnEphemeralLoopbackPort) {
  UdpPoseSourceParams params;
  params.port = 0;
  UdpPoseSource source(params);
  EXPECT_GT(source.bound_port(), 0);
  EXPECT_TRUE(source.is_open());
  // Nothing queued: Poll returns at once with nothing, and the stream is not exhausted.
  std::vector<WristPoseSample> samples;
  std::vector<OperatorEvent> events;
  EXPECT_TRUE(source.Poll(0.0, &samples, &events));
  EXPECT_TRUE(samples.empty());
  source.Close();
  EXPECT_FALSE(source.Poll(0.0, &samples, &events));
}

TEST(UdpPoseSource, ReceivesSamplesAndEventsSentOverLoopback) {
  UdpPoseSourceParams params;
  params.port = 0;
  UdpPoseSource source(params);
  UdpPoseSender sender("127.0.0.1", source.bound_port());

  WristPoseSample sample;
  sample.t = 100.0;  // the sender's clock
  sample.side = InputSide::kRight;
  sample.X_OI.translation = Eigen::Vector3d(0.1, 0.2, 0.3);
  sample.X_OI.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  ASSERT_TRUE(sender.SendSample(sample)) << sender.last_error();
  OperatorEvent cp{100.25, InputSide::kRight, OperatorEventType::kSetControlPoint, "right_hand", false};
  ASSERT_TRUE(sender.SendEvent(cp)) << sender.last_error();

  std::vector<WristPoseSample> samples;
  std::vector<OperatorEvent> events;
  PollFor(&source, 2, /*now=*/5.0, &samples, &events);
  ASSERT_EQ(samples.size(), 1u);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(source.rejected_samples(), 0);
  EXPECT_EQ(samples[0].side, InputSide::kRight);
  EXPECT_TRUE(samples[0].X_OI.translation.isApprox(sample.X_OI.translation));
  EXPECT_TRUE(samples[0].X_OI.rotation.isApprox(sample.X_OI.rotation, 1e-14));
  // The first row fixes the offset (arrival 5.0 − sender 100.0); the event, sent 0.25 s later
  // on the sender's clock, cannot be dated after `now`.
  EXPECT_DOUBLE_EQ(samples[0].t, 5.0);
  EXPECT_DOUBLE_EQ(events[0].t, 5.0);
  EXPECT_EQ(events[0].control_point, "right_hand");
}

TEST(UdpPoseSource, MapsSenderTimeWithTheFirstRowsOffset) {
  UdpPoseSource source = Loopback();
  UdpPoseSender sender("localhost", source.bound_port());
  std::vector<WristPoseSample> samples;
  std::vector<OperatorEvent> events;

  // First row at sender time 50 arrives at controller time 2: offset −48.
  ASSERT_TRUE(sender.Send("50.0,left,0,0,0,0,0,0,1,\n"));
  PollFor(&source, 1, 2.0, &samples, &events);
  // Two rows in one datagram, one without a time (stamped on arrival), "\r\n" line ends.
  ASSERT_TRUE(sender.Send("50.5,left,1,0,0,0,0,0,1,\r\n,left,,,,,,,,activate\r\n"));
  PollFor(&source, 3, 3.0, &samples, &events);
  ASSERT_EQ(samples.size(), 2u);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_DOUBLE_EQ(samples[0].t, 2.0);
  EXPECT_DOUBLE_EQ(samples[1].t, 2.5);
  EXPECT_DOUBLE_EQ(events[0].t, 3.0);

  // A reordered (older) row is rejected; after a reset the next row re-anchors the clock.
  ASSERT_TRUE(sender.Send("49.0,left,0,0,0,0,0,0,1,\n"));
  PollFor(&source, 3, 4.0, &samples, &events, /*rejected=*/1);
  EXPECT_EQ(samples.size(), 2u);
  EXPECT_EQ(source.rejected_samples(), 1);
  source.ResetClockOffsets();
  ASSERT_TRUE(sender.Send("1.0,left,0,0,0,0,0,0,1,\n"));
  PollFor(&source, 4, 7.0, &samples, &events);
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_DOUBLE_EQ(samples[2].t, 7.0);
}

TEST(UdpPoseSource, CountsMalformedRowsAndKeepsTheGoodOnes) {
  UdpPoseSource source = Loopback();
  UdpPoseSender sender("127.0.0.1", source.bound_port());
  ASSERT_TRUE(sender.Send("hello robot"));                                        // garbage
  ASSERT_TRUE(sender.Send("0.1,right,0,nan,0,0,0,0,1,\n"));                      // NaN
  ASSERT_TRUE(sender.Send("t,source,x,y,z,qx,qy,qz,qw,event\n"                    // header: skipped
                          "# comment\n"
                          "0.2,right,0,0,0,0,0,0,1,\n"                            // good
                          "0.2,right,0,0,0,0,0,0,1\n"));                          // 9 fields
  std::vector<WristPoseSample> samples;
  std::vector<OperatorEvent> events;
  PollFor(&source, 1, 1.0, &samples, &events, /*rejected=*/3);
  EXPECT_EQ(samples.size(), 1u);
  EXPECT_EQ(source.rejected_samples(), 3);
  EXPECT_EQ(source.datagrams_received(), 3);
  ASSERT_EQ(source.rejection_log().size(), 3u);
  EXPECT_NE(source.rejection_log()[0].find("udp 127.0.0.1:"), std::string::npos);
  EXPECT_NE(source.rejection_log()[0].find("datagram 1 line 1: expected 10 fields"), std::string::npos)
      << source.rejection_log()[0];
  EXPECT_NE(source.rejection_log()[1].find("y: 'nan' is not finite"), std::string::npos);
  EXPECT_NE(source.rejection_log()[2].find("datagram 3 line 4: expected 10 fields"), std::string::npos)
      << source.rejection_log()[2];
}

TEST(UdpPoseSender, PacksRowsIntoDatagrams) {
  UdpPoseSource source = Loopback();
  UdpPoseSender sender("127.0.0.1", source.bound_port());
  std::vector<WristPoseSample> rows(100);
  for (int i = 0; i < 100; ++i) rows[i].t = 0.01 * i;
  ASSERT_TRUE(sender.SendRows(rows, {}, 400));
  std::vector<WristPoseSample> samples;
  std::vector<OperatorEvent> events;
  PollFor(&source, 100, 1.0, &samples, &events);
  EXPECT_EQ(samples.size(), 100u);
  EXPECT_EQ(source.rejected_samples(), 0);
  EXPECT_GT(source.datagrams_received(), 5);
  EXPECT_LT(source.datagrams_received(), 100);
}

TEST(UdpPoseSource, BadConfigurationThrowsNamingTheEndpoint) {
  UdpPoseSourceParams params;
  params.bind_address = "robot.local";
  try {
    UdpPoseSource source(params);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robot.local:5005: 'robot.local' is not an IPv4 address"),
              std::string::npos) << e.what();
  }
  params.bind_address = "127.0.0.1";
  params.port = 70000;
  EXPECT_THROW(UdpPoseSource source(params), std::invalid_argument);
  // A port already taken.
  UdpPoseSource first = Loopback();
  params.port = first.bound_port();
  try {
    UdpPoseSource second(params);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cannot bind"), std::string::npos) << e.what();
  }
  EXPECT_THROW(UdpPoseSender("127.0.0.1", 0), std::invalid_argument);
}

}  // namespace
}  // namespace marionette

namespace marionette {
namespace {

TEST(ParseAddressPort, SplitsAddressAndPortAndRejectsBadPorts) {
  std::string address = "unchanged";
  int port = -7;
  EXPECT_TRUE(ParseAddressPort("0.0.0.0:5005", &address, &port));
  EXPECT_EQ(address, "0.0.0.0");
  EXPECT_EQ(port, 5005);
  EXPECT_TRUE(ParseAddressPort("6000", &address, &port));
  EXPECT_EQ(address, "");
  EXPECT_EQ(port, 6000);
  for (const char* bad : {"", "host:", "host:0", "host:65536", "host:12a", "-5", "host:+80"}) {
    address = "unchanged";
    port = -7;
    EXPECT_FALSE(ParseAddressPort(bad, &address, &port)) << bad;
    EXPECT_EQ(address, "unchanged") << bad;
    EXPECT_EQ(port, -7) << bad;
  }
}

}  // namespace
}  // namespace marionette
