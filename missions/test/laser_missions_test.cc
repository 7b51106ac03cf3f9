// The laser-guided missions end to end, with the shipped SpotNet in the loop: rendered head
// camera -> NN -> 3D spot -> behavior tree -> controller -> whole-body IK -> physics; success is
// judged from the simulator by the missions themselves and re-checked here.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "laser_mission_checks.h"

namespace marionette {
namespace {

using testing::ExpectLaserSummary;
using testing::RunMission;

TEST(LaserWaypoints, LeftHandStopsAtEveryOffsetWaypointHoldsWhileTheSpotIsLostAndResumes) {
  // Seed 12: the hand hides two of the waypoints left, the person leads it round (via points).
  const nlohmann::json s = RunMission("laser-waypoints", 12);
  ASSERT_TRUE(s["success"].get<bool>()) << s.dump(2);
  ASSERT_EQ(s["waypoints"].size(), 4u);
  for (const auto& w : s["waypoints"]) EXPECT_LE(w["error_m"].get<double>(), 0.02) << w.dump();
  EXPECT_TRUE(s["held_while_spot_lost"].get<bool>());
  EXPECT_TRUE(s["resumed_after_spot_returned"].get<bool>());
  EXPECT_GE(s["spot_lost_events"].get<int>(), 1);
  EXPECT_GT(s["action_active_s"].value("LeftArmTracking", 0.0), 5.0);
  EXPECT_GE(s["via_points"].get<int>(), 1);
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
