#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

#include "marionette/missions/mission.h"
#include "marionette/operator_input/udp_pose_source.h"

namespace marionette {
namespace {

nlohmann::json RunMission(const std::string& name, std::uint64_t seed, const std::string& operator_input = {}) {
  MissionOptions options;
  options.data_dir = MARIONETTE_TEST_DATA_DIR;
  options.seed = seed;
  options.operator_input = operator_input;
  options.out_dir = std::filesystem::temp_directory_path() / ("marionette_" + name + "_" + std::to_string(seed));
  std::filesystem::remove_all(options.out_dir);
  return FindMission(name).Run(options);
}

void ExpectSafe(const nlohmann::json& s) {
  EXPECT_LE(s["max_joint_limit_violation_rad"].get<double>(), 0.0) << s["max_joint_limit_violation_joint"];
  EXPECT_LE(s["max_joint_velocity_ratio"].get<double>(), 1.0)
      << s["max_joint_velocity_joint"] << " at " << s["max_joint_velocity_time_s"];
  EXPECT_EQ(s["self_collision_cycles"].get<long>(), 0);
  // The safety checks are part of every mission's verdict.
  for (const char* check : {"joint_positions_within_limits", "joint_speeds_within_limits", "no_nan_commands",
                            "no_self_collision"}) {
    bool listed = false;
    for (const auto& c : s["checks"]) listed |= c["name"] == check;
    EXPECT_TRUE(listed) << check;
  }
  EXPECT_EQ(s["success"].get<bool>(), s["failed_checks"].empty()) << s["failed_checks"];
  EXPECT_EQ(s["nan_commands"].get<int>(), 0);
  EXPECT_EQ(s["mujoco_warnings"].get<std::string>(), "");
  for (const char* key : {"rejected_input_samples", "stale_input_events", "max_stale_stop_time_s", "control_point_switches"})
    EXPECT_TRUE(s.contains(key)) << key;
}

class TpoArmsWorkspace : public ::testing::TestWithParam<int> {};
TEST_P(TpoArmsWorkspace, ReachesEveryTargetAndMirrors) {
  const nlohmann::json s = RunMission("tpo-arms-workspace", GetParam());
  EXPECT_TRUE(s["success"].get<bool>()) << s.dump(2);
  EXPECT_TRUE(s["mirror_followed"].get<bool>());
  ExpectSafe(s);
}
INSTANTIATE_TEST_SUITE_P(Seeds, TpoArmsWorkspace, ::testing::Values(1, 6, 42));

class TpoTeaching : public ::testing::TestWithParam<int> {};
TEST_P(TpoTeaching, ReplayPassesEveryTaughtLocation) {
  const nlohmann::json s = RunMission("tpo-teaching", GetParam());
  EXPECT_TRUE(s["success"].get<bool>()) << s.dump(2);
  EXPECT_EQ(s["taught_poses"].get<int>(), 4);
  for (const auto& location : s["locations"]) EXPECT_LE(location["replay_min_distance_m"].get<double>(), 0.02);
  ExpectSafe(s);
}
// Seed 1: the gripper housing used to drag along the table, turning the torso 0.23 rad away from
// its held reference, which flung it back at 2.1 rad/s when it slipped off (limit 1 rad/s).
// Seed 5002: the same drag stalled the operator at 2.5 cm from location 1 until the phase timed
// out. Collision avoidance against the table (with exact distances for the housing, see
// worlds_test) keeps every robot part off it.
INSTANTIATE_TEST_SUITE_P(Seeds, TpoTeaching, ::testing::Values(1, 9, 5002));

class TpoButton : public ::testing::TestWithParam<int> {};
TEST_P(TpoButton, PressesTheButtonWithoutTouchingTheBricks) {
  const nlohmann::json s = RunMission("tpo-button-blocking-link", GetParam());
  EXPECT_TRUE(s["success"].get<bool>()) << s.dump(2);
  EXPECT_GE(s["button_max_travel_m"].get<double>(), 0.007);
  EXPECT_GE(s["button_max_force_n"].get<double>(), 2.5);
  EXPECT_EQ(s["brick_contact_cycles"].get<long>(), 0);
  EXPECT_EQ(s["self_collision_cycles"].get<long>(), 0);
  ExpectSafe(s);
}
// Seed 5002: the gripper's bottom jaw grazed a brick for 5 cycles: the jaws had no proximity
// margin, so collision avoidance never saw them; now proximity shells give their distances and
// only the button itself is exempt.
INSTANTIATE_TEST_SUITE_P(Seeds, TpoButton, ::testing::Values(3, 5002));

class TpoLocomotionBox : public ::testing::TestWithParam<int> {};
TEST_P(TpoLocomotionBox, CarriesTheBoxUnderNothingAndPlacesItOnTheTarget) {
  const nlohmann::json s = RunMission("tpo-locomotion-box", GetParam());
  EXPECT_TRUE(s["success"].get<bool>()) << s.dump(2);
  EXPECT_TRUE(s["box_inside_target"].get<bool>());
  EXPECT_TRUE(s["box_on_table"].get<bool>());
  EXPECT_EQ(s["passage_contact_cycles"].get<long>(), 0);
  EXPECT_EQ(s["self_collision_cycles"].get<long>(), 0);
  EXPECT_GE(s["control_point_switches"].get<int>(), 10);
  ExpectSafe(s);
}
INSTANTIATE_TEST_SUITE_P(Seeds, TpoLocomotionBox, ::testing::Values(4, 11));

// A hand-written recording with wild motions, gaps and garbage rows drives a TPO mission:
// nothing may exceed a limit, no NaN may reach the robot, garbage is counted, stale input
// stops the robot in time.
class TpoOperatorCsv : public ::testing::TestWithParam<const char*> {};
TEST_P(TpoOperatorCsv, WildRecordingIsSafe) {
  const auto path = std::filesystem::temp_directory_path() / (std::string("marionette_wild_operator_") + GetParam() + ".csv");
  std::ofstream out(path);
  out << "t,source,x,y,z,qx,qy,qz,qw,event\n";
  out << "0.0,left,,,,,,,,activate\n0.0,right,,,,,,,,activate\n";
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> wild(-2.0, 2.0);
  int garbage = 0;
  double t = 0.01;
  for (int k = 0; k < 1500; ++k, t += 0.01) {
    if (k > 400 && k < 460) continue;  // a 0.6 s gap: both inputs go stale
    for (const char* side : {"left", "right"}) {
      // Big, fast, jumpy wrist motion (metres away from the reference).
      out << t << "," << side << "," << wild(rng) << "," << wild(rng) << "," << wild(rng) << ",0,0,0,1,\n";
    }
    if (k % 97 == 0) {
      out << t << ",right,nan,0,0,0,0,0,1,\n" << t << ",left,1,2,inf,0,0,0,1,\n" << t << ",left,abc,0,0,0,0,0,1,\n"
          << t << ",middle,0,0,0,0,0,0,1,\n" << t << ",left,0,0,0,0,0,0,1,activate\n" << t << ",right,,,,,,,,explode\n"
          << t << ",left,1,2,3\n";
      garbage += 7;
    }
    if (k == 300) out << t << ",right,,,,,,,,cp=right_forearm\n" << t << ",left,,,,,,,,mirror=on\n";
    if (k == 700) out << t << ",left,,,,,,,,cp=no_such_point\n" << t << ",left,,,,,,,,cp=locomotion\n";
    if (k == 900) out << t << ",right,,,,,,,,blocking=on\n" << t << ",left,,,,,,,,cp=squat\n";
    if (k == 1200) out << t << ",right,,,,,,,,deactivate\n";
  }
  out << (t - 5.0) << ",left,0,0,0,0,0,0,1,\n";  // back in time
  ++garbage;
  out.close();
  const nlohmann::json s = RunMission(GetParam(), 1, path.string());
  ExpectSafe(s);
  EXPECT_EQ(s["rejected_input_samples"].get<int>(), garbage);
  EXPECT_GE(s["stale_input_events"].get<int>(), 1);
  EXPECT_LE(s["max_stale_stop_time_s"].get<double>(), 0.2);
  EXPECT_GE(s["control_point_switches"].get<int>(), 3);
  EXPECT_EQ(s["rejected_operator_events"].get<int>(), 1);  // cp=no_such_point
  EXPECT_FALSE(s["success"].get<bool>());  // an open-loop recording does not do the task
}
INSTANTIATE_TEST_SUITE_P(Missions, TpoOperatorCsv,
                         ::testing::Values("tpo-arms-workspace", "tpo-teaching", "tpo-button-blocking-link",
                                           "tpo-locomotion-box"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string name = info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

// Hostile operators: both wrists thrown to full reach and back (reversals every 0.05-0.8 s),
// tracker gaps of 0.15-1 s in the middle of fast motion, and (odd seeds) control-point switches
// and mirroring toggles on the way. As measured by the simulator: no joint beyond its position or
// speed limit, and every stale input's joints at rest within the 0.2 s stop time.
class TpoHostileInput : public ::testing::TestWithParam<int> {};
TEST_P(TpoHostileInput, MeasuredSpeedsStayWithinLimitsAndStaleInputStopsInTime) {
  const int seed = GetParam();
  const auto path = std::filesystem::temp_directory_path() / ("marionette_hostile_" + std::to_string(seed) + ".csv");
  std::ofstream out(path);
  out << "t,source,x,y,z,qx,qy,qz,qw,event\n0.0,left,,,,,,,,activate\n0.0,right,,,,,,,,activate\n";
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::array<const char*, 5> points = {"left_forearm", "right_forearm", "left_ee", "right_ee", "squat"};
  double sign = 1.0, flip_at = 0.3, gap_until = -1.0;
  int gaps = 0;
  for (double t = 0.01; t < 15.0; t += 0.01) {
    if (t > gap_until && unit(rng) < 0.005) {
      gap_until = t + 0.15 + 0.85 * unit(rng);
      ++gaps;
    }
    if (t < gap_until) continue;
    if (t >= flip_at) {
      sign = -sign;
      flip_at = t + 0.05 + 0.75 * unit(rng);
    }
    for (const char* side : {"left", "right"})
      out << t << "," << side << "," << sign * (0.3 + 0.7 * unit(rng)) << "," << (2 * unit(rng) - 1) << ","
          << sign * (0.2 + 0.6 * unit(rng)) << ",0,0,0,1,\n";
    if (seed % 2 == 1 && unit(rng) < 0.003)
      out << t << "," << (unit(rng) < 0.5 ? "left" : "right") << ",,,,,,,,cp=" << points[rng() % points.size()] << "\n";
    if (seed % 2 == 1 && unit(rng) < 0.002) out << t << ",left,,,,,,,,mirror=" << (unit(rng) < 0.5 ? "on" : "off") << "\n";
  }
  out.close();
  ASSERT_GE(gaps, 3);
  const nlohmann::json s = RunMission("tpo-arms-workspace", 1, path.string());
  ExpectSafe(s);
  EXPECT_GE(s["stale_input_events"].get<int>(), 3);
  EXPECT_LE(s["max_stale_stop_time_s"].get<double>(), 0.2);
}
INSTANTIATE_TEST_SUITE_P(Seeds, TpoHostileInput, ::testing::Values(21, 22, 23));

// A live operator over UDP (what a phone or VR app sends): the mission runs in real time,
// follows the stream, rejects a garbage row, and ends once the stream is silent.
TEST(TpoOperatorUdp, LiveStreamDrivesAMissionInRealTime) {
  int port = 0;
  {
    UdpPoseSourceParams probe;
    probe.port = 0;
    port = UdpPoseSource(probe).bound_port();  // a free port (released again at once)
  }
  MissionOptions options;
  options.data_dir = MARIONETTE_TEST_DATA_DIR;
  options.operator_input = "udp:127.0.0.1:" + std::to_string(port);
  options.live_idle_timeout_s = 1.0;
  options.out_dir = std::filesystem::temp_directory_path() / "marionette_tpo_udp_live";
  std::filesystem::remove_all(options.out_dir);
  nlohmann::json summary;
  std::thread mission([&] { summary = FindMission("tpo-arms-workspace").Run(options); });

  UdpPoseSender sender("127.0.0.1", port);
  const auto start = std::chrono::steady_clock::now();
  auto clock = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  // 6 s at 100 Hz: the wrist at rest for 3 s (the mission is loading its world and binding the
  // port meanwhile, slowly on a busy machine), then activation and 15 cm forward.
  for (int k = 0; k < 600; ++k) {
    if (k == 300) {
      const std::string t = std::to_string(clock());
      ASSERT_TRUE(sender.Send(t + ",right,,,,,,,,cp=right_ee_cartesian\n" + t + ",right,,,,,,,,activate\n"));
    }
    WristPoseSample sample;
    sample.t = clock();
    sample.side = InputSide::kRight;
    sample.X_OI.translation = Eigen::Vector3d(0.35 + std::clamp(0.3 * (sample.t - 3.2), 0.0, 0.15), -0.2, 1.15);
    ASSERT_TRUE(sender.SendSample(sample)) << sender.last_error();
    if (k == 400) ASSERT_TRUE(sender.Send(std::to_string(clock()) + ",right,nan,0,0,0,0,0,1,\n"));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  mission.join();
  ASSERT_FALSE(summary.is_null());
  EXPECT_EQ(summary["operator"].get<std::string>(), options.operator_input);
  EXPECT_EQ(summary["rejected_input_samples"].get<long>(), 1);
  EXPECT_GE(summary["control_point_switches"].get<int>(), 1);
  // Real time: simulated time kept up with the wall clock, and the mission ended about 1 s
  // after the last sample.
  const double sim_s = summary["sim_time_s"].get<double>();
  EXPECT_GT(sim_s, 4.0);
  EXPECT_LT(sim_s, 10.0);
  EXPECT_GE(summary["wall_time_s"].get<double>(), 0.9 * sim_s);
  ExpectSafe(summary);
  // The pull moved the right end-effector forward (read back from the logged simulator state).
  std::ifstream csv(options.out_dir / "timeseries.csv");
  std::string header, first, line, last;
  std::getline(csv, header);
  std::getline(csv, first);
  while (std::getline(csv, line)) last = line;
  auto column = [&](const std::string& row, const std::string& name) {
    std::stringstream h(header), r(row);
    std::string hc, rc;
    while (std::getline(h, hc, ',') && std::getline(r, rc, ','))
      if (hc == name) return std::stod(rc);
    return std::nan("");
  };
  EXPECT_GT(column(last, "right_ee_x") - column(first, "right_ee_x"), 0.03);
}

}  // namespace
}  // namespace marionette
