#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "marionette/missions/mission.h"

namespace marionette {
namespace {

// End-to-end: the mission plays in MuJoCo and must succeed from the simulator's own state for
// seeds it was not tuned on; its report files must exist.
class ReachDemoTest : public ::testing::TestWithParam<int> {};

TEST_P(ReachDemoTest, TouchesAllFourPointsWithinLimits) {
  MissionOptions options;
  options.data_dir = MARIONETTE_TEST_DATA_DIR;
  options.seed = GetParam();
  options.out_dir = std::filesystem::temp_directory_path() / ("marionette_reach_demo_" + std::to_string(GetParam()));
  std::filesystem::remove_all(options.out_dir);
  const nlohmann::json summary = FindMission("reach-demo").Run(options);
  EXPECT_TRUE(summary["success"].get<bool>()) << summary.dump(2);
  EXPECT_EQ(summary["targets_touched"].get<int>(), 4);
  for (const auto& target : summary["targets"]) EXPECT_LE(target["min_distance_m"].get<double>(), 0.01);
  EXPECT_LE(summary["max_joint_limit_violation_rad"].get<double>(), 0.0);
  EXPECT_LE(summary["max_joint_velocity_ratio"].get<double>(), 1.0);
  EXPECT_EQ(summary["robot_table_collision_cycles"].get<int>(), 0);
  EXPECT_EQ(summary["nan_commands"].get<int>(), 0);
  EXPECT_GE(summary["min_base_edge_distance_m"].get<double>(), 0.55);
  for (const char* file : {"summary.json", "timeseries.csv", "report.html"})
    EXPECT_TRUE(std::filesystem::exists(options.out_dir / file)) << file;
}

INSTANTIATE_TEST_SUITE_P(Seeds, ReachDemoTest, ::testing::Values(1, 7, 12345));

TEST(ReachDemo, IsDeterministicForAFixedSeed) {
  MissionOptions options;
  options.data_dir = MARIONETTE_TEST_DATA_DIR;
  options.seed = 3;
  std::vector<nlohmann::json> runs;
  for (int k = 0; k < 2; ++k) {
    options.out_dir = std::filesystem::temp_directory_path() / ("marionette_reach_demo_det_" + std::to_string(k));
    runs.push_back(FindMission("reach-demo").Run(options));
  }
  EXPECT_EQ(runs[0]["sim_time_s"], runs[1]["sim_time_s"]);
  EXPECT_EQ(runs[0]["targets"], runs[1]["targets"]);
  EXPECT_EQ(runs[0]["table"], runs[1]["table"]);
  std::ifstream a(std::filesystem::temp_directory_path() / "marionette_reach_demo_det_0/timeseries.csv");
  std::ifstream b(std::filesystem::temp_directory_path() / "marionette_reach_demo_det_1/timeseries.csv");
  const std::string csv_a((std::istreambuf_iterator<char>(a)), {}), csv_b((std::istreambuf_iterator<char>(b)), {});
  EXPECT_FALSE(csv_a.empty());
  EXPECT_TRUE(csv_a == csv_b) << "time series differ between two runs with the same seed";
}

TEST(ReachDemo, DifferentSeedsMoveTheTable) {
  MissionOptions options;
  options.data_dir = MARIONETTE_TEST_DATA_DIR;
  options.out_dir = std::filesystem::temp_directory_path() / "marionette_reach_demo_seed_a";
  options.seed = 100;
  const nlohmann::json a = FindMission("reach-demo").Run(options);
  options.seed = 101;
  options.out_dir = std::filesystem::temp_directory_path() / "marionette_reach_demo_seed_b";
  const nlohmann::json b = FindMission("reach-demo").Run(options);
  EXPECT_NE(a["table"], b["table"]);
  EXPECT_TRUE(a["success"].get<bool>() && b["success"].get<bool>()) << a.dump() << b.dump();
}

TEST(Missions, UnknownMissionListsValidNames) {
  try {
    FindMission("no-such-mission");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reach-demo"), std::string::npos);
  }
}

}  // namespace
}  // namespace marionette
