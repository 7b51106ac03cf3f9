// The assistive missions end to end (SpotNet on the workspace camera in the loop): the summary's
// contract, success judged from the simulator, the plots of the thesis's layout, and --user
// validated. One user and seed per mission here (about a minute each); sweeps cover the rest.
#include <gtest/gtest.h>

#include <filesystem>

#include "marionette/missions/mission.h"

namespace marionette {
namespace {

nlohmann::json RunMission(const std::string& name, int user, std::uint64_t seed) {
  MissionOptions options;
  options.data_dir = MARIONETTE_TEST_DATA_DIR;
  options.out_dir = std::filesystem::temp_directory_path() / ("marionette_" + name + "_test");
  options.seed = seed;
  options.flags["--user"] = std::to_string(user);
  return FindMission(name).Run(options);
}

void ExpectContract(const nlohmann::json& s) {
  for (const char* key : {"success", "dwell_goals", "keyboard_presses", "plans", "plan_time_ms_median", "plan_failures",
                          "min_user_clearance_m", "completion_time_s"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_TRUE(s["success"].get<bool>()) << s["failed_checks"] << "\n" << s["checks"].dump(1) << "\n" << s["user_actions"];
  EXPECT_GE(s["dwell_goals"].get<int>(), 1);
  EXPECT_GE(s["keyboard_presses"].get<int>(), 3);
  EXPECT_GE(s["plans"].get<int>(), 1);
  EXPECT_GT(s["min_user_clearance_m"].get<double>(), 0.0);
  EXPECT_LT(s["plan_time_ms_median"].get<double>(), 50.0);
}

TEST(AssistiveMissions, BlockIntoTheContainer) {
  const nlohmann::json s = RunMission("assist-block", 1, 1);
  ExpectContract(s);
  const auto dir = std::filesystem::temp_directory_path() / "marionette_assist-block_test";
  for (const char* png : {"laser_position.png", "ee_position.png", "ee_orientation.png", "ee_linear_velocity.png",
                          "ee_angular_velocity.png", "gripper.png", "camera.png"})
    EXPECT_TRUE(std::filesystem::exists(dir / png)) << png;
}

TEST(AssistiveMissions, BreadHeldWhileTheUserCuts) {
  const nlohmann::json s = RunMission("assist-bread", 2, 11);
  ExpectContract(s);
  EXPECT_LT(s["held_end_motion_m"].get<double>(), 0.015);
}

TEST(AssistiveMissions, UserMustBeOneToFour) {
  MissionOptions options;
  options.data_dir = MARIONETTE_TEST_DATA_DIR;
  options.out_dir = std::filesystem::temp_directory_path() / "marionette_assist_user_test";
  options.flags["--user"] = "5";
  try {
    FindMission("assist-block").Run(options);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--user"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace marionette
