// The haptics study (thesis ch. 5) end to end: haptic-bottle in the three conditions through
// `RunHapticsStudy`, judged from the simulator; the boards of B and C are the firmware's logic
// on loopback UDP, driven by the controller's haptics link.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "marionette/missions/haptics_study.h"
#include "marionette/missions/mission.h"

namespace marionette {
namespace {

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("marionette_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(HapticsStudy, OneTrialPerConditionSucceedsAndFillsTheThesisTable) {
  HapticsStudyOptions o;
  o.out_dir = TempDir("haptics_study");
  o.data_dir = MARIONETTE_TEST_DATA_DIR;
  o.trials = 1;
  o.first_seed = 37;  // not one of the seeds the mission was tuned on
  const nlohmann::json s = RunHapticsStudy(o);
  const nlohmann::json& c = s["conditions"];
  for (const char* name : {"A", "B", "C"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(c[name]["successes"].get<int>(), 1) << s["table"].dump(1);
    EXPECT_EQ(c[name]["failures"].get<int>(), 0);
    EXPECT_GT(c[name]["completion_time_s"]["mean"].get<double>(), 20.0);
  }
  // A: a second person on voice commands, no boards; B, C: ring buttons over the protocol.
  EXPECT_EQ(c["A"]["button_presses"].get<int>(), 0);
  EXPECT_EQ(c["A"]["haptic_messages_sent"].get<int>(), 0);
  for (const char* name : {"B", "C"}) {
    EXPECT_GE(c[name]["button_presses"].get<int>(), 14) << name;  // at least one press per command
    EXPECT_GT(c[name]["haptic_messages_sent"].get<int>(), 2 * 50 * 20) << name;  // 50 Hz, both arms, > 20 s
  }
  // Same scene, same person: feeling the acknowledgements and the grasp beats looking for them.
  EXPECT_LT(c["C"]["completion_time_s"]["mean"].get<double>(), c["B"]["completion_time_s"]["mean"].get<double>());
  for (const nlohmann::json& row : s["table"]) {
    const std::string dir = (o.out_dir / row["condition"].get<std::string>() / "trial-01").string();
    std::ifstream in(dir + "/summary.json");
    ASSERT_TRUE(in) << dir;
    const nlohmann::json run = nlohmann::json::parse(in);
    EXPECT_EQ(run["condition"], row["condition"]);
    EXPECT_NEAR(run["completion_time_s"].get<double>(), row["completion_time_s"].get<double>(), 1e-9);
    EXPECT_LE(run["max_joint_limit_violation_rad"].get<double>(), 0.0);
    EXPECT_LE(run["max_joint_velocity_ratio"].get<double>(), 1.0);
    EXPECT_EQ(run["nan_commands"].get<int>(), 0);
  }
  std::ifstream table(o.out_dir / "table.md");
  std::stringstream text;
  text << table.rdbuf();
  EXPECT_NE(text.str().find("| **C** |"), std::string::npos) << text.str();
  EXPECT_TRUE(std::filesystem::file_size(o.out_dir / "completion_times.png") > 1000);
}

TEST(HapticBottle, BadOptionsAreClearErrors) {
  MissionOptions options;
  options.data_dir = MARIONETTE_TEST_DATA_DIR;
  options.out_dir = TempDir("haptic_bottle_bad");
  options.flags = {{"--condition", "D"}};
  try {
    FindMission("haptic-bottle").Run(options);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--condition 'D'"), std::string::npos) << e.what();
  }
  options.flags = {{"--condition", "B"}};
  options.haptics = "udp:127.0.0.1:9";
  try {
    FindMission("haptic-bottle").Run(options);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--haptics"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace marionette
