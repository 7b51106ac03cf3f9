#pragma once
// Shared by the laser mission tests: run a mission with the shipped SpotNet in the loop, and the
// checks every laser mission's summary must pass.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "marionette/missions/mission.h"

namespace marionette::testing {

inline nlohmann::json RunMission(const std::string& name, std::uint64_t seed, const std::filesystem::path& tree = {}) {
  MissionOptions options;
  options.data_dir = MARIONETTE_TEST_DATA_DIR;
  options.seed = seed;
  options.tree = tree;
  options.out_dir = std::filesystem::temp_directory_path() /
                    ("marionette_" + name + "_" + std::to_string(seed) + (tree.empty() ? "" : "_tree"));
  std::filesystem::remove_all(options.out_dir);
  return FindMission(name).Run(options);
}

inline void ExpectLaserSummary(const nlohmann::json& s) {
  EXPECT_EQ(s["perception"], "nn");
  EXPECT_GT(s["detections_per_s"].get<double>(), 1.0);
  EXPECT_TRUE(s["spot_to_motion_latency_ms"].is_number()) << s["spot_to_motion_latency_samples_ms"];
  EXPECT_LT(s["spot_to_motion_latency_ms"].get<double>(), 500.0);
  EXPECT_TRUE(s["action_active_s"].is_object());
  EXPECT_LE(s["max_joint_limit_violation_rad"].get<double>(), 0.0) << s["max_joint_limit_violation_joint"];
  EXPECT_LE(s["max_joint_velocity_ratio"].get<double>(), 1.0) << s["max_joint_velocity_joint"];
  EXPECT_EQ(s["nan_commands"].get<int>(), 0);
}

}  // namespace marionette::testing
