// The laser-guided missions end to end, with the shipped SpotNet in the loop: rendered head
// camera -> NN -> 3D spot -> behavior tree -> controller -> whole-body IK -> physics; success is
// judged from the simulator by the missions themselves and re-checked here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "marionette/missions/mission.h"

namespace marionette {
namespace {

nlohmann::json RunMission(const std::string& name, std::uint64_t seed, const std::filesystem::path& tree = {}) {
  MissionOptions options;
  options.data_dir = MARIONETTE_TEST_DATA_DIR;
  options.seed = seed;
  options.tree = tree;
  options.out_dir = std::filesystem::temp_directory_path() /
                    ("marionette_" + name + "_" + std::to_string(seed) + (tree.empty() ? "" : "_tree"));
  std::filesystem::remove_all(options.out_dir);
  return FindMission(name).Run(options);
}

void ExpectLaserSummary(const nlohmann::json& s) {
  EXPECT_EQ(s["perception"], "nn");
  EXPECT_GT(s["detections_per_s"].get<double>(), 1.0);
  EXPECT_TRUE(s["spot_to_motion_latency_ms"].is_number()) << s["spot_to_motion_latency_samples_ms"];
  EXPECT_LT(s["spot_to_motion_latency_ms"].get<double>(), 500.0);
  EXPECT_TRUE(s["action_active_s"].is_object());
  EXPECT_LE(s["max_joint_limit_violation_rad"].get<double>(), 0.0) << s["max_joint_limit_violation_joint"];
  EXPECT_LE(s["max_joint_velocity_ratio"].get<double>(), 1.0) << s["max_joint_velocity_joint"];
  EXPECT_EQ(s["nan_commands"].get<int>(), 0);
}

TEST(LaserWaypoints, LeftHandStopsAtEveryOffsetWaypointHoldsWhileTheSpotIsLostAndResumes) {
  const nlohmann::json s = RunMission("laser-waypoints", 3);
  ASSERT_TRUE(s["success"].get<bool>()) << s.dump(2);
  ASSERT_EQ(s["waypoints"].size(), 4u);
  for (const auto& w : s["waypoints"]) EXPECT_LE(w["error_m"].get<double>(), 0.02) << w.dump();
  EXPECT_TRUE(s["held_while_spot_lost"].get<bool>());
  EXPECT_TRUE(s["resumed_after_spot_returned"].get<bool>());
  EXPECT_GE(s["spot_lost_events"].get<int>(), 1);
  EXPECT_GT(s["action_active_s"].value("LeftArmTracking", 0.0), 5.0);
  ExpectLaserSummary(s);
}

TEST(LaserWaypoints, EditingTheTreeChangesTheBehaviourWithoutRecompiling) {
  // The shipped tree with its arm branch removed: the head still follows the spot, the arm
  // never moves and the mission fails.
  std::ifstream in(std::string(MARIONETTE_TEST_DATA_DIR) + "/trees/laser/waypoints.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const auto begin = xml.find("<LeftArm "), end = xml.find("/>", begin);
  ASSERT_NE(begin, std::string::npos);
  xml.replace(begin, end + 2 - begin, "<AlwaysSuccess name=\"NoArm\"/>");
  const std::filesystem::path tree = std::filesystem::temp_directory_path() / "marionette_waypoints_no_arm.xml";
  std::ofstream(tree) << xml;
  const nlohmann::json s = RunMission("laser-waypoints", 3, tree);
  EXPECT_FALSE(s["success"].get<bool>());
  EXPECT_FALSE(s["action_active_s"].contains("LeftArmTracking"));
  EXPECT_GT(s["action_active_s"].value("GazeTracking", 0.0), 0.0);
  for (const auto& w : s["waypoints"]) EXPECT_GT(w["error_m"].get<double>(), 0.05);  // the hand stayed home
}

TEST(LaserPath, FollowsThePathAroundTheObstaclesAndStopsOnTheTarget) {
  const nlohmann::json s = RunMission("laser-path", 1);
  ASSERT_TRUE(s["success"].get<bool>()) << s.dump(2);
  EXPECT_LE(s["final_error_m"].get<double>(), 0.10);
  EXPECT_EQ(s["obstacle_contact_cycles"].get<int>(), 0);
  EXPECT_GT(s["action_active_s"].value("BasePlanarTracking", 0.0), 5.0);
  ExpectLaserSummary(s);
}

}  // namespace
}  // namespace marionette
