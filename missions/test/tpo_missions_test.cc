#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "marionette/missions/mission.h"

namespace marionette {
namespace {

nlohmann::json RunMission(const std::string& name, std::uint64_t seed, const std::filesystem::path& operator_csv = {}) {
  MissionOptions options;
  options.data_dir = MARIONETTE_TEST_DATA_DIR;
  options.seed = seed;
  options.operator_csv = operator_csv;
  options.out_dir = std::filesystem::temp_directory_path() / ("marionette_" + name + "_" + std::to_string(seed));
  std::filesystem::remove_all(options.out_dir);
  return FindMission(name).Run(options);
}

void ExpectSafe(const nlohmann::json& s) {
  EXPECT_LE(s["max_joint_limit_violation_rad"].get<double>(), 0.0) << s["max_joint_limit_violation_joint"];
  EXPECT_LE(s["max_joint_velocity_ratio"].get<double>(), 1.0) << s["max_joint_velocity_joint"];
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
INSTANTIATE_TEST_SUITE_P(Seeds, TpoTeaching, ::testing::Values(2, 9));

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
INSTANTIATE_TEST_SUITE_P(Seeds, TpoButton, ::testing::Values(3, 12));

// A hand-written recording with wild motions, gaps and garbage rows drives a TPO mission:
// nothing may exceed a limit, no NaN may reach the robot, garbage is counted, stale input
// stops the robot in time.
TEST(TpoOperatorCsv, WildRecordingIsSafe) {
  const auto path = std::filesystem::temp_directory_path() / "marionette_wild_operator.csv";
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
  const nlohmann::json s = RunMission("tpo-arms-workspace", 1, path);
  ExpectSafe(s);
  EXPECT_EQ(s["rejected_input_samples"].get<int>(), garbage);
  EXPECT_GE(s["stale_input_events"].get<int>(), 1);
  EXPECT_LE(s["max_stale_stop_time_s"].get<double>(), 0.2 + 0.02);
  EXPECT_GE(s["control_point_switches"].get<int>(), 3);
  EXPECT_EQ(s["rejected_operator_events"].get<int>(), 1);  // cp=no_such_point
  EXPECT_FALSE(s["success"].get<bool>());  // an open-loop recording does not do the task
}

}  // namespace
}  // namespace marionette
