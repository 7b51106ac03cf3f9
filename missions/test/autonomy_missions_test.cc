// The autonomy missions end to end (thesis ch. 6), judged from the simulator.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "marionette/missions/mission.h"

namespace marionette {
namespace {

nlohmann::json RunMission(const std::string& name, std::uint64_t seed, std::map<std::string, std::string> flags = {}) {
  MissionOptions options;
  options.data_dir = MARIONETTE_TEST_DATA_DIR;
  options.seed = seed;
  options.flags = std::move(flags);
  options.out_dir = std::filesystem::temp_directory_path() /
                    ("marionette_" + name + "_" + std::to_string(seed) + (options.flags.empty() ? "" : "_flags"));
  std::filesystem::remove_all(options.out_dir);
  return FindMission(name).Run(options);
}

void ExpectSafe(const nlohmann::json& s) {
  EXPECT_LE(s["max_joint_limit_violation_rad"].get<double>(), 0.0) << s["max_joint_limit_violation_joint"];
  EXPECT_LE(s["max_joint_velocity_ratio"].get<double>(), 1.0) << s["max_joint_velocity_joint"];
  EXPECT_EQ(s["nan_commands"].get<int>(), 0);
  EXPECT_EQ(s["self_collision_cycles"].get<long>(), 0);
  EXPECT_EQ(s["success"].get<bool>(), s["failed_checks"].empty()) << s["failed_checks"];
}

// The thesis's claim (§6.4.1): with manipulability-aware sharing one rope on the hand presses
// all three buttons without a control-point switch, faster than switching between hand, base
// and pelvis; the base and the pelvis did move (the high button needs the pelvis up).
TEST(VtrThreeButtons, OneRopeIsFasterThanSwitchingControlPoints) {
  constexpr std::uint64_t kSeed = 7;
  const nlohmann::json with = RunMission("vtr-three-buttons", kSeed);
  const nlohmann::json without = RunMission("vtr-three-buttons", kSeed, {{"--no-vtr", ""}});
  for (const nlohmann::json* s : {&with, &without}) {
    ExpectSafe(*s);
    EXPECT_TRUE((*s)["success"].get<bool>()) << (*s)["failed_checks"];
    EXPECT_EQ((*s)["buttons_pressed"].get<int>(), 3);
    for (const char* key : {"completion_time_s", "control_point_switches", "buttons_pressed", "min_vtr", "base_travel_m"})
      EXPECT_TRUE(s->contains(key)) << key;
    for (const char* axis : {"x", "y", "z"}) EXPECT_GT((*s)["min_vtr"][axis].get<double>(), 0.0) << axis;
  }
  EXPECT_TRUE(with["vtr_enabled"].get<bool>());
  EXPECT_FALSE(without["vtr_enabled"].get<bool>());
  EXPECT_EQ(with["control_point_switches"].get<int>(), 0);
  EXPECT_GE(without["control_point_switches"].get<int>(), 5);  // base, hand per button, pelvis
  EXPECT_LT(with["completion_time_s"].get<double>(), without["completion_time_s"].get<double>());
  EXPECT_GT(with["base_travel_m"].get<double>(), 1.5);
  EXPECT_GT(with["max_pelvis_rise_m"].get<double>(), 0.03);
  // VTR keeps the arm above the lower threshold it was given, up to what the arm's inertia and
  // the other force components carry it past.
  EXPECT_GT(with["min_vtr"]["x"].get<double>(), with["vtr"]["d"]["x"].get<double>() - 2 * with["vtr"]["delta"]["x"].get<double>());
}

}  // namespace
}  // namespace marionette
