// `marionette bt run|validate|nodes|replay` and `marionette bench bt`: BehaviorTree.CPP v4 XML
// trees on the core engine (builtin nodes), with Groot2 monitoring and .btlog logs.

#include <time.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"
#include "marionette/bt_xml/bt_xml.h"
#include "marionette/core/bt/clock.h"
#include "marionette/core/bt/factory.h"
#include "marionette/core/bt/tree.h"
#include "marionette/core/locomanip/action_nodes.h"
#include "marionette/groot2/bt_json.h"
#include "marionette/groot2/groot2_publisher.h"
#include "marionette/groot2/transition_log.h"

namespace marionette::cli {
namespace {

using nlohmann::json;

constexpr const char* kBtHelp = R"(usage: marionette bt COMMAND ...

Behavior trees in BehaviorTree.CPP 4.x XML (<root BTCPP_format="4">), run with the builtin nodes
(Sequence, SequenceWithMemory, AsyncSequence, Fallback, AsyncFallback, ReactiveSequence,
ReactiveFallback, Parallel, ParallelAll, IfThenElse, WhileDoElse, Switch2..6, TryCatch, Inverter,
ForceSuccess, ForceFailure, Repeat, RetryUntilSuccessful, KeepRunningUntilFailure, Timeout, Delay,
RunOnce, Precondition, SubTree, Loop{Int,Bool,Double,String}, SkipUnlessUpdated,
WaitValueUpdate, InfiniteLoop, AlwaysSuccess, AlwaysFailure, Script, ScriptCondition,
SetBlackboard, UnsetBlackboard, Sleep, WasEntryUpdated), and the laser-guided interface's nodes
(LeftArm, RightArm, BasePlanar, BaseYaw, Squat, Gaze, LeftGripper, RightGripper,
IsGoalInArmXYRange, IsGoalInArmZRange, IsGoalInFront, UserRequesting; without a robot here, so
their goal frames are unknown: actions fail, conditions are false — the laser missions run them
on the simulated robot). `marionette bt nodes` lists every node's ports.

Commands:
  run FILE.xml [--max-ticks N] [--tick-period-ms P] [--main-tree ID]
               [--log FILE.btlog] [--groot-port PORT [--groot-interface IP]]
      Ticks the main tree until it is no longer RUNNING, or N ticks (default 10000), and prints
      {"status": "SUCCESS"|"FAILURE"|"RUNNING"|"SKIPPED", "ticks": n, "blackboard": {...}}
      with every entry of the root blackboard (numbers as numbers, booleans as booleans, text as
      strings, never-written entries as null).
      Tick counting: one tick is one Tree::TickOnce() call (BehaviorTree.CPP's tickOnce()): the
      root is ticked, and re-ticked at once while it is RUNNING and a node asked for it
      (SequenceWithMemory, Repeat, RetryUntilSuccessful do after each child that completed
      synchronously); "ticks" counts these calls. The tree clock starts at 0 and advances by
      P milliseconds (default 10) after every RUNNING tick, so tick k runs at (k-1)*P ms: Sleep,
      Delay and Timeout complete on the first tick at or after their deadline. Nothing sleeps,
      except with --groot-port, where each tick period also passes in real time so that Groot2
      can watch (it connects to PORT, default interface 127.0.0.1).
      --log writes every status transition to a Groot2 .btlog file (replay: bt replay).
  validate FILE.xml [--main-tree ID]
      Loads and instantiates the tree: prints {"valid": true, ...}, or one error line
      "FILE:LINE: node 'NAME' (ID): problem" and exits 1.
  nodes
      Prints the TreeNodesModel XML of all registered node types, for Groot2 (load it with the
      trees of data/trees/laser/ to edit them).
  replay FILE.btlog [--at-ms T]
      Prints the transitions of a .btlog file as JSON (and the node statuses at time T).
)";

// The builtin nodes plus the laser-guided interface's action and condition nodes
// (core/locomanip/action_nodes.h), without a robot: no goal frame is known, so the actions
// fail and the conditions are false when ticked. Enough to validate the laser trees, dry-run
// their control flow and export their node models for Groot2; the missions run them on a robot.
class NoRobotFrames final : public locomanip::FrameSource {
 public:
  int Find(std::string_view) const override { return -1; }
  bool PoseInWorld(int, Eigen::Isometry3d*) const override { return false; }
};

struct AppNodes {
  AppNodes() : controller(locomanip::CapabilityControllerParams{}, &frames) {
    locomanip::RegisterLocomanipNodes(factory, controller);
  }
  NoRobotFrames frames;
  locomanip::CapabilityController controller;
  bt::Factory factory;
};

std::optional<unsigned> GetPort(const Args& args) {
  if (!args.Has("--groot-port")) return std::nullopt;
  const long port = args.GetInt("--groot-port", 0);
  if (port <= 0 || port >= 65535) throw std::invalid_argument("--groot-port " + std::to_string(port) + ": expected 1..65534");
  return static_cast<unsigned>(port);
}

int RunTree(const Args& args) {
  if (args.positional.size() != 2) throw std::invalid_argument("bt run: expected one FILE.xml (see --help)");
  const long max_ticks = args.GetInt("--max-ticks", 10000);
  if (max_ticks < 1) throw std::invalid_argument("--max-ticks " + std::to_string(max_ticks) + ": expected >= 1");
  const double period_ms = args.GetDouble("--tick-period-ms", 10.0);
  if (!(period_ms >= 0.0)) throw std::invalid_argument("--tick-period-ms: expected a number >= 0");
  const auto period = std::chrono::nanoseconds(static_cast<int64_t>(period_ms * 1e6));

  AppNodes nodes;
  const bt::Factory& factory = nodes.factory;
  bt::ManualClock clock;
  bt::TreeOptions options;
  options.clock = &clock;
  options.main_tree_id = args.Get("--main-tree");
  bt::Tree tree = bt_xml::LoadTree(args.positional[1], factory, options);

  std::optional<groot2::TransitionLogWriter> log;
  if (args.Has("--log")) log.emplace(tree, args.Get("--log"));
  std::optional<groot2::Groot2Publisher> monitor;
  if (const std::optional<unsigned> port = GetPort(args))
    monitor.emplace(tree, *port, args.Get("--groot-interface", "127.0.0.1"));

  bt::NodeStatus status = bt::NodeStatus::kIdle;
  long ticks = 0;
  while (ticks < max_ticks) {
    status = tree.TickOnce();
    ++ticks;
    if (status != bt::NodeStatus::kRunning) break;
    clock.Advance(period);
    if (monitor) std::this_thread::sleep_for(period);
  }
  json out;
  out["status"] = bt::ToString(status);
  out["ticks"] = ticks;
  {
    const std::lock_guard<std::mutex> lock(tree.mutex());
    out["blackboard"] = groot2::BlackboardToJson(*tree.root_blackboard());
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}

int ValidateTree(const Args& args) {
  if (args.positional.size() != 2) throw std::invalid_argument("bt validate: expected one FILE.xml (see --help)");
  AppNodes nodes;
  const bt::Factory& factory = nodes.factory;
  const bt::TreeDocument doc = bt_xml::LoadDocument(args.positional[1]);
  bt::TreeOptions options;
  options.main_tree_id = args.Get("--main-tree");
  const bt::Tree tree = bt::BuildTree(doc, factory, options);
  json trees = json::array();
  for (const bt::TreeDescription& t : doc.trees) trees.push_back(t.id);
  json out;
  out["valid"] = true;
  out["file"] = args.positional[1];
  out["main_tree"] = tree.subtrees().front()->tree_id;
  out["trees"] = trees;
  out["nodes"] = tree.nodes().size();
  out["subtree_instances"] = tree.subtrees().size();
  std::cout << out.dump(2) << "\n";
  return 0;
}

int ReplayLog(const Args& args) {
  if (args.positional.size() != 2) throw std::invalid_argument("bt replay: expected one FILE.btlog (see --help)");
  const groot2::TransitionLog log = groot2::ReadTransitionLog(args.positional[1]);
  json transitions = json::array();
  for (const groot2::Transition& t : log.transitions)
    transitions.push_back({{"t_us", t.time_us}, {"uid", t.uid}, {"status", bt::ToString(t.status)}});
  json out;
  out["start_time_us"] = log.start_time_us;
  out["tree_xml_bytes"] = log.tree_xml.size();
  out["transitions"] = transitions;
  if (args.Has("--at-ms")) {
    const double at_ms = args.GetDouble("--at-ms", 0.0);
    json statuses = json::object();
    for (const auto& [uid, status] : groot2::StatusesAt(log, static_cast<uint64_t>(at_ms * 1000.0)))
      statuses[std::to_string(uid)] = bt::ToString(status);
    out["statuses_at"] = {{"t_ms", at_ms}, {"by_uid", statuses}};
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}

//------------------------------------------------------------------------------------------
// bench bt

std::string BenchTreeXml(const std::string& control, const std::string& leaf, int leaves, int cycles) {
  std::string xml = R"(<root BTCPP_format="4"><BehaviorTree ID="Bench"><Repeat num_cycles=")" +
                    std::to_string(cycles) + "\"><" + control + ">";
  for (int i = 0; i < leaves; ++i) xml += leaf;
  xml += "</" + control + "></Repeat></BehaviorTree></root>";
  return xml;
}

// CPU time of this thread (not advanced while another process has the core).
std::chrono::nanoseconds ThreadCpuTime() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec);
}

// Median over runs of the time of one whole run (the tree ticked until it completes), divided
// by the number of leaf ticks in a run: thread CPU time (robust to other processes on a shared
// machine) and wall time.
json BenchTree(const bt::Factory& factory, const std::string& xml, long leaf_ticks, int runs) {
  bt::Tree tree = bt_xml::ParseTree(xml, factory);
  tree.root_blackboard()->Set("x", 0);
  auto run_once = [&] {
    bt::NodeStatus s = bt::NodeStatus::kRunning;
    long ticks = 0;
    while (s == bt::NodeStatus::kRunning) {
      s = tree.TickOnce();
      ++ticks;
    }
    if (s != bt::NodeStatus::kSuccess) throw std::runtime_error("bench bt: the tree did not succeed");
    return ticks;
  };
  run_once();  // warm up
  std::vector<double> cpu, wall;
  long ticks = 0;
  for (int r = 0; r < runs; ++r) {
    const auto cpu_start = ThreadCpuTime();
    const auto start = std::chrono::steady_clock::now();
    ticks = run_once();
    const auto stop = std::chrono::steady_clock::now();
    const auto cpu_stop = ThreadCpuTime();
    const double n = static_cast<double>(leaf_ticks);
    wall.push_back(std::chrono::duration<double, std::nano>(stop - start).count() / n);
    cpu.push_back(std::chrono::duration<double, std::nano>(cpu_stop - cpu_start).count() / n);
  }
  std::sort(cpu.begin(), cpu.end());
  std::sort(wall.begin(), wall.end());
  return {{"ns_per_leaf", cpu[cpu.size() / 2]},
          {"min_ns_per_leaf", cpu.front()},
          {"wall_ns_per_leaf", wall[wall.size() / 2]},
          {"tick_once_calls_per_run", ticks}};
}

}  // namespace

int RunBtCommand(const std::vector<std::string>& argv) {
  const Args args = Parse(argv, {"--max-ticks", "--tick-period-ms", "--main-tree", "--log", "--groot-port",
                                 "--groot-interface", "--at-ms"},
                          {});
  if (args.help || args.positional.empty()) {
    std::cout << kBtHelp;
    return args.help ? 0 : 2;
  }
  const std::string& sub = args.positional[0];
  if (sub == "run") return RunTree(args);
  if (sub == "validate") return ValidateTree(args);
  if (sub == "replay") return ReplayLog(args);
  if (sub == "nodes") {
    AppNodes nodes;
    std::cout << bt_xml::WriteTreeNodesModel(nodes.factory) << "\n";
    return 0;
  }
  throw std::invalid_argument("bt: unknown subcommand '" + sub + "', expected run, validate, nodes or replay");
}

int RunBenchBtCommand(const std::vector<std::string>& argv) {
  const Args args = Parse(argv, {"--runs"}, {});
  if (args.help) {
    std::cout << R"(usage: marionette bench bt [--runs R]

Prints JSON: nanoseconds per leaf tick (median over R runs, default 15, of the thread's CPU time;
wall_ns_per_leaf: the same in wall-clock time) for a Repeat(2000) of
  sequence              a Sequence of 100 AlwaysSuccess
  reactive_sequence     a ReactiveSequence of 100 AlwaysSuccess
  script_condition      a Sequence of 100 ScriptCondition code="x < 1000000" (x = 0)
each run ticking the tree (TickOnce) until it succeeds: 200000 leaf ticks per run.
reference_btcpp_4_10 gives BehaviorTree.CPP 4.10 on the same trees and machine; targets are half.
)";
    return 0;
  }
  const long runs = args.GetInt("--runs", 15);
  if (runs < 1) throw std::invalid_argument("--runs: expected >= 1");
  constexpr int kLeaves = 100, kCycles = 2000;
  const long leaf_ticks = static_cast<long>(kLeaves) * kCycles;
  bt::Factory factory;
  json out;
  out["sequence"] = BenchTree(factory, BenchTreeXml("Sequence", "<AlwaysSuccess/>", kLeaves, kCycles), leaf_ticks,
                              static_cast<int>(runs));
  out["reactive_sequence"] = BenchTree(factory, BenchTreeXml("ReactiveSequence", "<AlwaysSuccess/>", kLeaves, kCycles),
                                       leaf_ticks, static_cast<int>(runs));
  out["script_condition"] =
      BenchTree(factory, BenchTreeXml("Sequence", R"(<ScriptCondition code="x &lt; 1000000"/>)", kLeaves, kCycles),
                leaf_ticks, static_cast<int>(runs));
  out["leaf_ticks_per_run"] = leaf_ticks;
  out["runs"] = runs;
  out["reference_btcpp_4_10_ns_per_leaf"] = {{"sequence", 142}, {"reactive_sequence", 139}, {"script_condition", 287}};
  out["targets_ns_per_leaf_max"] = {{"sequence", 71}, {"reactive_sequence", 70}, {"script_condition", 143}};
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace marionette::cli
