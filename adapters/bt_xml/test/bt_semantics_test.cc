// Whole trees in XML, run as `marionette bt run` does (TickOnce until not RUNNING, the clock
// advanced 10 ms per tick): status, tick count and root blackboard, including the example
// trees in data/trees.

#include <gtest/gtest.h>

#include <filesystem>

#include "marionette/bt_xml/bt_xml.h"

namespace marionette::bt_xml {
namespace {

struct RunResult {
  bt::NodeStatus status = bt::NodeStatus::kIdle;
  int ticks = 0;
  std::shared_ptr<bt::Blackboard> blackboard;
};

RunResult Run(const bt::TreeDocument& doc, int max_ticks = 1000) {
  bt::Factory factory;
  bt::ManualClock clock;
  bt::TreeOptions options;
  options.clock = &clock;
  bt::Tree tree = bt::BuildTree(doc, factory, options);
  RunResult r;
  while (r.ticks < max_ticks) {
    r.status = tree.TickOnce();
    ++r.ticks;
    if (r.status != bt::NodeStatus::kRunning) break;
    clock.Advance(std::chrono::milliseconds(10));
  }
  r.blackboard = tree.root_blackboard();
  return r;
}

RunResult RunText(const std::string& body, int max_ticks = 1000) {
  return Run(ParseDocument("<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">" + body + "</root>"), max_ticks);
}

RunResult RunExample(const std::string& name, int max_ticks = 1000) {
  return Run(LoadDocument(std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "trees" / name), max_ticks);
}

double Number(const RunResult& r, const std::string& key) { return r.blackboard->Get<double>(key).value(); }

TEST(BtExamples, Basics) {
  const RunResult r = RunExample("basics.xml");
  EXPECT_EQ(r.status, bt::NodeStatus::kSuccess);
  EXPECT_EQ(r.ticks, 1);
  EXPECT_EQ(Number(r, "count"), 3);
  EXPECT_EQ(r.blackboard->GetEntry("answer")->value.string_value(), "42");
  EXPECT_EQ(r.blackboard->GetEntry("ratio")->value.double_value(), 0.75);
  EXPECT_EQ(r.blackboard->GetEntry("greeting")->value.string_value(), "hello world");
}

TEST(BtExamples, Subtrees) {
  const RunResult r = RunExample("subtrees.xml");
  EXPECT_EQ(r.status, bt::NodeStatus::kSuccess);
  EXPECT_EQ(Number(r, "target"), 6);
  EXPECT_EQ(Number(r, "speed"), 0.5);
  EXPECT_EQ(Number(r, "shared"), 2);
  EXPECT_EQ(r.blackboard->GetEntry("local"), nullptr);
  EXPECT_EQ(r.blackboard->GetEntry("_step"), nullptr);
}

TEST(BtExamples, Timers) {
  const RunResult r = RunExample("timers.xml");
  EXPECT_EQ(r.status, bt::NodeStatus::kSuccess);
  EXPECT_EQ(r.ticks, 18);
  EXPECT_EQ(Number(r, "timed_out"), 1);
  EXPECT_EQ(Number(r, "done"), 1);
}

TEST(BtExamples, Conditions) {
  const RunResult r = RunExample("conditions.xml");
  EXPECT_EQ(r.status, bt::NodeStatus::kSuccess);
  EXPECT_EQ(r.ticks, 5);
  EXPECT_EQ(Number(r, "battery"), 50);
  EXPECT_EQ(Number(r, "halted"), 1);
  EXPECT_EQ(Number(r, "skipped"), 1);
  EXPECT_EQ(Number(r, "ok"), 1);
  EXPECT_EQ(Number(r, "post"), 1);
}

TEST(BtExamples, ParallelAndSwitch) {
  const RunResult r = RunExample("parallel_switch.xml");
  EXPECT_EQ(r.status, bt::NodeStatus::kSuccess);
  EXPECT_EQ(r.ticks, 4);
  EXPECT_EQ(Number(r, "attempts"), 3);
  EXPECT_EQ(r.blackboard->GetEntry("branch")->value.string_value(), "fast");
}

TEST(BtExamples, IncludeAndInfiniteLoop) {
  const RunResult r = RunExample("include_main.xml", 25);
  EXPECT_EQ(r.status, bt::NodeStatus::kRunning);
  EXPECT_EQ(r.ticks, 25);
  EXPECT_EQ(Number(r, "laps"), 25);
}

TEST(BtSemantics, PortsCreateTypedEntriesAtLoad) {
  // As the reference, the loader creates entries for remapped ports; never written, they stay empty.
  const RunResult r = RunText(R"(<BehaviorTree ID="Main"><Sequence>
      <SetBlackboard value="{nothing}" output_key="copy" _skipIf="true"/>
      <Script code="n := 1"/></Sequence></BehaviorTree>)");
  EXPECT_EQ(r.status, bt::NodeStatus::kSuccess);
  ASSERT_NE(r.blackboard->GetEntry("nothing"), nullptr);
  EXPECT_TRUE(r.blackboard->GetEntry("nothing")->value.empty());
}

TEST(BtSemantics, ReactiveSequenceReticksEveryTick) {
  const RunResult r = RunText(R"(<BehaviorTree ID="Main"><Sequence>
      <Script code="n := 0"/>
      <ReactiveSequence>
        <Script code="n += 1"/>
        <Sleep msec="30"/>
      </ReactiveSequence></Sequence></BehaviorTree>)");
  EXPECT_EQ(r.status, bt::NodeStatus::kSuccess);
  EXPECT_EQ(r.ticks, 4);  // t = 0, 10, 20, 30
  EXPECT_EQ(Number(r, "n"), 4);
}

TEST(BtSemantics, SequenceWithMemoryKeepsItsPlaceAcrossRetries) {
  const RunResult r = RunText(R"(<BehaviorTree ID="Main"><Sequence>
      <Script code="a := 0; b := 0"/>
      <RetryUntilSuccessful num_attempts="4">
        <SequenceWithMemory>
          <Script code="a += 1"/>
          <Script code="b += 1"/>
          <ScriptCondition code="b &gt;= 3"/>
        </SequenceWithMemory>
      </RetryUntilSuccessful></Sequence></BehaviorTree>)");
  // As the reference: after a failure the SequenceWithMemory keeps its place (the condition),
  // and a completed child is reset without a halt, so every retry re-runs only the condition.
  // All synchronous: one tick.
  EXPECT_EQ(r.status, bt::NodeStatus::kFailure);
  EXPECT_EQ(r.ticks, 1);
  EXPECT_EQ(Number(r, "a"), 1);
  EXPECT_EQ(Number(r, "b"), 1);
}

TEST(BtSemantics, TickErrorIsThrownWithTheLine) {
  bt::Factory factory;
  bt::Tree tree = ParseTree(R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
  <Sequence>
    <Script code="x := 1"/>
    <Script name="oops" code="x := 'text'"/>
  </Sequence></BehaviorTree></root>)",
                            factory);
  try {
    tree.TickOnce();
    FAIL();
  } catch (const bt::NodeExecutionError& e) {
    EXPECT_EQ(std::string(e.what()).substr(0, 36), "<text>:4: node 'oops' (Script): Erro") << e.what();
  }
}

}  // namespace
}  // namespace marionette::bt_xml
