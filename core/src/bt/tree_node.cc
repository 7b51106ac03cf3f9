#include "marionette/core/bt/tree_node.h"

#include "marionette/core/bt/factory.h"

namespace marionette::bt {

std::string LocationPrefix(const SourceLocation& location) {
  if (location.file.empty() && location.line <= 0) return "";
  return location.file + ":" + std::to_string(location.line) + ": ";
}

NodeExecutionError::NodeExecutionError(const TreeNode& node, const std::string& reason)
    : RuntimeError(LocationPrefix(node.location()) + "node '" + node.name() + "' (" + node.registration_id() +
                   "): " + reason),
      node_path_(node.full_path()),
      reason_(reason) {}

TreeNode::TreeNode(std::string name, NodeConfig config) : name_(std::move(name)), config_(std::move(config)) {}

TreeNode::~TreeNode() = default;

const PortBinding* TreeNode::FindPort(std::string_view port) const {
  for (const PortBinding& b : config_.ports)
    if (b.name == port) return &b;
  return nullptr;
}

std::string TreeNode::MissingPortMessage(std::string_view port) const {
  if (config_.manifest != nullptr && config_.manifest->ports.count(std::string(port)) == 0)
    return "getInput() of node '" + config_.path + "' failed because the manifest doesn't contain the key: [" +
           std::string(port) + "]";
  return "getInput() of node '" + config_.path + "' failed because nor the manifest or the XML contain the key: [" +
         std::string(port) + "]";
}

const Blackboard::Entry* TreeNode::ResolveEntry(const PortBinding& binding) const {
  const uint64_t version = config_.blackboard->structure_version();
  if (binding.entry_version != version) {
    binding.entry = config_.blackboard->GetEntry(binding.key);
    binding.entry_version = version;
  }
  return binding.entry;
}

void TreeNode::ParseConditionScripts() {
  bool any = false;
  for (const std::string& s : config_.pre_conditions) any = any || !s.empty();
  for (const std::string& s : config_.post_conditions) any = any || !s.empty();
  if (!any) return;
  conditions_ = std::make_unique<Conditions>();
  auto parse = [](const char* attribute, const std::string& code) {
    try {
      return Script::Parse(code);
    } catch (const ScriptSyntaxError& e) {
      throw ScriptSyntaxError(std::string(attribute) + "=\"" + code + "\": " + e.what(), e.position());
    }
  };
  for (std::size_t i = 0; i < 4; ++i) {
    if (!config_.pre_conditions[i].empty()) conditions_->pre[i] = parse(kPreConditionNames[i], config_.pre_conditions[i]);
    if (!config_.post_conditions[i].empty())
      conditions_->post[i] = parse(kPostConditionNames[i], config_.post_conditions[i]);
  }
}

std::optional<NodeStatus> TreeNode::CheckPreConditions() {
  const ScriptEnvironment env = script_environment();
  for (std::size_t i = 0; i < 4; ++i) {
    const std::optional<Script>& script = conditions_->pre[i];
    if (!script) continue;
    const auto which = static_cast<PreCondition>(i);
    if (status_ == NodeStatus::kIdle || status_ == NodeStatus::kSkipped) {
      // _failureIf, _successIf, _skipIf are evaluated only when the node starts.
      if (script->EvaluateAsBool(env)) {
        if (which == PreCondition::kFailureIf) return NodeStatus::kFailure;
        if (which == PreCondition::kSuccessIf) return NodeStatus::kSuccess;
        if (which == PreCondition::kSkipIf) return NodeStatus::kSkipped;
      } else if (which == PreCondition::kWhile) {
        return NodeStatus::kSkipped;
      }
    } else if (status_ == NodeStatus::kRunning && which == PreCondition::kWhile) {
      // _while is checked on every tick: when it turns false the running node is halted.
      if (!script->EvaluateAsBool(env)) {
        HaltNode();
        return NodeStatus::kSkipped;
      }
    }
  }
  return std::nullopt;
}

void TreeNode::RunPostCondition(PostCondition which) {
  const std::optional<Script>& script = conditions_->post[static_cast<std::size_t>(which)];
  if (script) script->Evaluate(script_environment());
}

NodeStatus TreeNode::ExecuteTick() {
  try {
    NodeStatus new_status;
    if (conditions_) {
      if (const std::optional<NodeStatus> decided = CheckPreConditions()) {
        new_status = *decided;
      } else {
        new_status = Tick();
      }
      if (new_status == NodeStatus::kSuccess) RunPostCondition(PostCondition::kOnSuccess);
      if (new_status == NodeStatus::kFailure) RunPostCondition(PostCondition::kOnFailure);
      if (IsCompleted(new_status)) RunPostCondition(PostCondition::kPost);
    } else {
      new_status = Tick();
    }
    // A skipped node stays as it was (IDLE); only its parent sees SKIPPED.
    if (new_status != NodeStatus::kSkipped) SetStatus(new_status);
    return new_status;
  } catch (const NodeExecutionError&) {
    throw;
  } catch (const std::exception& e) {
    throw NodeExecutionError(*this, e.what());
  }
}

void TreeNode::HaltNode() {
  Halt();
  if (conditions_) RunPostCondition(PostCondition::kOnHalted);
}

void TreeNode::SetStatus(NodeStatus status) {
  if (status == NodeStatus::kIdle)
    throw RuntimeError("Node [" + name_ + "]: you are not allowed to set manually the status to IDLE");
  const NodeStatus previous = status_;
  status_ = status;
  if (previous != status && !config_.context->observers.empty()) NotifyStatusChange(previous, status);
}

void TreeNode::ResetStatus() {
  const NodeStatus previous = status_;
  status_ = NodeStatus::kIdle;
  if (previous != NodeStatus::kIdle && !config_.context->observers.empty())
    NotifyStatusChange(previous, NodeStatus::kIdle);
}

void TreeNode::NotifyStatusChange(NodeStatus previous, NodeStatus next) {
  const std::chrono::nanoseconds now = config_.context->clock->Now();
  for (const auto& [id, callback] : config_.context->observers) callback(now, *this, previous, next);
}

//------------------------------------------------------------------------------------------

void ControlNode::Halt() {
  ResetChildren();
  ResetStatus();
}

void ControlNode::HaltChild(std::size_t i) {
  TreeNode* child = children_[i];
  if (child->status() == NodeStatus::kRunning) child->HaltNode();
  child->ResetStatus();
}

void ControlNode::HaltChildren(std::size_t first) {
  for (std::size_t i = first; i < children_.size(); ++i) HaltChild(i);
}

NodeStatus DecoratorNode::ExecuteTick() {
  const NodeStatus status = TreeNode::ExecuteTick();
  TreeNode* c = child();
  if (IsCompleted(c->status())) c->ResetStatus();
  return status;
}

void DecoratorNode::Halt() {
  ResetChild();
  ResetStatus();
}

void DecoratorNode::ResetChild() {
  if (children_.empty()) return;
  TreeNode* c = child();
  if (c->status() == NodeStatus::kRunning) c->HaltNode();
  c->ResetStatus();
}

NodeStatus SyncActionNode::ExecuteTick() {
  const NodeStatus status = TreeNode::ExecuteTick();
  if (status == NodeStatus::kRunning) throw NodeExecutionError(*this, "SyncActionNode MUST never return RUNNING");
  return status;
}

NodeStatus StatefulActionNode::Tick() {
  const NodeStatus previous = status();
  if (previous == NodeStatus::kIdle) {
    halt_requested_ = false;
    const NodeStatus s = OnStart();
    if (s == NodeStatus::kIdle) throw RuntimeError("StatefulActionNode::onStart() must not return IDLE");
    return s;
  }
  if (previous == NodeStatus::kRunning) {
    const NodeStatus s = OnRunning();
    if (s == NodeStatus::kIdle) throw RuntimeError("StatefulActionNode::onRunning() must not return IDLE");
    return s;
  }
  return previous;
}

void StatefulActionNode::Halt() {
  halt_requested_ = true;
  if (status() == NodeStatus::kRunning) OnHalted();
  ResetStatus();
}

NodeStatus SimpleActionNode::Tick() {
  NodeStatus previous = status();
  if (previous == NodeStatus::kIdle) {
    SetStatus(NodeStatus::kRunning);
    previous = NodeStatus::kRunning;
  }
  const NodeStatus s = tick_(*this);
  if (s != previous) SetStatus(s);
  return s;
}

}  // namespace marionette::bt
