// Every builtin node type and every pre/post condition through success, failure, running and
// halt, with BehaviorTree.CPP 4.x's tick semantics.

#include <gtest/gtest.h>

#include "bt_test_helpers.h"
#include "marionette/core/bt/builtin_nodes.h"

namespace marionette::bt {
namespace {

using testing::Harness;
using testing::N;
using testing::T;

constexpr NodeStatus kSuccess = NodeStatus::kSuccess;
constexpr NodeStatus kFailure = NodeStatus::kFailure;
constexpr NodeStatus kRunning = NodeStatus::kRunning;
constexpr NodeStatus kSkipped = NodeStatus::kSkipped;

NodeDescription Act(const std::string& name, int ticks = 0, const std::string& result = "SUCCESS") {
  return N("Act", {{"name", name}, {"ticks", std::to_string(ticks)}, {"result", result}});
}
NodeDescription Cond(const std::string& name, const std::string& value) {
  return N("Cond", {{"name", name}, {"value", value}});
}
NodeDescription Script(const std::string& code) { return N("Script", {{"code", code}}); }

//------------------------------------------------------------------------------------------
// Controls

TEST(BtSequence, TicksChildrenInOrderAndResumesTheRunningOne) {
  Harness h;
  h.Build(N("Sequence", {}, {Act("A"), Act("B", 2), Act("C")}));
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "A:start B:start");
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "B:run");
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Events(), "B:run C:start");
  EXPECT_EQ(h.tree->root()->status(), NodeStatus::kIdle);  // a completed root is reset
}

TEST(BtSequence, FailureStopsAndRestartsFromTheFirstChild) {
  Harness h;
  h.Build(N("Sequence", {}, {Act("A"), Act("B", 0, "FAILURE"), Act("C")}));
  EXPECT_EQ(h.Tick(), kFailure);
  EXPECT_EQ(h.Events(), "A:start B:start");
  EXPECT_EQ(h.Tick(), kFailure);
  EXPECT_EQ(h.Events(), "A:start B:start");
}

TEST(BtSequence, HaltPropagatesToTheRunningChild) {
  Harness h;
  h.Build(N("Sequence", {}, {Act("A"), Act("B", 5)}));
  EXPECT_EQ(h.Tick(), kRunning);
  h.Events();
  h.tree->HaltTree();
  EXPECT_EQ(h.Events(), "B:halt");
  for (const auto& node : h.tree->nodes()) EXPECT_EQ(node->status(), NodeStatus::kIdle);
}

TEST(BtSequenceWithMemory, KeepsItsPlaceAfterAFailure) {
  Harness h;
  h.Build(N("SequenceWithMemory", {}, {Act("A"), Act("B", 0, "{r}")}));
  h.bb().Set("r", std::string("FAILURE"));
  // A completes synchronously: the node asks for an immediate re-tick (wake-up), within one TickOnce.
  EXPECT_EQ(h.Tick(), kFailure);
  EXPECT_EQ(h.Events(), "A:start B:start");
  h.bb().Set("r", std::string("SUCCESS"));
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Events(), "B:start");  // A is not ticked again
}

TEST(BtReactiveSequence, ReticksConditionsAndHaltsTheRunningChildOnFailure) {
  Harness h;
  h.Build(N("ReactiveSequence", {}, {Cond("C", "{ok}"), Act("A", 5)}));
  h.bb().Set("ok", true);
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "C:cond A:start");
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "C:cond A:run");
  h.bb().Set("ok", false);
  EXPECT_EQ(h.Tick(), kFailure);
  EXPECT_EQ(h.Events(), "C:cond A:halt");
}

TEST(BtReactiveSequence, AnEarlierAsyncChildIsRestartedAndTheLaterHalted) {
  Harness h;
  h.Build(N("ReactiveSequence", {}, {Act("A", 1), Act("B", 1)}));
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "A:start");
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "A:run B:start");
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "A:start B:halt");
}

TEST(BtFallback, TriesChildrenUntilOneSucceeds) {
  Harness h;
  h.Build(N("Fallback", {}, {Act("A", 0, "FAILURE"), Act("B", 1), Act("C")}));
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "A:start B:start");
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Events(), "B:run");
  Harness all_fail;
  all_fail.Build(N("Fallback", {}, {Act("A", 0, "FAILURE"), Act("B", 0, "FAILURE")}));
  EXPECT_EQ(all_fail.Tick(), kFailure);
}

TEST(BtReactiveFallback, ASucceedingConditionHaltsTheRunningChild) {
  Harness h;
  h.Build(N("ReactiveFallback", {}, {Cond("C", "{done}"), Act("A", 5)}));
  h.bb().Set("done", false);
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "C:cond A:start");
  h.bb().Set("done", true);
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Events(), "C:cond A:halt");
}

TEST(BtParallel, SucceedsAtTheSuccessCountAndHaltsTheRest) {
  Harness h;
  h.Build(N("Parallel", {{"success_count", "2"}}, {Act("A", 1), Act("B", 2), Act("C", 3)}));
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "A:start B:start C:start");
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "A:run B:run C:run");
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Events(), "B:run C:halt");
}

TEST(BtParallel, FailsAtTheFailureCountOrWhenSuccessIsUnreachable) {
  Harness h;
  h.Build(N("Parallel", {{"failure_count", "1"}}, {Act("A", 1, "FAILURE"), Act("B", 3)}));
  EXPECT_EQ(h.Tick(), kRunning);
  h.Events();
  EXPECT_EQ(h.Tick(), kFailure);
  EXPECT_EQ(h.Events(), "A:run B:halt");
  // Default success_count -1: all must succeed; failure_count 2 not reached but one failure
  // already makes success impossible.
  Harness u;
  u.Build(N("Parallel", {{"failure_count", "2"}}, {Act("A", 0, "FAILURE"), Act("B", 2)}));
  EXPECT_EQ(u.Tick(), kFailure);
  EXPECT_EQ(u.Events(), "A:start");
}

TEST(BtParallelAll, WaitsForAllAndCountsFailures) {
  Harness h;
  h.Build(N("ParallelAll", {{"max_failures", "2"}},
            {Act("A", 0, "FAILURE"), Act("B"), Act("C", 1, "FAILURE")}));
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Tick(), kFailure);
  Harness one;
  one.Build(N("ParallelAll", {{"max_failures", "2"}}, {Act("A", 0, "FAILURE"), Act("B", 1)}));
  EXPECT_EQ(one.Tick(), kRunning);
  EXPECT_EQ(one.Tick(), kSuccess);
}

TEST(BtIfThenElse, ConditionChoosesTheBranchOncePerActivation) {
  Harness h;
  h.Build(N("IfThenElse", {}, {Cond("C", "{c}"), Act("A", 2), Act("B")}));
  h.bb().Set("c", true);
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "C:cond A:start");
  h.bb().Set("c", false);
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "A:run");  // not re-evaluated while the branch runs
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Events(), "A:run C:cond B:start");
  Harness two;
  two.Build(N("IfThenElse", {}, {Cond("C", "false"), Act("A")}));
  EXPECT_EQ(two.Tick(), kFailure);
}

TEST(BtWhileDoElse, ReevaluatesAndHaltsTheOtherBranch) {
  Harness h;
  h.Build(N("WhileDoElse", {}, {Cond("C", "{c}"), Act("A", 5), Act("B", 5)}));
  h.bb().Set("c", true);
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "C:cond A:start");
  h.bb().Set("c", false);
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "C:cond A:halt B:start");
  Harness two;
  two.Build(N("WhileDoElse", {}, {Cond("C", "false"), Act("A")}));
  EXPECT_EQ(two.Tick(), kFailure);
}

TEST(BtSwitch, MatchesTextIntegersAndRealsThenTheDefault) {
  Harness h;
  h.Build(N("Switch3", {{"variable", "{v}"}, {"case_1", "1"}, {"case_2", "two"}, {"case_3", "2.5"}},
            {Act("One"), Act("Two"), Act("Half", 3), Act("Default")}));
  h.bb().Set("v", std::string("two"));
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Events(), "Two:start");
  h.bb().Set("v", std::string("1"));
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Events(), "One:start");
  h.bb().Set("v", std::string("2.50"));
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "Half:start");
  h.bb().Set("v", std::string("other"));  // switching while running halts the running branch
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Events(), "Half:halt Default:start");
}

TEST(BtSwitch, NumbersFromScriptsCompareAsText) {
  Harness h;
  h.Build(N("Sequence", {}, {Script("v := 2"),
                             N("Switch2", {{"variable", "{v}"}, {"case_1", "1"}, {"case_2", "2"}},
                               {Act("One"), Act("Two"), Act("Default")})}));
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Events(), "Two:start");
}

TEST(BtTryCatch, RunsTheCatchChildAfterAFailureThenFails) {
  Harness h;
  h.Build(N("TryCatch", {}, {Act("A"), Act("B", 1, "FAILURE"), Act("C"), Act("Catch", 1)}));
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "A:start B:start");
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "B:run Catch:start");
  EXPECT_EQ(h.Tick(), kFailure);
  EXPECT_EQ(h.Events(), "Catch:run");
  Harness ok;
  ok.Build(N("TryCatch", {}, {Act("A"), Act("Catch")}));
  EXPECT_EQ(ok.Tick(), kSuccess);
  EXPECT_EQ(ok.Events(), "A:start");
}

//------------------------------------------------------------------------------------------
// Decorators

TEST(BtInverter, InvertsCompletedStatusesOnly) {
  Harness h;
  h.Build(N("Inverter", {}, {Act("A", 1)}));
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Tick(), kFailure);
  Harness f;
  f.Build(N("Inverter", {}, {Act("A", 0, "FAILURE")}));
  EXPECT_EQ(f.Tick(), kSuccess);
}

TEST(BtForce, ForceSuccessAndForceFailure) {
  Harness s;
  s.Build(N("ForceSuccess", {}, {Act("A", 1, "FAILURE")}));
  EXPECT_EQ(s.Tick(), kRunning);
  EXPECT_EQ(s.Tick(), kSuccess);
  Harness f;
  f.Build(N("ForceFailure", {}, {Act("A")}));
  EXPECT_EQ(f.Tick(), kFailure);
}

TEST(BtRepeat, RepeatsSynchronousChildrenWithinOneTickOnce) {
  Harness h;
  h.Build(N("Repeat", {{"num_cycles", "3"}}, {Script("x += 1")}));
  h.bb().Set("x", 0);
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Get<int>("x"), 3);
  // Without honouring the wake-up, each cycle takes one tick.
  h.bb().Set("x", 0);
  EXPECT_EQ(h.tree->TickExactlyOnce(), kRunning);
  EXPECT_EQ(h.tree->TickExactlyOnce(), kRunning);
  EXPECT_EQ(h.tree->TickExactlyOnce(), kSuccess);
  EXPECT_EQ(h.Get<int>("x"), 3);
}

TEST(BtRepeat, AsyncChildAndFailureAndHalt) {
  Harness h;
  h.Build(N("Repeat", {{"num_cycles", "2"}}, {Act("A", 1)}));
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Tick(), kRunning);  // cycle 1 done, cycle 2 started in the same tick
  EXPECT_EQ(h.Events(), "A:start A:run A:start");
  EXPECT_EQ(h.Tick(), kSuccess);
  Harness f;
  f.Build(N("Repeat", {{"num_cycles", "5"}}, {Act("A", 0, "FAILURE")}));
  EXPECT_EQ(f.Tick(), kFailure);
  EXPECT_EQ(f.Events(), "A:start");
  Harness halt;
  halt.Build(N("Repeat", {{"num_cycles", "-1"}}, {Act("A", 3)}));
  EXPECT_EQ(halt.Tick(), kRunning);
  halt.tree->HaltTree();
  EXPECT_EQ(halt.Events(), "A:start A:halt");
}

TEST(BtRetryUntilSuccessful, RetriesFailuresUpToTheLimit) {
  Harness h;
  h.Build(N("RetryUntilSuccessful", {{"num_attempts", "3"}}, {N("Sequence", {}, {Script("n += 1"), N("AlwaysFailure")})}));
  h.bb().Set("n", 0);
  EXPECT_EQ(h.Tick(), kFailure);
  EXPECT_EQ(h.Get<int>("n"), 3);
  Harness s;
  s.Build(N("RetryUntilSuccessful", {{"num_attempts", "3"}}, {N("Sequence", {}, {Script("n += 1"), N("ScriptCondition", {{"code", "n >= 2"}})})}));
  s.bb().Set("n", 0);
  EXPECT_EQ(s.Tick(), kSuccess);
  EXPECT_EQ(s.Get<int>("n"), 2);
}

TEST(BtKeepRunningUntilFailure, RunsUntilTheChildFails) {
  Harness h;
  h.Build(N("KeepRunningUntilFailure", {}, {N("Sequence", {}, {Script("n += 1"), N("ScriptCondition", {{"code", "n < 3"}})})}));
  h.bb().Set("n", 0);
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Tick(), kFailure);
}

TEST(BtInfiniteLoop, TicksTheChildForeverWhateverItReturns) {
  Harness h;
  h.Build(N("InfiniteLoop", {}, {N("Sequence", {}, {Script("n += 1"), N("AlwaysFailure")})}));
  h.bb().Set("n", 0);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Get<int>("n"), 5);
  Harness a;
  a.Build(N("InfiniteLoop", {}, {Act("A", 1)}));
  EXPECT_EQ(a.Tick(), kRunning);
  EXPECT_EQ(a.Tick(), kRunning);
  EXPECT_EQ(a.Tick(), kRunning);
  EXPECT_EQ(a.Events(), "A:start A:run A:start");
  a.tree->HaltTree();
  EXPECT_EQ(a.Events(), "A:halt");
}

TEST(BtTimeout, HaltsTheChildAtTheDeadline) {
  Harness h;
  h.Build(N("Timeout", {{"msec", "25"}}, {Act("A", 10)}));
  EXPECT_EQ(h.Tick(), kRunning);  // t = 0
  EXPECT_EQ(h.Tick(), kRunning);  // t = 10
  EXPECT_EQ(h.Tick(), kRunning);  // t = 20
  h.Events();
  EXPECT_EQ(h.Tick(), kFailure);  // t = 30 >= 25
  EXPECT_EQ(h.Events(), "A:halt");
  Harness ok;
  ok.Build(N("Timeout", {{"msec", "100"}}, {Act("A", 2, "FAILURE")}));
  EXPECT_EQ(ok.Tick(), kRunning);
  EXPECT_EQ(ok.Tick(), kRunning);
  EXPECT_EQ(ok.Tick(), kFailure);
  EXPECT_EQ(ok.Events(), "A:start A:run A:run");
}

TEST(BtDelay, TicksTheChildAfterTheDelay) {
  Harness h;
  h.Build(N("Delay", {{"delay_msec", "30"}}, {Act("A")}));
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "");
  EXPECT_EQ(h.Tick(), kSuccess);  // t = 30
  EXPECT_EQ(h.Events(), "A:start");
}

TEST(BtSleep, CompletesOnTheFirstTickAtOrAfterTheDeadline) {
  Harness h;
  h.Build(N("Sleep", {{"msec", "50"}}));
  int ticks = 1;
  while (h.Tick() == kRunning) ++ticks;
  EXPECT_EQ(ticks, 6);  // t = 0, 10, ..., 50
  Harness halted;
  halted.Build(N("ReactiveSequence", {}, {Cond("C", "{go}"), N("Sleep", {{"msec", "1000"}})}));
  halted.bb().Set("go", true);
  EXPECT_EQ(halted.Tick(), kRunning);
  halted.bb().Set("go", false);
  EXPECT_EQ(halted.Tick(), kFailure);
}

TEST(BtRunOnce, ThenSkipsOrRepeatsTheStatus) {
  Harness h;
  h.Build(N("Sequence", {}, {N("RunOnce", {}, {Script("n += 1")}), Script("m += 1")}));
  h.bb().Set("n", 0);
  h.bb().Set("m", 0);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Get<int>("n"), 1);
  EXPECT_EQ(h.Get<int>("m"), 3);
  Harness again;
  again.Build(N("RunOnce", {{"then_skip", "false"}}, {Act("A", 0, "FAILURE")}));
  EXPECT_EQ(again.Tick(), kFailure);
  EXPECT_EQ(again.Tick(), kFailure);
  EXPECT_EQ(again.Events(), "A:start");
  Harness skip;
  skip.Build(N("RunOnce", {}, {Act("A")}));
  EXPECT_EQ(skip.Tick(), kSuccess);
  EXPECT_EQ(skip.Tick(), kSkipped);
}

TEST(BtPrecondition, GuardsTheStartAndNotTheRunningChild) {
  Harness h;
  h.Build(N("Precondition", {{"if", "go == 1"}, {"else", "SKIPPED"}}, {Act("A", 2)}));
  h.bb().Set("go", 0);
  EXPECT_EQ(h.Tick(), kSkipped);
  h.bb().Set("go", 1);
  EXPECT_EQ(h.Tick(), kRunning);
  h.bb().Set("go", 0);
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Events(), "A:start A:run A:run");
  Harness f;
  f.Build(N("Precondition", {{"if", "false"}}, {Act("A")}));
  EXPECT_EQ(f.Tick(), kFailure);  // else defaults to FAILURE
}

TEST(BtLoop, PopsOneElementPerTickIntoTheValuePort) {
  Harness h;
  h.Build(N("Sequence", {}, {Script("sum := 0"),
                             N("LoopInt", {{"queue", "1;2;3"}, {"value", "{v}"}}, {Script("sum += v")})}));
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Tick(), kSuccess);  // empty: if_empty
  EXPECT_EQ(h.Get<int>("sum"), 6);
  Harness empty;
  empty.Build(N("LoopString", {{"queue", "{q}"}, {"value", "{v}"}, {"if_empty", "FAILURE"}}, {N("AlwaysSuccess")}));
  empty.bb().Set("q", std::string(""));
  EXPECT_EQ(empty.Tick(), kFailure);
}

TEST(BtEntryUpdated, ChecksTheSequenceNumberOfAnEntry) {
  Harness h;
  h.Build(N("Sequence", {}, {N("SkipUnlessUpdated", {{"entry", "{x}"}}, {Script("n += 1")}),
                             N("WasEntryUpdated", {{"entry", "x"}, {"_onSuccess", "seen += 1"}, {"_skipIf", "false"}}),
                             N("AlwaysSuccess")}));
  h.bb().Set("n", 0);
  h.bb().Set("seen", 0);
  h.bb().Set("x", 1);
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Tick(), kFailure);  // not written since: skipped, then WasEntryUpdated fails
  h.bb().Set("x", 2);
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Get<int>("n"), 2);
  EXPECT_EQ(h.Get<int>("seen"), 2);
}

//------------------------------------------------------------------------------------------
// Leaves and the blackboard

TEST(BtLeaves, AlwaysScriptSetAndUnsetBlackboard) {
  Harness h;
  h.Build(N("Sequence", {},
            {N("AlwaysSuccess"), Script("a := 1; t := 'x'"), N("SetBlackboard", {{"value", "42"}, {"output_key", "s"}}),
             N("SetBlackboard", {{"value", "{a}"}, {"output_key", "copy"}}), N("UnsetBlackboard", {{"key", "t"}}),
             N("ScriptCondition", {{"code", "a == 1 && s == '42'"}})}));
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.bb().GetEntry("s")->value.kind(), Value::Kind::kString);  // SetBlackboard writes text
  EXPECT_EQ(h.Get<int>("copy"), 1);
  EXPECT_EQ(h.bb().GetEntry("t"), nullptr);
  Harness f;
  f.Build(N("AlwaysFailure"));
  EXPECT_EQ(f.Tick(), kFailure);
}

TEST(BtLeaves, SetBlackboardParsesTextIntoATypedEntry) {
  Harness h;
  h.Build(N("Sequence", {}, {N("Act", {{"name", "A"}, {"ticks", "{n}"}}), N("SetBlackboard", {{"value", "7"}, {"output_key", "n"}})}));
  h.bb().Set("n", 0);
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.bb().GetEntry("n")->value.kind(), Value::Kind::kInt);
  EXPECT_EQ(h.Get<int>("n"), 7);
}

TEST(BtSubTree, ExplicitRemappingLiteralsAndPrivateScope) {
  Harness h;
  h.Build(N("Sequence", {},
            {Script("outer := 5"), N("SubTree", {{"ID", "Child"}, {"value", "{outer}"}, {"literal", "7"}, {"text", "hi"}})}),
          {T("Child", Script("value := value * 2; local := literal + 1; msg := text .. '!'"))});
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Get<int>("outer"), 10);
  EXPECT_EQ(h.bb().GetEntry("local"), nullptr);  // stays in the SubTree's blackboard
  const auto& sub = h.tree->subtrees().at(1);
  EXPECT_EQ(sub->tree_id, "Child");
  EXPECT_EQ(sub->instance_name, "Child::3");
  EXPECT_EQ(sub->blackboard->GetEntry("local")->value.double_value(), 8.0);
  EXPECT_TRUE(sub->blackboard->GetEntry("literal")->value.IsType<int>());
  EXPECT_EQ(sub->blackboard->GetEntry("msg")->value.string_value(), "hi!");
}

TEST(BtSubTree, AutoremapSharesEveryNonPrivateKey) {
  Harness h;
  h.Build(N("Sequence", {}, {Script("a := 1"), N("SubTree", {{"ID", "Child"}, {"_autoremap", "true"}})}),
          {T("Child", Script("a += 1; b := 2; _hidden := 3"))});
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Get<int>("a"), 2);
  EXPECT_EQ(h.bb().GetEntry("b")->value.int_value(), 2);
  EXPECT_EQ(h.bb().GetEntry("_hidden"), nullptr);
}

TEST(BtSubTree, RunningSubtreeIsHalted) {
  Harness h;
  h.Build(N("ReactiveSequence", {}, {Cond("C", "{go}"), N("SubTree", {{"ID", "Child"}})}),
          {T("Child", N("Sequence", {}, {Act("A", 5)}))});
  h.bb().Set("go", true);
  EXPECT_EQ(h.Tick(), kRunning);
  h.bb().Set("go", false);
  EXPECT_EQ(h.Tick(), kFailure);
  EXPECT_EQ(h.Events(), "C:cond A:start C:cond A:halt");
}

TEST(BtTree, UidsAndPathsFollowCreationOrder) {
  Harness h;
  h.Build(N("Sequence", {{"name", "root"}}, {N("SubTree", {{"ID", "Child"}, {"name", "sub"}}), N("AlwaysSuccess")}),
          {T("Child", N("Inverter", {}, {N("AlwaysFailure")}))});
  std::vector<std::string> paths;
  for (const auto& node : h.tree->nodes()) paths.push_back(std::to_string(node->uid()) + " " + node->full_path());
  EXPECT_EQ(paths, (std::vector<std::string>{"1 root", "2 sub", "3 sub/Inverter::3", "4 sub/AlwaysFailure::4",
                                             "5 AlwaysSuccess::5"}));
}

//------------------------------------------------------------------------------------------
// Pre and post conditions

TEST(BtPreConditions, SkipIfFailureIfSuccessIf) {
  Harness h;
  h.Build(N("Sequence", {},
            {N("Act", {{"name", "A"}, {"_skipIf", "skip"}}), N("Act", {{"name", "B"}, {"_failureIf", "fail"}}),
             N("Act", {{"name", "C"}, {"_successIf", "ok"}, {"_onSuccess", "done := 1"}})}));
  h.bb().Set("skip", true);
  h.bb().Set("fail", false);
  h.bb().Set("ok", true);
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Events(), "B:start");  // A skipped, C decided by its precondition
  EXPECT_EQ(h.Get<int>("done"), 1);  // postconditions run after a precondition's result
  h.bb().Set("fail", true);
  EXPECT_EQ(h.Tick(), kFailure);
  EXPECT_EQ(h.Events(), "");
}

TEST(BtPreConditions, AllChildrenSkippedMakesTheParentSkipped) {
  Harness h;
  h.Build(N("Sequence", {}, {N("AlwaysSuccess", {{"_skipIf", "true"}}), N("AlwaysFailure", {{"_skipIf", "true"}})}));
  EXPECT_EQ(h.Tick(), kSkipped);
  // As the reference: the Sequence set itself RUNNING, and a SKIPPED result is not stored.
  EXPECT_EQ(h.tree->root()->status(), NodeStatus::kRunning);
}

TEST(BtPreConditions, PreconditionsAreNotReevaluatedWhileRunning) {
  Harness h;
  h.Build(N("Act", {{"name", "A"}, {"ticks", "3"}, {"_failureIf", "stop"}}));
  h.bb().Set("stop", false);
  EXPECT_EQ(h.Tick(), kRunning);
  h.bb().Set("stop", true);
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Events(), "A:start A:run");
}

TEST(BtPreConditions, WhileSkipsAtStartAndHaltsWhenItTurnsFalse) {
  Harness h;
  h.Build(N("Sequence", {}, {N("Act", {{"name", "A"}, {"ticks", "5"}, {"_while", "go"}, {"_onHalted", "halted := 1"}}),
                             Act("B")}));
  h.bb().Set("go", false);
  EXPECT_EQ(h.Tick(), kSuccess);  // A skipped, B runs
  EXPECT_EQ(h.Events(), "B:start");
  h.bb().Set("go", true);
  EXPECT_EQ(h.Tick(), kRunning);
  EXPECT_EQ(h.Tick(), kRunning);
  h.bb().Set("go", false);
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(h.Events(), "A:start A:run A:halt B:start");
  EXPECT_EQ(h.Get<int>("halted"), 1);
}

TEST(BtPostConditions, OnSuccessOnFailurePostAndOnHalted) {
  Harness h;
  h.Build(N("Sequence", {},
            {N("Act", {{"name", "A"}, {"_onSuccess", "s += 1"}, {"_onFailure", "f += 1"}, {"_post", "p += 1"}}),
             N("Act", {{"name", "B"}, {"result", "FAILURE"}, {"_onSuccess", "s += 10"}, {"_onFailure", "f += 10"},
                       {"_post", "p += 10"}})}));
  for (const char* k : {"s", "f", "p"}) h.bb().Set(k, 0);
  EXPECT_EQ(h.Tick(), kFailure);
  EXPECT_EQ(h.Get<int>("s"), 1);
  EXPECT_EQ(h.Get<int>("f"), 10);
  EXPECT_EQ(h.Get<int>("p"), 11);

  Harness r;
  r.Build(N("Act", {{"name", "A"}, {"ticks", "3"}, {"_post", "p := 1"}, {"_onHalted", "h := 1"}}));
  EXPECT_EQ(r.Tick(), kRunning);
  EXPECT_EQ(r.bb().GetEntry("p"), nullptr);  // nothing while RUNNING
  r.tree->HaltTree();
  EXPECT_EQ(r.Get<int>("h"), 1);
}

//------------------------------------------------------------------------------------------
// Errors, observers, wake-up

TEST(BtErrors, TickErrorsNameTheNodeAndItsLine) {
  Harness h;
  h.Build(N("Sequence", {}, {N("Script", {{"name", "bad"}, {"code", "y := missing + 1"}})}));
  try {
    h.Tick();
    FAIL();
  } catch (const NodeExecutionError& e) {
    EXPECT_NE(std::string(e.what()).find("test.xml:1: node 'bad' (Script): Error in script [y := missing + 1]"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("Variable not found: missing"), std::string::npos);
  }
}

TEST(BtErrors, BuildErrors) {
  auto build_error = [](NodeDescription root, std::vector<TreeDescription> more = {}) {
    Harness h;
    try {
      h.Build(std::move(root), std::move(more));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(build_error(N("Nope")), "test.xml:1: node 'Nope' (Nope): unknown node type 'Nope' (not a builtin node nor registered)");
  EXPECT_NE(build_error(N("Inverter", {}, {N("AlwaysSuccess"), N("AlwaysSuccess")})).find("exactly 1 child (it has 2)"),
            std::string::npos);
  EXPECT_NE(build_error(N("Sequence")).find("1 or more children"), std::string::npos);
  EXPECT_NE(build_error(N("Repeat", {{"num_cycles", "abc"}}, {N("AlwaysSuccess")})).find("can not be converted to int"),
            std::string::npos);
  EXPECT_NE(build_error(N("Repeat", {}, {N("AlwaysSuccess")})).find("missing required port 'num_cycles'"),
            std::string::npos);
  EXPECT_NE(build_error(N("Sleep", {{"msec", "1"}, {"typo", "2"}})).find("'typo' is not a port of 'Sleep'"),
            std::string::npos);
  EXPECT_NE(build_error(N("Script", {{"code", "a := (1"}})).find("script syntax error"), std::string::npos);
  EXPECT_NE(build_error(N("AlwaysSuccess", {{"_skipIf", "1 +"}})).find("_skipIf=\"1 +\""), std::string::npos);
  EXPECT_NE(build_error(N("SubTree", {{"ID", "Missing"}})).find("no <BehaviorTree ID=\"Missing\"> is defined"),
            std::string::npos);
  EXPECT_NE(build_error(N("SubTree", {{"ID", "Loop"}}), {T("Loop", N("SubTree", {{"ID", "Loop"}}))}).find("recursive"),
            std::string::npos);
}

TEST(BtErrors, PortTypesMustAgreeAcrossNodes) {
  Harness h;
  EXPECT_THROW(h.Build(N("Sequence", {}, {N("Sleep", {{"msec", "{t}"}}), N("Repeat", {{"num_cycles", "{t}"}}, {N("AlwaysSuccess")})})),
               std::invalid_argument);
}

TEST(BtObserver, ReportsEveryStatusChange) {
  Harness h;
  h.Build(N("Sequence", {}, {N("AlwaysSuccess")}));
  std::vector<std::string> seen;
  h.tree->AddStatusObserver([&](std::chrono::nanoseconds, const TreeNode& n, NodeStatus a, NodeStatus b) {
    seen.push_back(std::to_string(n.uid()) + ":" + ToString(a) + "->" + ToString(b));
  });
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_EQ(seen, (std::vector<std::string>{"1:IDLE->RUNNING", "2:IDLE->SUCCESS", "2:SUCCESS->IDLE",
                                            "1:RUNNING->SUCCESS", "1:SUCCESS->IDLE"}));
}

TEST(BtRegistration, SimpleActionsWithTypedPorts) {
  Harness h;
  h.factory.RegisterSimpleAction(
      "Add",
      [](TreeNode& n) {
        const double a = n.GetInput<double>("a").value();
        const Eigen::Vector3d v = n.GetInput<Eigen::Vector3d>("v").value();
        const Result r = n.SetOutput("sum", a + v.sum());
        return r ? NodeStatus::kSuccess : NodeStatus::kFailure;
      },
      {InputPort<double>("a", 1.0, "addend"), InputPort<Eigen::Vector3d>("v"), OutputPort<double>("sum")});
  h.Build(N("Add", {{"v", "-0.1;0;0.6"}, {"sum", "{out}"}}));
  EXPECT_EQ(h.Tick(), kSuccess);
  EXPECT_DOUBLE_EQ(h.Get<double>("out"), 1.5);
  EXPECT_TRUE(h.bb().GetEntry("out")->info.IsStronglyTyped());
}

TEST(BtRegistration, ScriptingEnums) {
  Harness h;
  h.factory.RegisterScriptingEnum("LEFT", 1);
  h.factory.RegisterScriptingEnum("RIGHT", 2);
  h.Build(N("Sequence", {}, {Script("side := RIGHT"), N("ScriptCondition", {{"code", "side == RIGHT && side != LEFT"}})}));
  EXPECT_EQ(h.Tick(), kSuccess);
}

}  // namespace
}  // namespace marionette::bt
