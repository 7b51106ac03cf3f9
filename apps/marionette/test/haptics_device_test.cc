// `marionette haptics device` on loopback, driven by the controller's HapticLink: the belts
// follow the commanded squeeze, the script's presses reach the controller, junk is counted.

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "marionette/haptics/haptic_link.h"
#include "marionette/transport/udp_socket.h"

namespace marionette {
namespace {

// The device log as named columns of numbers.
struct DeviceLog {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::size_t Column(const std::string& name) const {
    const auto it = std::find(names.begin(), names.end(), name);
    EXPECT_NE(it, names.end()) << name;
    return static_cast<std::size_t>(it - names.begin());
  }
};

DeviceLog ReadDeviceLog(const std::filesystem::path& path) {
  DeviceLog log;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string c; std::getline(header, c, ',');) log.names.push_back(c);
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) v.push_back(std::stod(c));
    if (v.size() == log.names.size()) log.rows.push_back(v);
  }
  return log;
}

TEST(HapticsDevice, SqueezeFollowsTheCommandsAndScriptedPressesReachTheController) {
  const int port = 21000 + static_cast<int>(::getpid() % 20000);
  const auto dir = std::filesystem::temp_directory_path() / ("marionette_haptics_device_" + std::to_string(port));
  std::filesystem::create_directories(dir);
  testing::WriteFile((dir / "script.csv").string(), "t,arm,button,pressed\n0.6,right,1,1\n0.9,right,1,0\n1.2,left,2,1\n");
  testing::CliOutput device;
  std::thread run([&] {
    device = testing::RunCli("haptics device --listen " + std::to_string(port) + " --log " + (dir / "log.csv").string() +
                             " --script " + (dir / "script.csv").string() + " --duration 4");
  });
  HapticLinkParams params;
  params.board[0] = params.board[1] = ParseHapticsTarget("udp:127.0.0.1:" + std::to_string(port), "--haptics");
  HapticLink link(params);
  UdpSocket junk("127.0.0.1", 0);
  const UdpEndpoint device_at = *params.board[1];
  bool right_b1_seen = false, left_b2_seen = false, connected = false;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < 150; ++k) {  // 3 s at 50 Hz
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    HapticOutputs out;
    out.squeeze[1][0] = std::min(1.0, t / 2.0);  // a ramp on the right forearm
    out.squeeze[0][1] = 0.3;
    link.Send(t, out);
    junk.SendTo(device_at, "{\"v\":1,\"arm\":\"right\",\"seq\":1e9", 30);  // truncated JSON
    link.Poll(t);
    connected |= link.status(HapticArm::kRight).connected;
    right_b1_seen |= link.status(HapticArm::kRight).buttons[0];
    left_b2_seen |= link.status(HapticArm::kLeft).buttons[1];
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  run.join();
  ASSERT_EQ(device.status, 0) << device.err;
  EXPECT_TRUE(connected);
  EXPECT_TRUE(right_b1_seen);
  EXPECT_TRUE(left_b2_seen);
  const nlohmann::json counters = nlohmann::json::parse(device.out);
  EXPECT_GT(counters["right"]["accepted"].get<int>(), 50);
  EXPECT_GT(counters["right"]["bad_json"].get<int>(), 50);
  EXPECT_GT(counters["left"]["accepted"].get<int>(), 50);
  // The log: the right forearm's squeeze rose with the ramp while connected, and the belts went
  // loose once the commands stopped.
  const DeviceLog log = ReadDeviceLog(dir / "log.csv");
  const std::size_t squeeze = log.Column("right_squeeze_forearm"), link_up = log.Column("right_link"),
                    left_finger = log.Column("left_squeeze_finger");
  double max_squeeze = 0.0, last_squeeze = -1.0, left_finger_max = 0.0;
  int decreases = 0;
  const int rows = static_cast<int>(log.rows.size());
  for (const std::vector<double>& v : log.rows) {
    if (v[link_up] < 0.5) continue;
    decreases += v[squeeze] < last_squeeze - 1e-6;
    last_squeeze = v[squeeze];
    max_squeeze = std::max(max_squeeze, v[squeeze]);
    left_finger_max = std::max(left_finger_max, v[left_finger]);
  }
  EXPECT_GT(rows, 300);  // 4 s at 100 Hz
  EXPECT_GT(max_squeeze, 0.9);
  EXPECT_EQ(decreases, 0);
  EXPECT_NEAR(left_finger_max, 0.3, 1e-3);
  ASSERT_FALSE(log.rows.empty());
  EXPECT_EQ(log.rows.back()[link_up], 0.0);  // the last row: commands stopped a second ago
  EXPECT_EQ(log.rows.back()[squeeze], 0.0);  // and the belt went loose
  EXPECT_GT(std::filesystem::file_size(dir / "log.png"), 1000u);
}

// A TPO run with --haptics: the belts squeeze with the operator's forces; ring presses drive the
// robot: R1 becomes the operator's deactivation (acknowledged by two short pulses on the right
// forearm), R2 opens the closed gripper, L2 moves the left rope to the base and back.
TEST(HapticsDevice, ALiveTpoRunSqueezesTheBeltsAndTakesRingPresses) {
  const int port = 41000 + static_cast<int>(::getpid() % 20000);
  const auto dir = std::filesystem::temp_directory_path() / ("marionette_haptics_tpo_" + std::to_string(port));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  testing::WriteFile((dir / "script.csv").string(),
                     "t,arm,button,pressed\n0.3,right,1,1\n0.6,right,1,0\n0.9,right,2,1\n1.1,right,2,0\n"
                     "1.4,left,2,1\n1.6,left,2,0\n1.9,left,2,1\n2.1,left,2,0\n");
  testing::CliOutput device;
  std::thread board([&] {
    device = testing::RunCli("haptics device --listen " + std::to_string(port) + " --log " + (dir / "device.csv").string() +
                             " --script " + (dir / "script.csv").string() + " --duration 12");
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(700));  // the board is up
  const testing::CliOutput run = testing::RunCli("run tpo-arms-workspace --out " + (dir / "run").string() +
                                                 " --haptics udp:127.0.0.1:" + std::to_string(port));
  board.join();
  ASSERT_EQ(device.status, 0) << device.err;
  std::ifstream in(dir / "run" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_GT(s["haptic_messages_sent"].get<int>(), 1000);
  EXPECT_GT(s["haptics"]["right"]["received"].get<int>(), 5);
  EXPECT_EQ(s["haptic_button_actions"].get<int>(), 4) << run.out << run.err;  // one action per press
  EXPECT_GT(s["gripper_opening_end"].get<double>(), 0.9);  // R2: the jaws (closed at the start) opened
  EXPECT_GE(s["control_point_switches"].get<int>(), 2);    // L2 twice: to the base and back
  EXPECT_EQ(s["nan_commands"].get<int>(), 0);
  const DeviceLog log = ReadDeviceLog(dir / "device.csv");
  double squeeze = 0.0;
  int motor_rows = 0;
  for (const std::vector<double>& v : log.rows) {
    squeeze = std::max(squeeze, v[log.Column("right_squeeze_forearm")]);
    motor_rows += v[log.Column("right_forearm_motor")] > 0.5;
  }
  EXPECT_GT(squeeze, 0.3);   // the operator's pulls reached the belt
  EXPECT_GE(motor_rows, 2);  // the acknowledgement pulses (10 ms rows)
}

// A hostile "board" on the haptics port — garbage, wrong versions and types, out-of-range values,
// oversized datagrams, replays, a flood — changes nothing the robot does: the same seed gives
// the same time series, byte for byte, as a run without haptics, and no button action.
TEST(HapticsDevice, AHostileBoardChangesNothingTheRobotDoes) {
  const int port = 43000 + static_cast<int>(::getpid() % 20000);
  const auto dir = std::filesystem::temp_directory_path() / ("marionette_haptics_hostile_" + std::to_string(port));
  std::filesystem::remove_all(dir);
  const testing::CliOutput base = testing::RunCli("run tpo-arms-workspace --seed 3 --out " + (dir / "base").string());
  ASSERT_EQ(base.status, 0) << base.err;
  std::atomic<bool> stop{false};
  std::atomic<long> commands{0};
  std::thread hostile([&] {
    UdpSocket socket("127.0.0.1", port);
    const std::vector<std::string> junk = {
        "garbage",
        "{\"v\":2,\"arm\":\"right\",\"seq\":100,\"buttons\":[true,true],\"battery\":0.5}",
        "{\"v\":1,\"arm\":\"middle\",\"seq\":101,\"buttons\":[true,true],\"battery\":0.5}",
        "{\"v\":1,\"arm\":\"right\",\"seq\":102,\"buttons\":[1,1],\"battery\":0.5}",
        "{\"v\":1,\"arm\":\"left\",\"seq\":103,\"buttons\":[true,true],\"battery\":7}",
        "{\"v\":1,\"arm\":\"left\",\"seq\":",
        std::string(2000, '{'),
        // Valid but released: the first copy is a heartbeat, the rest replays.
        "{\"v\":1,\"arm\":\"right\",\"seq\":9,\"buttons\":[false,false],\"battery\":0.5}"};
    char buffer[4096];
    std::size_t n = 0;
    UdpEndpoint controller{}, from{};
    std::size_t k = 0;
    while (!stop) {
      while (socket.Receive(buffer, sizeof buffer, &n, &from)) {
        controller = from;
        ++commands;
      }
      if (controller.port != 0)
        for (int burst = 0; burst < 20; ++burst, ++k) socket.SendTo(controller, junk[k % junk.size()].data(), junk[k % junk.size()].size());
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  const testing::CliOutput run = testing::RunCli("run tpo-arms-workspace --seed 3 --out " + (dir / "hostile").string() +
                                                 " --haptics udp:127.0.0.1:" + std::to_string(port));
  stop = true;
  hostile.join();
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_GT(commands.load(), 100);  // the run did talk to it
  std::ifstream in(dir / "hostile" / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_EQ(s["haptic_button_actions"].get<int>(), 0);
  EXPECT_GT(s["haptics"]["right"]["dropped"].get<int>(), 1000);
  auto read = [](const std::filesystem::path& p) {
    std::ifstream f(p);
    std::stringstream text;
    text << f.rdbuf();
    return text.str();
  };
  const std::string a = read(dir / "base" / "timeseries.csv"), b = read(dir / "hostile" / "timeseries.csv");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_TRUE(a == b) << "the time series differ";
}

TEST(HapticsDevice, BadArgumentsAndScriptsAreOneLineErrors) {
  const auto dir = std::filesystem::temp_directory_path() / ("marionette_haptics_bad_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  testing::WriteFile((dir / "bad.csv").string(), "t,arm,button,pressed\n0.5,right,3,1\n");
  struct Case {
    std::string args, message;
  } cases[] = {
      {"--listen 0 --log " + (dir / "l.csv").string(), "--listen 0: expected a port 1..65535"},
      {"--listen 7000 --arm middle --log " + (dir / "l.csv").string(), "--arm middle: expected left, right or both"},
      {"--listen 7000 --log " + (dir / "l.csv").string() + " --script " + (dir / "bad.csv").string(),
       "bad.csv:2: button '3': expected 1 or 2"},
  };
  for (const Case& c : cases) {
    const testing::CliOutput o = testing::RunCli("haptics device " + c.args);
    EXPECT_EQ(o.status, 1) << c.args;
    EXPECT_NE(o.err.find(c.message), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  }
  const testing::CliOutput run = testing::RunCli("run tpo-arms-workspace --out " + (dir / "r").string() + " --haptics 127.0.0.1:7000");
  EXPECT_EQ(run.status, 1);
  EXPECT_NE(run.err.find("--haptics '127.0.0.1:7000': expected udp:HOST:PORT"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace marionette
