// Builtin action and condition nodes (BehaviorTree.CPP 4.x semantics): AlwaysSuccess/Failure,
// Script, ScriptCondition, SetBlackboard, UnsetBlackboard, Sleep, WasEntryUpdated.

#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <set>
#include <string>

#include "builtin_node_support.h"

namespace marionette::bt {
namespace {

using detail::EntryKey;
using detail::PortScript;
using detail::ThrowIdleChild;
using detail::ThrowMissing;
using std::chrono::milliseconds;
using std::chrono::nanoseconds;

class AlwaysNode final : public SyncActionNode {
 public:
  AlwaysNode(const std::string& name, const NodeConfig& config, NodeStatus result)
      : SyncActionNode(name, config), result_(result) {}

 private:
  NodeStatus Tick() override { return result_; }
  NodeStatus result_;
};

class ScriptNode final : public SyncActionNode {
 public:
  ScriptNode(const std::string& name, const NodeConfig& config) : SyncActionNode(name, config) {
    if (const PortBinding* b = FindPort("code"); b == nullptr || !b->is_pointer)
      script_.Get(*this, "code", "Missing port [code] in Script");
  }
  static PortsList ProvidedPorts() { return {InputPort<std::string>("code", "Piece of code that can be parsed")}; }

 private:
  NodeStatus Tick() override {
    script_.Get(*this, "code", "Missing port [code] in Script").Evaluate(script_environment());
    return NodeStatus::kSuccess;
  }
  PortScript script_;
};

class ScriptConditionNode final : public ConditionNode {
 public:
  ScriptConditionNode(const std::string& name, const NodeConfig& config) : ConditionNode(name, config) {
    if (const PortBinding* b = FindPort("code"); b == nullptr || !b->is_pointer)
      script_.Get(*this, "code", "Missing port [code] in ScriptCondition");
  }
  static PortsList ProvidedPorts() {
    return {InputPort("code", "Piece of code that can be parsed. Must return false or true")};
  }

 private:
  NodeStatus Tick() override {
    const Script& s = script_.Get(*this, "code", "Missing port [code] in ScriptCondition");
    return s.EvaluateAsBool(script_environment()) ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }
  PortScript script_;
};

// SetBlackboard: writes "value" (text, or a copy of another entry) into the key "output_key";
// text written into a typed entry is parsed into that type.
class SetBlackboardNode final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList ProvidedPorts() {
    return {InputPort("value", "Value to be written into the output_key"),
            BidirectionalPort("output_key", "Name of the blackboard entry where the value should be written")};
  }

 private:
  NodeStatus Tick() override {
    const Expected<std::string> output_key = GetInput<std::string>("output_key");
    if (!output_key) throw RuntimeError("missing port [output_key]");
    const PortBinding* value_port = FindPort("value");
    if (value_port == nullptr) throw RuntimeError("missing port [value]");
    Blackboard& bb = blackboard();
    Blackboard::Entry* dst = bb.GetEntry(*output_key);
    Value out;
    std::string_view source_key;
    if (IsPointer(value_port->raw, &source_key)) {
      const Blackboard::Entry* src = bb.GetEntry(source_key);
      if (src == nullptr) throw RuntimeError("Can't find the port referred by [value]");
      if (dst == nullptr) dst = bb.CreateEntry(*output_key, src->info);
      out = src->value;
    } else {
      out = Value(value_port->raw);
    }
    if (out.empty()) return NodeStatus::kFailure;
    if (dst != nullptr && *dst->info.type != typeid(std::string) && out.IsString()) {
      try {
        Value parsed = dst->info.ParseString(out.string_value());
        out = std::move(parsed);
      } catch (const std::exception& e) {
        throw RuntimeError("Can't convert string [" + out.string_value() + "] to type [" +
                           DemangledTypeName(*dst->info.type) + "]: " + e.what());
      }
    }
    bb.Set(*output_key, out);
    return NodeStatus::kSuccess;
  }
  static bool IsPointer(std::string_view s, std::string_view* key) {
    std::size_t a = 0, b = s.size();
    while (a < b && s[a] == ' ') ++a;
    while (b > a && s[b - 1] == ' ') --b;
    if (b - a < 3 || s[a] != '{' || s[b - 1] != '}') return false;
    *key = s.substr(a + 1, b - a - 2);
    return true;
  }
};

class UnsetBlackboardNode final : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;
  static PortsList ProvidedPorts() { return {InputPort<std::string>("key", "Key of the entry to remove")}; }

 private:
  NodeStatus Tick() override {
    const Expected<std::string> key = GetInput<std::string>("key");
    if (!key) throw RuntimeError("missing input port [key]");
    blackboard().Unset(*key);
    return NodeStatus::kSuccess;
  }
};

// WasEntryUpdated: SUCCESS when the entry was written since the previous tick of this node.
class EntryUpdatedAction final : public SyncActionNode {
 public:
  EntryUpdatedAction(const std::string& name, const NodeConfig& config)
      : SyncActionNode(name, config), key_(EntryKey(*this)) {}
  static PortsList ProvidedPorts() { return {InputPort<Value>("entry", "Entry to check")}; }

 private:
  NodeStatus Tick() override {
    const Blackboard::Entry* entry = blackboard().GetEntry(key_);
    if (entry == nullptr) return NodeStatus::kFailure;
    const uint64_t previous = sequence_id_;
    sequence_id_ = entry->sequence_id;
    return previous != sequence_id_ ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }
  std::string key_;
  uint64_t sequence_id_ = 0;
};

// Sleep: RUNNING until msec have passed on the tree clock.
class SleepNode final : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;
  static PortsList ProvidedPorts() { return {InputPort<unsigned>("msec")}; }

 private:
  NodeStatus OnStart() override {
    const Expected<unsigned> msec = GetInput<unsigned>("msec");
    if (!msec) throw RuntimeError("Missing parameter [msec] in SleepNode");
    if (*msec == 0) return NodeStatus::kSuccess;
    SetStatus(NodeStatus::kRunning);
    deadline_ = Now() + milliseconds(*msec);
    return NodeStatus::kRunning;
  }
  NodeStatus OnRunning() override { return Now() >= deadline_ ? NodeStatus::kSuccess : NodeStatus::kRunning; }
  void OnHalted() override {}
  nanoseconds deadline_{0};
};

}  // namespace

void detail::RegisterActionNodes(Factory& f) {
  using NT = NodeType;
  using detail::Builder;
  using detail::BuilderWith;
  using detail::Manifest;
  f.Register(Manifest(NT::kAction, "AlwaysSuccess"), BuilderWith<AlwaysNode>(NodeStatus::kSuccess));
  f.Register(Manifest(NT::kAction, "AlwaysFailure"), BuilderWith<AlwaysNode>(NodeStatus::kFailure));
  f.Register(Manifest(NT::kAction, "Script", ScriptNode::ProvidedPorts()), Builder<ScriptNode>());
  f.Register(Manifest(NT::kCondition, "ScriptCondition", ScriptConditionNode::ProvidedPorts()),
             Builder<ScriptConditionNode>());
  f.Register(Manifest(NT::kAction, "SetBlackboard", SetBlackboardNode::ProvidedPorts()), Builder<SetBlackboardNode>());
  f.Register(Manifest(NT::kAction, "UnsetBlackboard", UnsetBlackboardNode::ProvidedPorts()),
             Builder<UnsetBlackboardNode>());
  f.Register(Manifest(NT::kAction, "Sleep", SleepNode::ProvidedPorts()), Builder<SleepNode>());
  f.Register(Manifest(NT::kAction, "WasEntryUpdated", EntryUpdatedAction::ProvidedPorts()),
             Builder<EntryUpdatedAction>());
}

}  // namespace marionette::bt
