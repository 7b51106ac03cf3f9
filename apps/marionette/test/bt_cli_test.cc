// `marionette bt ...` and `marionette bench bt`: the command-line contract (JSON shapes, tick
// counts, exit codes, error lines), run on the real binary.

#include <gtest/gtest.h>

#include "cli_runner.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

namespace {

using nlohmann::json;

using marionette::testing::RunCli;
using marionette::testing::WriteFile;
using Output = marionette::testing::CliOutput;

std::string Tree(const std::string& name) {
  return (std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "trees" / name).string();
}


TEST(CliBtRun, PrintsStatusTicksAndTypedBlackboard) {
  const Output o = RunCli("bt run " + Tree("basics.xml"));
  ASSERT_EQ(o.status, 0) << o.err;
  const json j = json::parse(o.out);
  EXPECT_EQ(j["status"], "SUCCESS");
  EXPECT_EQ(j["ticks"], 1);
  EXPECT_TRUE(j["blackboard"]["count"].is_number_integer());
  EXPECT_EQ(j["blackboard"]["count"], 3);
  EXPECT_EQ(j["blackboard"]["answer"], "42");  // SetBlackboard stores text
  EXPECT_EQ(j["blackboard"]["ratio"], 0.75);
  EXPECT_EQ(j["blackboard"]["greeting"], "hello world");
}

TEST(CliBtRun, TickPeriodDrivesTheClockAndMaxTicksStops) {
  const json fast = json::parse(RunCli("bt run " + Tree("timers.xml")).out);
  EXPECT_EQ(fast["ticks"], 18);  // 10 ms per tick: Timeout at 120 ms, Delay until 170 ms
  const json slow = json::parse(RunCli("bt run " + Tree("timers.xml") + " --tick-period-ms 20").out);
  EXPECT_EQ(slow["ticks"], 10);  // 20 ms per tick: the Timeout at tick 7 (120 ms), 180 >= 170 ms at tick 10
  const Output loop = RunCli("bt run " + Tree("include_main.xml") + " --max-ticks 7");
  ASSERT_EQ(loop.status, 0) << loop.err;
  const json j = json::parse(loop.out);
  EXPECT_EQ(j["status"], "RUNNING");
  EXPECT_EQ(j["ticks"], 7);
  EXPECT_EQ(j["blackboard"]["laps"], 7);
}

TEST(CliBtRun, BadTreesFailWithFileLineAndNode) {
  const auto bad = WriteFile("bt_cli_bad.xml",
                             "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"M\">\n<Sequence>\n"
                             "<Delay delay_msec=\"5\"><AlwaysSuccess/><AlwaysFailure/></Delay>\n"
                             "</Sequence></BehaviorTree></root>");
  const Output o = RunCli("bt run " + bad.string());
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find(bad.string() + ":4: node 'Delay' (Delay): the decorator 'Delay' must have exactly 1 child"),
            std::string::npos)
      << o.err;
  const auto runtime = WriteFile("bt_cli_runtime.xml",
                                 "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">\n"
                                 "<Script name=\"s\" code=\"y := nope * 2\"/></BehaviorTree></root>");
  const Output r = RunCli("bt run " + runtime.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(runtime.string() + ":2: node 's' (Script): Error in script"), std::string::npos) << r.err;
  EXPECT_EQ(RunCli("bt run /nonexistent.xml").status, 1);
  EXPECT_EQ(RunCli("bt run " + Tree("basics.xml") + " --max-ticks x").status, 1);
}

TEST(CliBtValidate, ReportsTheTreeOrTheError) {
  const Output ok = RunCli("bt validate " + Tree("subtrees.xml"));
  ASSERT_EQ(ok.status, 0) << ok.err;
  const json j = json::parse(ok.out);
  EXPECT_EQ(j["valid"], true);
  EXPECT_EQ(j["main_tree"], "Main");
  EXPECT_EQ(j["subtree_instances"], 3);
  const auto bad = WriteFile("bt_cli_unknown.xml",
                             "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">\n<Fly/></BehaviorTree></root>");
  const Output o = RunCli("bt validate " + bad.string());
  EXPECT_EQ(o.status, 1);
  EXPECT_NE(o.err.find(":2: node 'Fly' (Fly): unknown node type 'Fly'"), std::string::npos) << o.err;
}

TEST(CliBtNodes, PrintsTheTreeNodesModel) {
  const Output o = RunCli("bt nodes");
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_NE(o.out.find("<TreeNodesModel>"), std::string::npos);
  EXPECT_NE(o.out.find("<Decorator ID=\"InfiniteLoop\"/>"), std::string::npos);
  EXPECT_NE(o.out.find("<input_port name=\"num_cycles\" type=\"int\">"), std::string::npos);
}

TEST(CliBtLog, WritesAndReplaysAGroot2Log) {
  const auto log = std::filesystem::temp_directory_path() / "bt_cli_test.btlog";
  ASSERT_EQ(RunCli("bt run " + Tree("timers.xml") + " --log " + log.string()).status, 0);
  const Output o = RunCli("bt replay " + log.string() + " --at-ms 50");
  ASSERT_EQ(o.status, 0) << o.err;
  const json j = json::parse(o.out);
  EXPECT_GT(j["transitions"].size(), 10u);
  EXPECT_EQ(j["transitions"][0]["status"], "RUNNING");
  EXPECT_EQ(j["statuses_at"]["by_uid"]["5"], "RUNNING");  // the Sleep inside the Timeout
}

TEST(CliBenchBt, ReportsNanosecondsPerLeafUnderTheTargets) {
  const Output o = RunCli("bench bt --runs 3");
  ASSERT_EQ(o.status, 0) << o.err;
  const json j = json::parse(o.out);
  for (const char* k : {"sequence", "reactive_sequence", "script_condition"}) {
    EXPECT_GT(j[k]["ns_per_leaf"].get<double>(), 0.0);
    EXPECT_LT(j[k]["ns_per_leaf"].get<double>(), j["targets_ns_per_leaf_max"][k].get<double>()) << k;
  }
}

}  // namespace
