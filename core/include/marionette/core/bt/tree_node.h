#pragma once
// Tree nodes with BehaviorTree.CPP 4.x tick/halt semantics.
//
// A node is ticked through ExecuteTick(): preconditions (_failureIf _successIf _skipIf _while)
// may decide the result without calling Tick(); postconditions (_onSuccess _onFailure _post)
// run when the result is SUCCESS/FAILURE; a SKIPPED node reports SKIPPED but stays IDLE.
// HaltNode() interrupts a RUNNING node (Halt(), then _onHalted). Parents halt the children they
// abandon; a completed child is reset to IDLE by its parent.
//
// Categories to derive from: ControlNode (children), DecoratorNode (one child), SyncActionNode
// and ConditionNode (never RUNNING), StatefulActionNode (OnStart/OnRunning/OnHalted: an
// asynchronous action spread over many ticks, which must never block).
//
// Time comes from the tree's injected Clock (Now()); nodes never sleep. Errors during a tick
// throw NodeExecutionError naming the node and its source line.

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "marionette/core/bt/blackboard.h"
#include "marionette/core/bt/clock.h"
#include "marionette/core/bt/ports.h"
#include "marionette/core/bt/script.h"
#include "marionette/core/bt/status.h"
#include "marionette/core/bt/value.h"

namespace marionette::bt {

class TreeNode;
struct NodeManifest;

struct SourceLocation {
  std::string file;
  int line = 0;
};

// "FILE:LINE: " (or "" when unknown).
std::string LocationPrefix(const SourceLocation& location);

// Called on every status change of a node: (tree clock time, node, previous, new status).
using StatusChangeCallback = std::function<void(std::chrono::nanoseconds, const TreeNode&, NodeStatus, NodeStatus)>;

// State shared by the nodes of one tree.
struct TreeContext {
  const Clock* clock = nullptr;
  bool wake_up = false;  // a node asked to be ticked again at once (BehaviorTree.CPP's WakeUpSignal)
  std::shared_ptr<const EnumsTable> enums;
  std::vector<std::pair<int, StatusChangeCallback>> observers;
};

enum class PreCondition : uint8_t { kFailureIf = 0, kSuccessIf, kSkipIf, kWhile };
enum class PostCondition : uint8_t { kOnHalted = 0, kOnFailure, kOnSuccess, kPost };
inline constexpr std::array<const char*, 4> kPreConditionNames = {"_failureIf", "_successIf", "_skipIf", "_while"};
inline constexpr std::array<const char*, 4> kPostConditionNames = {"_onHalted", "_onFailure", "_onSuccess", "_post"};

// One port of a node instance: its text in the XML (or its default) and how it resolves.
struct PortBinding {
  std::string name;
  std::string raw;      // "{key}", "{=}", "=", or a literal
  bool input = false;   // readable with GetInput
  bool output = false;  // writable with SetOutput
  bool is_pointer = false;
  std::string key;      // blackboard key when is_pointer
  const PortInfo* info = nullptr;  // declared port (null for SubTree remapping)

  // Caches (the tree is ticked by one thread).
  mutable const std::type_info* literal_type = nullptr;
  mutable Value literal;
  mutable uint64_t entry_version = ~uint64_t{0};
  mutable Blackboard::Entry* entry = nullptr;
};

// Everything a node instance is built from.
struct NodeConfig {
  std::shared_ptr<Blackboard> blackboard;
  std::vector<PortBinding> ports;
  std::array<std::string, 4> pre_conditions;   // script text by PreCondition, "" = none
  std::array<std::string, 4> post_conditions;  // script text by PostCondition, "" = none
  std::vector<std::pair<std::string, std::string>> other_attributes;
  std::string path;  // full path, e.g. "MySub/Sequence::3"
  uint16_t uid = 0;
  const NodeManifest* manifest = nullptr;
  TreeContext* context = nullptr;
  SourceLocation location;
};

// A tick-time error with the node it happened in.
class NodeExecutionError : public RuntimeError {
 public:
  NodeExecutionError(const TreeNode& node, const std::string& reason);
  const std::string& node_path() const { return node_path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string node_path_;
  std::string reason_;
};

class TreeNode {
 public:
  TreeNode(std::string name, NodeConfig config);
  virtual ~TreeNode();
  TreeNode(const TreeNode&) = delete;
  TreeNode& operator=(const TreeNode&) = delete;

  virtual NodeType type() const = 0;

  // Pre-conditions, Tick(), post-conditions, status update. Throws NodeExecutionError.
  virtual NodeStatus ExecuteTick();
  // Halt() then the _onHalted script.
  void HaltNode();

  NodeStatus status() const { return status_; }
  bool IsHalted() const { return status_ == NodeStatus::kIdle; }
  const std::string& name() const { return name_; }
  const std::string& registration_id() const { return registration_id_; }
  uint16_t uid() const { return config_.uid; }
  const std::string& full_path() const { return config_.path; }
  const NodeConfig& config() const { return config_; }
  const SourceLocation& location() const { return config_.location; }
  const std::vector<TreeNode*>& children() const { return children_; }

  // Reads an input port: a literal is parsed (cached), "{key}" reads the blackboard (a text
  // entry is parsed into T). Error when the port is absent, the entry empty or not convertible.
  template <typename T>
  Expected<T> GetInput(std::string_view port) const;
  // Writes an output port ("{key}", or "{=}" for the key named as the port).
  template <typename T>
  Result SetOutput(std::string_view port, const T& value);
  // The binding of a port (input or output), or nullptr.
  const PortBinding* FindPort(std::string_view port) const;

  std::chrono::nanoseconds Now() const { return config_.context->clock->Now(); }
  Blackboard& blackboard() const { return *config_.blackboard; }
  ScriptEnvironment script_environment() const {
    return {config_.blackboard.get(), config_.context->enums.get()};
  }

  // Used by the tree builder.
  void AddChild(TreeNode* child) { children_.push_back(child); }
  void SetRegistrationId(std::string id) { registration_id_ = std::move(id); }
  // Parses the pre/post-condition scripts of the config (throws ScriptSyntaxError).
  void ParseConditionScripts();
  // Parses `text` as T like a port literal (enums by name, numbers, bool, vectors...).
  template <typename T>
  T ParseText(std::string_view text) const;

 protected:
  // The node's behaviour. Must not return IDLE.
  virtual NodeStatus Tick() = 0;
  // Interrupts the node (called only through HaltNode); must leave it IDLE.
  virtual void Halt() = 0;

  // Throws RuntimeError for IDLE (use ResetStatus).
  void SetStatus(NodeStatus status);
  void ResetStatus();
  // Asks Tree::TickOnce to tick the root again at once (the reference's emitWakeUpSignal).
  void EmitWakeUpSignal() { config_.context->wake_up = true; }
  bool RequiresWakeUp() const { return true; }

  std::vector<TreeNode*> children_;

 private:
  friend class ControlNode;
  friend class DecoratorNode;
  friend class Tree;
  struct Conditions {
    std::array<std::optional<Script>, 4> pre;
    std::array<std::optional<Script>, 4> post;
  };
  // SUCCESS/FAILURE/SKIPPED when a precondition decides, else nullopt.
  std::optional<NodeStatus> CheckPreConditions();
  void RunPostCondition(PostCondition which);
  void NotifyStatusChange(NodeStatus previous, NodeStatus next);
  const Blackboard::Entry* ResolveEntry(const PortBinding& binding) const;
  std::string MissingPortMessage(std::string_view port) const;

  std::string name_;
  std::string registration_id_;
  NodeConfig config_;
  NodeStatus status_ = NodeStatus::kIdle;
  std::unique_ptr<Conditions> conditions_;
};

//------------------------------------------------------------------------------------------
// Node categories

class ControlNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeType type() const override { return NodeType::kControl; }

 protected:
  void Halt() override;
  // Halts child i if RUNNING, then resets it to IDLE.
  void HaltChild(std::size_t i);
  void HaltChildren(std::size_t first = 0);
  void ResetChildren() { HaltChildren(0); }
};

class DecoratorNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  NodeType type() const override { return NodeType::kDecorator; }
  // Also resets a child that completed during this tick.
  NodeStatus ExecuteTick() override;

 protected:
  TreeNode* child() const { return children_.front(); }
  void Halt() override;
  // Halts the child if RUNNING, then resets it to IDLE.
  void ResetChild();
};

class LeafNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
};

// An action that completes within one tick.
class SyncActionNode : public LeafNode {
 public:
  using LeafNode::LeafNode;
  NodeType type() const override { return NodeType::kAction; }
  // Throws when Tick() returns RUNNING.
  NodeStatus ExecuteTick() override;

 protected:
  void Halt() override { ResetStatus(); }
};

class ConditionNode : public LeafNode {
 public:
  using LeafNode::LeafNode;
  NodeType type() const override { return NodeType::kCondition; }

 protected:
  void Halt() override { ResetStatus(); }
};

// An asynchronous action: OnStart() when ticked from IDLE, OnRunning() while RUNNING,
// OnHalted() when interrupted while RUNNING.
class StatefulActionNode : public LeafNode {
 public:
  using LeafNode::LeafNode;
  NodeType type() const override { return NodeType::kAction; }

 protected:
  virtual NodeStatus OnStart() = 0;
  virtual NodeStatus OnRunning() = 0;
  virtual void OnHalted() = 0;
  bool IsHaltRequested() const { return halt_requested_; }

 private:
  NodeStatus Tick() final;
  void Halt() final;
  bool halt_requested_ = false;
};

// Leaves from a function (registered with Factory::RegisterSimpleAction/Condition).
using SimpleTickFunction = std::function<NodeStatus(TreeNode&)>;

class SimpleActionNode final : public SyncActionNode {
 public:
  SimpleActionNode(std::string name, NodeConfig config, SimpleTickFunction tick)
      : SyncActionNode(std::move(name), std::move(config)), tick_(std::move(tick)) {}

 private:
  NodeStatus Tick() override;
  SimpleTickFunction tick_;
};

class SimpleConditionNode final : public ConditionNode {
 public:
  SimpleConditionNode(std::string name, NodeConfig config, SimpleTickFunction tick)
      : ConditionNode(std::move(name), std::move(config)), tick_(std::move(tick)) {}

 private:
  NodeStatus Tick() override { return tick_(*this); }
  SimpleTickFunction tick_;
};

//------------------------------------------------------------------------------------------
// Templates

template <typename T>
T TreeNode::ParseText(std::string_view text) const {
  if constexpr (std::is_same_v<T, Value>) {
    return Value(std::string(text));
  } else if constexpr (std::is_enum_v<T> && !std::is_same_v<T, NodeStatus>) {
    if (const EnumsTable* enums = config_.context->enums.get()) {
      if (const auto it = enums->find(std::string(text)); it != enums->end()) return static_cast<T>(it->second);
    }
    int number = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), number);
    if (ec == std::errc() && ptr == text.data() + text.size()) return static_cast<T>(number);
    if constexpr (StringConverter<T>::kAvailable) {
      return ConvertFromString<T>(text);
    } else {
      throw RuntimeError("Can't convert string [" + std::string(text) + "] to " + TypeName<T>());
    }
  } else if constexpr (StringConverter<T>::kAvailable) {
    return ConvertFromString<T>(text);
  } else {
    throw RuntimeError("No StringConverter for type [" + TypeName<T>() + "] to parse [" + std::string(text) + "]");
  }
}

template <typename T>
Expected<T> TreeNode::GetInput(std::string_view port) const {
  const PortBinding* binding = FindPort(port);
  if (binding == nullptr || !binding->input) return Expected<T>::Error(MissingPortMessage(port));
  try {
    if (!binding->is_pointer) {
      if (binding->literal_type != &typeid(T)) {
        if constexpr (std::is_same_v<T, Value>) {
          binding->literal = Value(binding->raw);
        } else {
          binding->literal = Value(ParseText<T>(binding->raw));
        }
        binding->literal_type = &typeid(T);
      }
      if constexpr (std::is_same_v<T, Value>) {
        return binding->literal;
      } else {
        return binding->literal.template TryCast<T>();
      }
    }
    const Blackboard::Entry* entry = ResolveEntry(*binding);
    if (entry == nullptr || entry->value.empty())
      return Expected<T>::Error("getInput() failed because it was unable to find the key [" + std::string(port) +
                                "] remapped to [" + binding->key + "]");
    if constexpr (std::is_same_v<T, Value>) {
      return entry->value;
    } else {
      if constexpr (!std::is_same_v<T, std::string>) {
        if (entry->value.IsString()) return ParseText<T>(entry->value.string_value());
      }
      return entry->value.template TryCast<T>();
    }
  } catch (const std::exception& e) {
    return Expected<T>::Error(std::string("getInput(): ") + e.what());
  }
}

template <typename T>
Result TreeNode::SetOutput(std::string_view port, const T& value) {
  const PortBinding* binding = FindPort(port);
  if (binding == nullptr || !binding->output)
    return Result::Error("setOutput() failed: NodeConfig::output_ports does not contain the key: [" +
                         std::string(port) + "]");
  if (!binding->is_pointer) return Result::Error("setOutput requires a blackboard pointer. Use {}");
  config_.blackboard->Set(binding->key, value);
  return {};
}

}  // namespace marionette::bt
