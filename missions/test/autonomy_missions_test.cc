// The autonomy missions end to end (thesis ch. 6), judged from the simulator.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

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

// The thesis's mass-estimation trial [T 6.4.2] on an unseen mass and seed: the estimate from
// joint torques within 1 % (the thesis: 3.8 %), the block lifted and put back, and the true
// squeeze at the required force once it has settled.
TEST(MassEstimation, EstimatesAnUnknownMassWithinOnePercent) {
  const nlohmann::json s = RunMission("mass-estimation", 31, {{"--mass", "2.7"}, {"--initial-force", "40"}});
  ExpectSafe(s);
  EXPECT_TRUE(s["success"].get<bool>()) << s["failed_checks"];
  EXPECT_DOUBLE_EQ(s["mass_true_kg"].get<double>(), 2.7);
  EXPECT_LT(std::abs(s["mass_error_kg"].get<double>()), 0.01 * 2.7) << s["mass_estimate_kg"];
  EXPECT_NEAR(s["grasp_force_target_n"].get<double>(), 1.4 * s["mass_estimate_kg"].get<double>() * 9.81 / 1.2, 1e-6);
  EXPECT_LT(s["grasp_force_error_max_ratio"].get<double>(), 0.15);
  EXPECT_GE(s["object_detections"].get<int>(), 5);
}

TEST(MassEstimation, BadFlagsAreOneClearError) {
  for (const auto& [flag, value] : std::vector<std::pair<std::string, std::string>>{
           {"--mass", "4.5"}, {"--mass", "0.2"}, {"--mass", "2kg"}, {"--initial-force", "-3"}}) {
    try {
      RunMission("mass-estimation", 1, {{flag, value}});
      ADD_FAILURE() << flag << " " << value << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(flag + " " + value + ": expected a number in"), std::string::npos) << e.what();
    }
  }
}

// [T 6.4.3]: grasp, weigh, carry with the operator's ropes to a seeded target, place.
TEST(BimanualBoxTransport, CarriesAnUnknownMassToTheTargetWithoutDroppingIt) {
  const nlohmann::json s = RunMission("bimanual-box-transport", 23, {{"--mass", "3.1"}});
  ExpectSafe(s);
  EXPECT_TRUE(s["success"].get<bool>()) << s["failed_checks"];
  EXPECT_FALSE(s["dropped"].get<bool>());
  EXPECT_LE(s["grasp_force_error_max_ratio"].get<double>(), 0.15);
  EXPECT_LT(std::abs(s["mass_error_kg"].get<double>()), 0.03);
}

// [T 6.4.4]: the block into the container, then the container (block inside, a mass the robot
// has not seen) to the final place; both weighed from joint torques.
TEST(BlockIntoContainer, BlockGoesInAndTheLoadedContainerToTheFinalPlace) {
  const nlohmann::json s = RunMission("block-into-container", 41);
  ExpectSafe(s);
  EXPECT_TRUE(s["success"].get<bool>()) << s["failed_checks"];
  EXPECT_LE(s["grasp_force_error_max_ratio"].get<double>(), 0.15);
  EXPECT_NEAR(s["block_mass_estimate_kg"].get<double>(), s["block_mass_true_kg"].get<double>(), 0.02);
  EXPECT_NEAR(s["container_mass_estimate_kg"].get<double>(), s["container_mass_true_kg"].get<double>(), 0.026);
}

}  // namespace
}  // namespace marionette
