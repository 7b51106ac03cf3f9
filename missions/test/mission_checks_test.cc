#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "marionette/missions/mission_checks.h"
#include "marionette/missions/mission_sweep.h"

namespace marionette {
namespace {

TEST(MissionChecks, SuccessIsEveryCheckPassedAndFailuresAreNamed) {
  MissionChecks checks;
  EXPECT_FALSE(checks.all_passed());  // nothing checked is not a success
  checks.AddAtMost("pelvis_at_target", 0.04, 0.10, "m");
  checks.AddAtLeast("button_pressed", 0.006, 0.007, "m");
  checks.Add("operator_finished", true, "every phase completed");
  EXPECT_FALSE(checks.all_passed());
  EXPECT_EQ(checks.failed(), std::vector<std::string>{"button_pressed"});
  EXPECT_TRUE(checks.Passed("pelvis_at_target"));
  EXPECT_FALSE(checks.Passed("no_such_check"));
  const nlohmann::json j = checks.ToJson();
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[0]["measured"], "0.04 m <= 0.1 m");
  EXPECT_EQ(j[1]["passed"], false);
  checks.AddAtLeast("button_pressed", 0.008, 0.007, "m");  // replaced by name, order kept
  EXPECT_TRUE(checks.all_passed());
  EXPECT_EQ(checks.checks().size(), 3u);
  EXPECT_EQ(checks.checks()[1].name, "button_pressed");
}

TEST(MissionChecks, NanAndInfinityFail) {
  MissionChecks checks;
  checks.AddAtMost("speed", std::numeric_limits<double>::quiet_NaN(), 1.0);
  checks.AddAtLeast("travel", std::numeric_limits<double>::quiet_NaN(), 0.0);
  checks.AddAtMost("error", std::numeric_limits<double>::infinity(), 1.0);
  EXPECT_EQ(checks.failed().size(), 3u);
  EXPECT_EQ(checks.checks()[0].measured, "nan <= 1");
}

TEST(MissionSweep, SeedListsRangesAndErrors) {
  EXPECT_EQ(ParseSeedList("3"), (std::vector<std::uint64_t>{3}));
  EXPECT_EQ(ParseSeedList("1-3,7,10-11"), (std::vector<std::uint64_t>{1, 2, 3, 7, 10, 11}));
  EXPECT_EQ(ParseSeedList("0-0"), (std::vector<std::uint64_t>{0}));
  for (const char* bad : {"", "5-3", "a", "1-", "-2", "1,,2", "1-2-3", "1.5", "99999999999999999999"}) {
    try {
      ParseSeedList(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("--seeds"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(ParseSeedList("0-200000"), std::invalid_argument);
}

TEST(MissionSweep, RowsFromSummariesAndTheSweepSummary) {
  const nlohmann::json ok = {{"success", true},           {"failed_checks", nlohmann::json::array()},
                             {"sim_time_s", 20.0},        {"wall_time_s", 2.0},
                             {"max_joint_velocity_ratio", 0.8}, {"max_joint_velocity_joint", "torso_yaw"},
                             {"self_collision_cycles", 0}, {"forbidden_contact_cycles", 0}};
  nlohmann::json touched = ok;
  touched["success"] = false;
  touched["failed_checks"] = {"no_brick_touched"};
  touched["forbidden_contact_cycles"] = 5;
  touched["max_joint_velocity_ratio"] = 1.02;
  touched["max_joint_velocity_joint"] = "j_arm2_1";
  std::vector<SweepRow> rows = {SweepRowFromSummary(1, 0, ok), SweepRowFromSummary(2, 3, touched),
                                SweepRowFromSummary(3, 1, nullptr), SweepRowFromSummary(4, -1, nullptr),
                                SweepRowFromSummary(5, 3, ok)};  // summary says success, exit code does not
  EXPECT_TRUE(rows[0].success);
  EXPECT_EQ(rows[1].failed_checks, std::vector<std::string>{"no_brick_touched"});
  EXPECT_EQ(rows[2].failed_checks, std::vector<std::string>{"no_summary"});
  EXPECT_EQ(rows[3].failed_checks, std::vector<std::string>{"timed_out"});
  EXPECT_FALSE(rows[4].success);
  EXPECT_EQ(rows[4].failed_checks, std::vector<std::string>{"unexplained"});
  const nlohmann::json s = SweepSummary("tpo-button-blocking-link", "1-5", rows, 10.0, 2);
  EXPECT_EQ(s["runs"], 5);
  EXPECT_EQ(s["successes"], 1);
  EXPECT_DOUBLE_EQ(s["success_rate"].get<double>(), 0.2);
  EXPECT_EQ(s["failed_seeds"], nlohmann::json({2, 3, 4, 5}));
  EXPECT_EQ(s["failed_check_counts"]["no_brick_touched"], 1);
  EXPECT_DOUBLE_EQ(s["max_joint_velocity_ratio"].get<double>(), 1.02);
  EXPECT_EQ(s["max_joint_velocity_joint"], "j_arm2_1");
  EXPECT_EQ(s["forbidden_contact_cycles"], 5);
  const auto file = std::filesystem::temp_directory_path() / "marionette_sweep_table_test.csv";
  WriteSweepTable(file, rows);
  std::ifstream in(file);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 6);
}

}  // namespace
}  // namespace marionette
