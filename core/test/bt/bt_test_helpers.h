#pragma once
// Building trees in tests without XML, and instrumented test nodes that log their life cycle.

#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "marionette/core/bt/factory.h"
#include "marionette/core/bt/tree.h"
#include "marionette/core/bt/tree_description.h"

namespace marionette::bt::testing {

using Attributes = std::vector<std::pair<std::string, std::string>>;

// N("Sequence", {{"name", "s"}}, {N("AlwaysSuccess")})
inline NodeDescription N(std::string tag, Attributes attributes = {}, std::vector<NodeDescription> children = {}) {
  NodeDescription d;
  d.tag = std::move(tag);
  d.attributes = std::move(attributes);
  d.children = std::move(children);
  d.location = {"test.xml", 1};
  return d;
}

inline TreeDescription T(std::string id, NodeDescription root) {
  TreeDescription t;
  t.id = std::move(id);
  t.children.push_back(std::move(root));
  t.location = {"test.xml", 1};
  return t;
}

// Events "name:start", "name:run", "name:halt", "name:cond".
struct EventLog {
  std::vector<std::string> events;
  std::string Take() {
    std::string out;
    for (const std::string& e : events) out += (out.empty() ? "" : " ") + e;
    events.clear();
    return out;
  }
};

// An asynchronous action: RUNNING for `ticks` ticks after the start (0: completes in OnStart),
// then `result`.
class TestAction final : public StatefulActionNode {
 public:
  TestAction(const std::string& name, const NodeConfig& config, EventLog* log)
      : StatefulActionNode(name, config), log_(log) {}
  static PortsList ProvidedPorts() {
    return {InputPort<NodeStatus>("result", NodeStatus::kSuccess, ""), InputPort<int>("ticks", 0, "")};
  }

 private:
  NodeStatus OnStart() override {
    log_->events.push_back(name() + ":start");
    remaining_ = GetInput<int>("ticks").value();
    return remaining_ <= 0 ? GetInput<NodeStatus>("result").value() : NodeStatus::kRunning;
  }
  NodeStatus OnRunning() override {
    log_->events.push_back(name() + ":run");
    return --remaining_ <= 0 ? GetInput<NodeStatus>("result").value() : NodeStatus::kRunning;
  }
  void OnHalted() override { log_->events.push_back(name() + ":halt"); }
  EventLog* log_;
  int remaining_ = 0;
};

// A condition reading a bool port.
class TestCondition final : public ConditionNode {
 public:
  TestCondition(const std::string& name, const NodeConfig& config, EventLog* log)
      : ConditionNode(name, config), log_(log) {}
  static PortsList ProvidedPorts() { return {InputPort<bool>("value", true, "")}; }

 private:
  NodeStatus Tick() override {
    log_->events.push_back(name() + ":cond");
    return GetInput<bool>("value").value() ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }
  EventLog* log_;
};

struct Harness {
  Factory factory;
  ManualClock clock;
  EventLog log;
  std::optional<Tree> tree;

  Harness() {
    factory.RegisterNodeType<TestAction>("Act", &log);
    factory.RegisterNodeType<TestCondition>("Cond", &log);
  }
  void Build(NodeDescription root, std::vector<TreeDescription> more = {}) {
    TreeDocument doc;
    doc.file = "test.xml";
    doc.trees.push_back(T("Main", std::move(root)));
    for (TreeDescription& t : more) doc.trees.push_back(std::move(t));
    doc.main_tree_id = "Main";
    TreeOptions options;
    options.clock = &clock;
    tree.emplace(BuildTree(doc, factory, options));
  }
  // One TickOnce, then 10 ms pass.
  NodeStatus Tick() {
    const NodeStatus s = tree->TickOnce();
    clock.Advance(std::chrono::milliseconds(10));
    return s;
  }
  Blackboard& bb() { return *tree->root_blackboard(); }
  template <typename T>
  T Get(const std::string& key) {
    return bb().Get<T>(key).value();
  }
  std::string Events() { return log.Take(); }
};

}  // namespace marionette::bt::testing
