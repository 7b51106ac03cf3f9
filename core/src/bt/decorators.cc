// Builtin decorator nodes (BehaviorTree.CPP 4.x semantics): Inverter, Force*, Repeat, Retry,
// KeepRunningUntilFailure, the thesis's InfiniteLoop, Timeout, Delay, RunOnce, Loop*,
// Precondition, SkipUnlessUpdated, WaitValueUpdate. Timers read the tree's injected clock.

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

//------------------------------------------------------------------------------------------
// Decorators

class InverterNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 private:
  NodeStatus Tick() override {
    SetStatus(NodeStatus::kRunning);
    switch (const NodeStatus s = child()->ExecuteTick()) {
      case NodeStatus::kSuccess: ResetChild(); return NodeStatus::kFailure;
      case NodeStatus::kFailure: ResetChild(); return NodeStatus::kSuccess;
      case NodeStatus::kRunning:
      case NodeStatus::kSkipped: return s;
      case NodeStatus::kIdle: ThrowIdleChild(*this);
    }
    return status();
  }
};

// ForceSuccess (forced = SUCCESS) and ForceFailure (forced = FAILURE).
class ForceNode final : public DecoratorNode {
 public:
  ForceNode(const std::string& name, const NodeConfig& config, NodeStatus forced)
      : DecoratorNode(name, config), forced_(forced) {}

 private:
  NodeStatus Tick() override {
    SetStatus(NodeStatus::kRunning);
    const NodeStatus s = child()->ExecuteTick();
    if (IsCompleted(s)) {
      ResetChild();
      return forced_;
    }
    return s;
  }
  NodeStatus forced_;
};

class RepeatNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList ProvidedPorts() {
    return {InputPort<int>("num_cycles", "Repeat a successful child up to N times. Use -1 to create an infinite loop.")};
  }

 private:
  NodeStatus Tick() override {
    const Expected<int> cycles = GetInput<int>("num_cycles");
    if (!cycles) ThrowMissing("num_cycles", "RepeatNode");
    num_cycles_ = *cycles;
    bool loop = count_ < num_cycles_ || num_cycles_ == -1;
    SetStatus(NodeStatus::kRunning);
    while (loop) {
      const NodeStatus previous = child()->status();
      switch (child()->ExecuteTick()) {
        case NodeStatus::kSuccess:
          ++count_;
          loop = count_ < num_cycles_ || num_cycles_ == -1;
          ResetChild();
          if (RequiresWakeUp() && previous == NodeStatus::kIdle && loop) {
            EmitWakeUpSignal();
            return NodeStatus::kRunning;
          }
          break;
        case NodeStatus::kFailure:
          count_ = 0;
          ResetChild();
          return NodeStatus::kFailure;
        case NodeStatus::kRunning: return NodeStatus::kRunning;
        case NodeStatus::kSkipped:
          ResetChild();
          return NodeStatus::kSkipped;  // the counter is kept
        case NodeStatus::kIdle: ThrowIdleChild(*this);
      }
    }
    count_ = 0;
    return NodeStatus::kSuccess;
  }
  void Halt() override {
    count_ = 0;
    DecoratorNode::Halt();
  }
  int num_cycles_ = 0;
  int count_ = 0;
};

class RetryNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList ProvidedPorts() {
    return {InputPort<int>("num_attempts",
                           "Execute again a failing child up to N times. Use -1 to create an infinite loop.")};
  }

 private:
  NodeStatus Tick() override {
    const Expected<int> attempts = GetInput<int>("num_attempts");
    if (!attempts) ThrowMissing("num_attempts", "RetryNode");
    max_attempts_ = *attempts;
    bool loop = tries_ < max_attempts_ || max_attempts_ == -1;
    SetStatus(NodeStatus::kRunning);
    while (loop) {
      const NodeStatus previous = child()->status();
      switch (child()->ExecuteTick()) {
        case NodeStatus::kSuccess:
          tries_ = 0;
          ResetChild();
          return NodeStatus::kSuccess;
        case NodeStatus::kFailure: {
          ++tries_;
          // The child may have changed the number of attempts.
          if (const Expected<int> again = GetInput<int>("num_attempts")) max_attempts_ = *again;
          loop = tries_ < max_attempts_ || max_attempts_ == -1;
          ResetChild();
          if (RequiresWakeUp() && previous == NodeStatus::kIdle && loop) {
            EmitWakeUpSignal();
            return NodeStatus::kRunning;
          }
          break;
        }
        case NodeStatus::kRunning: return NodeStatus::kRunning;
        case NodeStatus::kSkipped:
          ResetChild();
          return NodeStatus::kSkipped;
        case NodeStatus::kIdle: ThrowIdleChild(*this);
      }
    }
    tries_ = 0;
    return NodeStatus::kFailure;
  }
  void Halt() override {
    tries_ = 0;
    DecoratorNode::Halt();
  }
  int max_attempts_ = 0;
  int tries_ = 0;
};

class KeepRunningUntilFailureNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 private:
  NodeStatus Tick() override {
    SetStatus(NodeStatus::kRunning);
    switch (child()->ExecuteTick()) {
      case NodeStatus::kFailure: ResetChild(); return NodeStatus::kFailure;
      case NodeStatus::kSuccess: ResetChild(); return NodeStatus::kRunning;
      case NodeStatus::kRunning: return NodeStatus::kRunning;
      default: break;
    }
    return status();
  }
};

// The thesis's InfiniteLoop: ticks its child forever, restarting it whenever it completes;
// it never completes itself (only a halt or a _while precondition stops it).
class InfiniteLoopNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 private:
  NodeStatus Tick() override {
    SetStatus(NodeStatus::kRunning);
    const NodeStatus s = child()->ExecuteTick();
    if (s == NodeStatus::kIdle) ThrowIdleChild(*this);
    if (s != NodeStatus::kRunning) ResetChild();
    return NodeStatus::kRunning;
  }
};

// Timeout: FAILURE (halting the child) when the child is still RUNNING msec after it started.
class TimeoutNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList ProvidedPorts() {
    return {InputPort<unsigned>("msec", "After a certain amount of time, halt() the child if it is still running.")};
  }

 private:
  NodeStatus Tick() override {
    const Expected<unsigned> msec = GetInput<unsigned>("msec");
    if (!msec) ThrowMissing("msec", "TimeoutNode");
    if (!started_) {
      started_ = true;
      SetStatus(NodeStatus::kRunning);
      deadline_ = Now() + milliseconds(*msec);
      armed_ = *msec > 0;
    }
    if (armed_ && Now() >= deadline_ && child()->status() == NodeStatus::kRunning) {
      // The reference's timer thread halts the child when the deadline passes.
      ResetChild();
      started_ = false;
      return NodeStatus::kFailure;
    }
    const NodeStatus s = child()->ExecuteTick();
    if (IsCompleted(s)) {
      started_ = false;
      ResetChild();
    }
    return s;
  }
  void Halt() override {
    started_ = false;
    DecoratorNode::Halt();
  }
  bool started_ = false;
  bool armed_ = false;
  nanoseconds deadline_{0};
};

// Delay: RUNNING for delay_msec, then ticks the child and returns its status.
class DelayNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList ProvidedPorts() {
    return {InputPort<unsigned>("delay_msec", "Tick the child after a few milliseconds")};
  }

 private:
  NodeStatus Tick() override {
    const Expected<unsigned> msec = GetInput<unsigned>("delay_msec");
    if (!msec) ThrowMissing("delay_msec", "DelayNode");
    if (!started_) {
      // The reference arms a timer thread and returns RUNNING: the child is never ticked in
      // the starting tick, even for delay_msec = 0.
      started_ = true;
      SetStatus(NodeStatus::kRunning);
      deadline_ = Now() + milliseconds(*msec);
      return NodeStatus::kRunning;
    }
    if (Now() >= deadline_) {
      const NodeStatus s = child()->ExecuteTick();
      if (IsCompleted(s)) {
        started_ = false;
        ResetChild();
      }
      return s;
    }
    return NodeStatus::kRunning;
  }
  void Halt() override {
    started_ = false;
    DecoratorNode::Halt();
  }
  bool started_ = false;
  nanoseconds deadline_{0};
};

// RunOnce: ticks the child until it completes once; afterwards SKIPPED (then_skip) or the same
// status forever. Not reset by a halt, as in the reference.
class RunOnceNode final : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList ProvidedPorts() {
    return {InputPort<bool>("then_skip", true,
                            "If true, skip after the first execution, otherwise return the same NodeStatus "
                            "returned once by the child.")};
  }

 private:
  NodeStatus Tick() override {
    bool skip = true;
    if (const Expected<bool> r = GetInput<bool>("then_skip")) skip = *r;
    if (done_) return skip ? NodeStatus::kSkipped : returned_;
    SetStatus(NodeStatus::kRunning);
    const NodeStatus s = child()->ExecuteTick();
    if (IsCompleted(s)) {
      done_ = true;
      returned_ = s;
      ResetChild();
    }
    return s;
  }
  bool done_ = false;
  NodeStatus returned_ = NodeStatus::kIdle;
};

// LoopInt/LoopBool/LoopDouble/LoopString: pops the front of the "queue" (a literal "a;b;c",
// a text entry, a std::vector<T> or a shared std::deque<T> entry, which is consumed) into
// "value" and ticks the child, until the queue is empty (then "if_empty") or the child fails.
template <typename T>
class LoopNode final : public DecoratorNode {
 public:
  using Queue = std::shared_ptr<std::deque<T>>;
  LoopNode(const std::string& name, const NodeConfig& config) : DecoratorNode(name, config) {
    const PortBinding* b = FindPort("queue");
    if (b != nullptr && !b->is_pointer) static_queue_ = Parse(b->raw);
  }
  static PortsList ProvidedPorts() {
    return {BidirectionalPort("queue"),
            InputPort<NodeStatus>("if_empty", NodeStatus::kSuccess,
                                  "Status to return if queue is empty: SUCCESS, FAILURE, SKIPPED"),
            OutputPort<T>("value")};
  }

 private:
  static Queue Parse(std::string_view text) {
    auto q = std::make_shared<std::deque<T>>();
    for (std::string_view part : SplitString(text, ';')) q->push_back(ConvertFromString<T>(part));
    return q;
  }
  NodeStatus Tick() override {
    bool popped = false;
    if (status() == NodeStatus::kIdle) {
      child_running_ = false;
      current_.reset();
      if (static_queue_) current_ = std::make_shared<std::deque<T>>(*static_queue_);
    }
    if (!child_running_) {
      const PortBinding* b = FindPort("queue");
      if (!static_queue_ && b != nullptr && b->is_pointer) {
        Blackboard::Entry* entry = blackboard().GetEntry(b->key);
        if (entry == nullptr) entry = blackboard().CreateEntry(b->key, b->info->type);
        const Value& v = entry->value;
        if (const Queue* shared = v.ObjectPtr<Queue>()) {
          current_ = *shared;
        } else if (!current_) {
          if (const auto* vec = v.ObjectPtr<std::vector<T>>()) {
            current_ = std::make_shared<std::deque<T>>(vec->begin(), vec->end());
          } else if (v.IsString()) {
            current_ = Parse(v.string_value());
          } else if (!v.empty()) {
            throw RuntimeError("LoopNode: port 'queue' must contain either SharedQueue<T>, std::vector<T>, or a string");
          }
        }
      }
      if (current_ && !current_->empty()) {
        T value = std::move(current_->front());
        current_->pop_front();
        popped = true;
        if (const Result r = SetOutput("value", value); !r) throw RuntimeError(r.error());
      }
    }
    if (!popped && !child_running_) return GetInput<NodeStatus>("if_empty").value();
    if (status() == NodeStatus::kIdle) SetStatus(NodeStatus::kRunning);
    const NodeStatus s = child()->ExecuteTick();
    child_running_ = s == NodeStatus::kRunning;
    if (IsCompleted(s)) ResetChild();
    return s == NodeStatus::kFailure ? NodeStatus::kFailure : NodeStatus::kRunning;
  }
  Queue static_queue_;
  Queue current_;
  bool child_running_ = false;
};

class PreconditionNode final : public DecoratorNode {
 public:
  PreconditionNode(const std::string& name, const NodeConfig& config) : DecoratorNode(name, config) {
    if (const PortBinding* b = FindPort("if"); b != nullptr && !b->is_pointer)
      script_.Get(*this, "if", "Missing parameter [if] in Precondition");
  }
  static PortsList ProvidedPorts() {
    return {InputPort<std::string>("if"),
            InputPort<NodeStatus>("else", NodeStatus::kFailure, "Return status if condition is false")};
  }

 private:
  NodeStatus Tick() override {
    const Script& script = script_.Get(*this, "if", "Missing parameter [if] in Precondition");
    const Expected<NodeStatus> else_status = GetInput<NodeStatus>("else");
    if (!else_status) throw RuntimeError("Missing parameter [else] in Precondition");
    const bool tick_child = children_running_ || (children_running_ = script.EvaluateAsBool(script_environment()));
    if (!tick_child) return *else_status;
    const NodeStatus s = child()->ExecuteTick();
    if (IsCompleted(s)) {
      ResetChild();
      children_running_ = false;
    }
    return s;
  }
  PortScript script_;
  bool children_running_ = false;
};

//------------------------------------------------------------------------------------------
// Leaves

// The blackboard key named by the "entry" port ("{key}" or "key").
// SkipUnlessUpdated (SKIPPED) / WaitValueUpdate (RUNNING) when the entry was not written since
// the last check; otherwise ticks the child (until it completes).
class EntryUpdatedDecorator final : public DecoratorNode {
 public:
  EntryUpdatedDecorator(const std::string& name, const NodeConfig& config, NodeStatus if_not_updated)
      : DecoratorNode(name, config), key_(EntryKey(*this)), if_not_updated_(if_not_updated) {}
  static PortsList ProvidedPorts() { return {InputPort<Value>("entry", "Entry to check")}; }

 private:
  NodeStatus Tick() override {
    if (still_running_) {
      const NodeStatus s = child()->ExecuteTick();
      still_running_ = s == NodeStatus::kRunning;
      return s;
    }
    const Blackboard::Entry* entry = blackboard().GetEntry(key_);
    if (entry == nullptr) return if_not_updated_;
    const uint64_t previous = sequence_id_;
    sequence_id_ = entry->sequence_id;
    if (previous == sequence_id_) return if_not_updated_;
    const NodeStatus s = child()->ExecuteTick();
    still_running_ = s == NodeStatus::kRunning;
    return s;
  }
  void Halt() override {
    still_running_ = false;
    DecoratorNode::Halt();
  }
  std::string key_;
  NodeStatus if_not_updated_;
  uint64_t sequence_id_ = 0;
  bool still_running_ = false;
};

}  // namespace

void detail::RegisterDecoratorNodes(Factory& f) {
  using NT = NodeType;
  using detail::Builder;
  using detail::BuilderWith;
  using detail::Manifest;
  f.Register(Manifest(NT::kDecorator, "Inverter"), Builder<InverterNode>());
  f.Register(Manifest(NT::kDecorator, "ForceSuccess"), BuilderWith<ForceNode>(NodeStatus::kSuccess));
  f.Register(Manifest(NT::kDecorator, "ForceFailure"), BuilderWith<ForceNode>(NodeStatus::kFailure));
  f.Register(Manifest(NT::kDecorator, "Repeat", RepeatNode::ProvidedPorts()), Builder<RepeatNode>());
  f.Register(Manifest(NT::kDecorator, "RetryUntilSuccessful", RetryNode::ProvidedPorts()), Builder<RetryNode>());
  f.Register(Manifest(NT::kDecorator, "KeepRunningUntilFailure"), Builder<KeepRunningUntilFailureNode>());
  f.Register(Manifest(NT::kDecorator, "InfiniteLoop"), Builder<InfiniteLoopNode>());
  f.Register(Manifest(NT::kDecorator, "Timeout", TimeoutNode::ProvidedPorts()), Builder<TimeoutNode>());
  f.Register(Manifest(NT::kDecorator, "Delay", DelayNode::ProvidedPorts()), Builder<DelayNode>());
  f.Register(Manifest(NT::kDecorator, "RunOnce", RunOnceNode::ProvidedPorts()), Builder<RunOnceNode>());
  f.Register(Manifest(NT::kDecorator, "Precondition", PreconditionNode::ProvidedPorts()), Builder<PreconditionNode>());
  f.Register(Manifest(NT::kDecorator, "LoopInt", LoopNode<int>::ProvidedPorts()), Builder<LoopNode<int>>());
  f.Register(Manifest(NT::kDecorator, "LoopBool", LoopNode<bool>::ProvidedPorts()), Builder<LoopNode<bool>>());
  f.Register(Manifest(NT::kDecorator, "LoopDouble", LoopNode<double>::ProvidedPorts()), Builder<LoopNode<double>>());
  f.Register(Manifest(NT::kDecorator, "LoopString", LoopNode<std::string>::ProvidedPorts()),
             Builder<LoopNode<std::string>>());
  f.Register(Manifest(NT::kDecorator, "SkipUnlessUpdated", EntryUpdatedDecorator::ProvidedPorts()),
             BuilderWith<EntryUpdatedDecorator>(NodeStatus::kSkipped));
  f.Register(Manifest(NT::kDecorator, "WaitValueUpdate", EntryUpdatedDecorator::ProvidedPorts()),
             BuilderWith<EntryUpdatedDecorator>(NodeStatus::kRunning));
}

}  // namespace marionette::bt
