// The builtin nodes of BehaviorTree.CPP 4.x, reimplemented with the same tick/halt semantics
// (status returned for every child status, which children are halted or reset and when,
// counters kept or cleared on halt), plus the thesis's InfiniteLoop decorator. Timers read the
// tree's injected clock instead of a timer thread: a deadline is reached on the first tick at
// or after it.

#include "marionette/core/bt/builtin_nodes.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <deque>
#include <set>

#include "marionette/core/bt/factory.h"

namespace marionette::bt {
namespace {

using std::chrono::milliseconds;
using std::chrono::nanoseconds;

[[noreturn]] void ThrowMissing(const char* port, const char* node) {
  throw RuntimeError(std::string("Missing parameter [") + port + "] in " + node);
}

[[noreturn]] void ThrowIdleChild(const TreeNode& node) {
  throw RuntimeError("[" + node.name() + "]: A children should not return IDLE");
}

//------------------------------------------------------------------------------------------
// Controls

// Sequence / AsyncSequence: ticks children in order, remembering the running one.
class SequenceNode final : public ControlNode {
 public:
  SequenceNode(const std::string& name, const NodeConfig& config, bool async)
      : ControlNode(name, config), async_(async) {}

 private:
  NodeStatus Tick() override {
    const std::size_t n = children_.size();
    if (!IsActive(status())) skipped_ = 0;
    SetStatus(NodeStatus::kRunning);
    while (current_ < n) {
      TreeNode* child = children_[current_];
      const NodeStatus previous = child->status();
      switch (child->ExecuteTick()) {
        case NodeStatus::kRunning: return NodeStatus::kRunning;
        case NodeStatus::kFailure:
          ResetChildren();
          current_ = 0;
          return NodeStatus::kFailure;
        case NodeStatus::kSuccess:
          ++current_;
          if (async_ && RequiresWakeUp() && previous == NodeStatus::kIdle && current_ < n) {
            EmitWakeUpSignal();
            return NodeStatus::kRunning;
          }
          break;
        case NodeStatus::kSkipped:
          ++current_;
          ++skipped_;
          break;
        case NodeStatus::kIdle: ThrowIdleChild(*this);
      }
    }
    const bool all_skipped = skipped_ == n;
    if (current_ == n) {
      ResetChildren();
      current_ = 0;
      skipped_ = 0;
    }
    return all_skipped ? NodeStatus::kSkipped : NodeStatus::kSuccess;
  }
  void Halt() override {
    current_ = 0;
    skipped_ = 0;
    ControlNode::Halt();
  }
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
  bool async_;
};

// Like Sequence, but a failure does not restart from the first child.
class SequenceWithMemoryNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 private:
  NodeStatus Tick() override {
    const std::size_t n = children_.size();
    if (!IsActive(status())) skipped_ = 0;
    SetStatus(NodeStatus::kRunning);
    while (current_ < n) {
      TreeNode* child = children_[current_];
      const NodeStatus previous = child->status();
      switch (child->ExecuteTick()) {
        case NodeStatus::kRunning: return NodeStatus::kRunning;
        case NodeStatus::kFailure:
          HaltChildren(current_);
          return NodeStatus::kFailure;
        case NodeStatus::kSuccess:
          ++current_;
          if (RequiresWakeUp() && previous == NodeStatus::kIdle && current_ < n) {
            EmitWakeUpSignal();
            return NodeStatus::kRunning;
          }
          break;
        case NodeStatus::kSkipped:
          ++current_;
          ++skipped_;
          break;
        case NodeStatus::kIdle: ThrowIdleChild(*this);
      }
    }
    const bool all_skipped = skipped_ == n;
    if (current_ == n) {
      ResetChildren();
      current_ = 0;
      skipped_ = 0;
    }
    return all_skipped ? NodeStatus::kSkipped : NodeStatus::kSuccess;
  }
  // The reference keeps the index on halt.
  void Halt() override { ControlNode::Halt(); }
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
};

// Fallback / AsyncFallback.
class FallbackNode final : public ControlNode {
 public:
  FallbackNode(const std::string& name, const NodeConfig& config, bool async)
      : ControlNode(name, config), async_(async) {}

 private:
  NodeStatus Tick() override {
    const std::size_t n = children_.size();
    if (!IsActive(status())) skipped_ = 0;
    SetStatus(NodeStatus::kRunning);
    while (current_ < n) {
      TreeNode* child = children_[current_];
      const NodeStatus previous = child->status();
      switch (child->ExecuteTick()) {
        case NodeStatus::kRunning: return NodeStatus::kRunning;
        case NodeStatus::kSuccess:
          ResetChildren();
          current_ = 0;
          return NodeStatus::kSuccess;
        case NodeStatus::kFailure:
          ++current_;
          if (async_ && RequiresWakeUp() && previous == NodeStatus::kIdle && current_ < n) {
            EmitWakeUpSignal();
            return NodeStatus::kRunning;
          }
          break;
        case NodeStatus::kSkipped:
          ++current_;
          ++skipped_;
          break;
        case NodeStatus::kIdle: ThrowIdleChild(*this);
      }
    }
    const bool all_skipped = skipped_ == n;
    if (current_ == n) {
      ResetChildren();
      current_ = 0;
      skipped_ = 0;
    }
    return all_skipped ? NodeStatus::kSkipped : NodeStatus::kFailure;
  }
  void Halt() override {
    current_ = 0;
    skipped_ = 0;
    ControlNode::Halt();
  }
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
  bool async_;
};

// ReactiveSequence (stop_on = FAILURE) and ReactiveFallback (stop_on = SUCCESS): every tick
// starts from the first child; when a child is RUNNING all the others are halted.
class ReactiveNode final : public ControlNode {
 public:
  ReactiveNode(const std::string& name, const NodeConfig& config, bool is_sequence)
      : ControlNode(name, config), is_sequence_(is_sequence) {}

 private:
  NodeStatus Tick() override {
    bool all_skipped = true;
    SetStatus(NodeStatus::kRunning);
    const NodeStatus stop_on = is_sequence_ ? NodeStatus::kFailure : NodeStatus::kSuccess;
    const std::size_t n = children_.size();
    for (std::size_t i = 0; i < n; ++i) {
      const NodeStatus s = children_[i]->ExecuteTick();
      all_skipped = all_skipped && s == NodeStatus::kSkipped;
      if (s == NodeStatus::kRunning) {
        for (std::size_t j = 0; j < n; ++j)
          if (j != i) HaltChild(j);
        return NodeStatus::kRunning;
      }
      if (s == stop_on) {
        ResetChildren();
        return stop_on;
      }
      if (s == NodeStatus::kSkipped) HaltChild(i);
      if (s == NodeStatus::kIdle) ThrowIdleChild(*this);
    }
    ResetChildren();
    if (all_skipped) return NodeStatus::kSkipped;
    return is_sequence_ ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }
  bool is_sequence_;
};

// Parallel: ticks all children not yet completed; SUCCESS after success_count successes
// (negative: children + 1 + count), FAILURE after failure_count failures or when success is
// no longer reachable.
class ParallelNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList ProvidedPorts() {
    return {InputPort<int>("success_count", -1, "number of children that need to succeed to trigger a SUCCESS"),
            InputPort<int>("failure_count", 1, "number of children that need to fail to trigger a FAILURE")};
  }

 private:
  std::size_t Threshold(int t) const {
    return t < 0 ? static_cast<std::size_t>(std::max(static_cast<int>(children_.size()) + t + 1, 0))
                 : static_cast<std::size_t>(t);
  }
  NodeStatus Tick() override {
    const Expected<int> success = GetInput<int>("success_count");
    if (!success) ThrowMissing("success_count", "ParallelNode");
    const Expected<int> failure = GetInput<int>("failure_count");
    if (!failure) ThrowMissing("failure_count", "ParallelNode");
    success_threshold_ = *success;
    failure_threshold_ = *failure;
    const std::size_t n = children_.size();
    const std::size_t required_success = Threshold(success_threshold_);
    const std::size_t required_failure = Threshold(failure_threshold_);
    if (n < required_success) throw RuntimeError("Number of children is less than threshold. Can never succeed.");
    if (n < required_failure) throw RuntimeError("Number of children is less than threshold. Can never fail.");
    SetStatus(NodeStatus::kRunning);
    std::size_t skipped = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (completed_.count(i) == 0) {
        switch (children_[i]->ExecuteTick()) {
          case NodeStatus::kSkipped: ++skipped; break;
          case NodeStatus::kSuccess:
            completed_.insert(i);
            ++success_count_;
            break;
          case NodeStatus::kFailure:
            completed_.insert(i);
            ++failure_count_;
            break;
          case NodeStatus::kRunning: break;
          case NodeStatus::kIdle: ThrowIdleChild(*this);
        }
      }
      if (success_count_ >= required_success ||
          (success_threshold_ < 0 && success_count_ + skipped >= required_success)) {
        Clear();
        ResetChildren();
        return NodeStatus::kSuccess;
      }
      if (n - failure_count_ < required_success || failure_count_ == required_failure) {
        Clear();
        ResetChildren();
        return NodeStatus::kFailure;
      }
    }
    return skipped == n ? NodeStatus::kSkipped : NodeStatus::kRunning;
  }
  void Clear() {
    completed_.clear();
    success_count_ = 0;
    failure_count_ = 0;
  }
  void Halt() override {
    Clear();
    ControlNode::Halt();
  }
  int success_threshold_ = -1;
  int failure_threshold_ = 1;
  std::set<std::size_t> completed_;
  std::size_t success_count_ = 0;
  std::size_t failure_count_ = 0;
};

// ParallelAll: ticks all children to completion; FAILURE when at least max_failures failed.
class ParallelAllNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList ProvidedPorts() {
    return {InputPort<int>("max_failures", 1,
                           "If the number of children returning FAILURE exceeds this value, ParallelAll returns "
                           "FAILURE")};
  }

 private:
  NodeStatus Tick() override {
    const Expected<int> max_failures = GetInput<int>("max_failures");
    if (!max_failures) ThrowMissing("max_failures", "ParallelNode");
    const std::size_t n = children_.size();
    const std::size_t threshold =
        *max_failures < 0 ? static_cast<std::size_t>(std::max(static_cast<int>(n) + *max_failures + 1, 0))
                          : static_cast<std::size_t>(*max_failures);
    if (n < threshold) throw RuntimeError("Number of children is less than threshold. Can never fail.");
    SetStatus(NodeStatus::kRunning);
    std::size_t skipped = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (completed_.count(i) != 0) continue;
      switch (children_[i]->ExecuteTick()) {
        case NodeStatus::kSuccess: completed_.insert(i); break;
        case NodeStatus::kFailure:
          completed_.insert(i);
          ++failure_count_;
          break;
        case NodeStatus::kRunning: break;
        case NodeStatus::kSkipped: ++skipped; break;
        case NodeStatus::kIdle: ThrowIdleChild(*this);
      }
    }
    if (skipped == n) return NodeStatus::kSkipped;
    if (skipped + completed_.size() >= n) {
      HaltChildren();
      completed_.clear();
      const NodeStatus result = failure_count_ >= threshold ? NodeStatus::kFailure : NodeStatus::kSuccess;
      failure_count_ = 0;
      return result;
    }
    return NodeStatus::kRunning;
  }
  void Halt() override {
    completed_.clear();
    failure_count_ = 0;
    ControlNode::Halt();
  }
  std::set<std::size_t> completed_;
  std::size_t failure_count_ = 0;
};

// IfThenElse: the first child is the condition (evaluated once per activation), the second
// runs on SUCCESS, the optional third on FAILURE.
class IfThenElseNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 private:
  NodeStatus Tick() override {
    const std::size_t n = children_.size();
    if (n != 2 && n != 3) throw RuntimeError("IfThenElseNode must have either 2 or 3 children");
    SetStatus(NodeStatus::kRunning);
    if (branch_ == 0) {
      const NodeStatus condition = children_[0]->ExecuteTick();
      if (condition == NodeStatus::kRunning) return condition;
      if (condition == NodeStatus::kSuccess) {
        branch_ = 1;
      } else if (condition == NodeStatus::kFailure) {
        if (n == 3) {
          branch_ = 2;
        } else {
          return condition;
        }
      }
    }
    if (branch_ > 0) {
      const NodeStatus s = children_[branch_]->ExecuteTick();
      if (s == NodeStatus::kRunning) return NodeStatus::kRunning;
      ResetChildren();
      branch_ = 0;
      return s;
    }
    throw RuntimeError("Something unexpected happened in IfThenElseNode");
  }
  void Halt() override {
    branch_ = 0;
    ControlNode::Halt();
  }
  std::size_t branch_ = 0;
};

// WhileDoElse: the condition is re-evaluated on every tick; switching branch halts the other.
class WhileDoElseNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;

 private:
  NodeStatus Tick() override {
    const std::size_t n = children_.size();
    if (n != 2 && n != 3) throw RuntimeError("WhileDoElseNode must have either 2 or 3 children");
    SetStatus(NodeStatus::kRunning);
    const NodeStatus condition = children_[0]->ExecuteTick();
    if (condition == NodeStatus::kRunning) return condition;
    NodeStatus s = NodeStatus::kIdle;
    if (condition == NodeStatus::kSuccess) {
      if (n == 3) HaltChild(2);
      s = children_[1]->ExecuteTick();
    } else if (condition == NodeStatus::kFailure) {
      if (n == 3) {
        HaltChild(1);
        s = children_[2]->ExecuteTick();
      } else {
        s = NodeStatus::kFailure;
      }
    }
    if (s == NodeStatus::kRunning) return NodeStatus::kRunning;
    ResetChildren();
    return s;
  }
};

// Compares "variable" with "case_1".."case_N" as text, then integers, then reals.
bool CasesMatch(const std::string& a, const std::string& b, const EnumsTable* enums) {
  if (a == b) return true;
  auto to_int = [enums](const std::string& s, int& out) {
    if (enums != nullptr) {
      if (const auto it = enums->find(s); it != enums->end()) {
        out = it->second;
        return true;
      }
    }
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && ptr == s.data() + s.size();
  };
  int ia = 0, ib = 0;
  if (to_int(a, ia) && to_int(b, ib) && ia == ib) return true;
  auto to_real = [enums](const std::string& s, double& out) {
    if (enums != nullptr) {
      if (const auto it = enums->find(s); it != enums->end()) {
        out = it->second;
        return true;
      }
    }
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return ec == std::errc() && ptr == s.data() + s.size();
  };
  double ra = 0, rb = 0;
  return to_real(a, ra) && to_real(b, rb) &&
         std::abs(ra - rb) <= static_cast<double>(std::numeric_limits<float>::epsilon());
}

template <int kCases>
class SwitchNode final : public ControlNode {
 public:
  SwitchNode(const std::string& name, const NodeConfig& config) : ControlNode(name, config) {
    for (int i = 1; i <= kCases; ++i) case_keys_.push_back("case_" + std::to_string(i));
  }
  static PortsList ProvidedPorts() {
    PortsList ports;
    ports.insert(InputPort<std::string>("variable"));
    for (int i = 1; i <= kCases; ++i) ports.insert(InputPort<std::string>("case_" + std::to_string(i)));
    return ports;
  }

 private:
  NodeStatus Tick() override {
    if (children_.size() != static_cast<std::size_t>(kCases) + 1)
      throw RuntimeError("Wrong number of children in SwitchNode; must be (num_cases + default)");
    int match = kCases;
    if (const Expected<std::string> variable = GetInput<std::string>("variable")) {
      for (int i = 0; i < kCases; ++i) {
        const Expected<std::string> value = GetInput<std::string>(case_keys_[i]);
        if (value && CasesMatch(*variable, *value, script_environment().enums)) {
          match = i;
          break;
        }
      }
    }
    if (running_ != -1 && running_ != match) HaltChild(static_cast<std::size_t>(running_));
    const NodeStatus s = children_[static_cast<std::size_t>(match)]->ExecuteTick();
    if (s == NodeStatus::kSkipped) {
      running_ = -1;
      return NodeStatus::kSkipped;
    }
    if (s == NodeStatus::kRunning) {
      running_ = match;
    } else {
      ResetChildren();
      running_ = -1;
    }
    return s;
  }
  void Halt() override {
    running_ = -1;
    ControlNode::Halt();
  }
  int running_ = -1;
  std::vector<std::string> case_keys_;
};

// TryCatch: the children but the last run as a Sequence (the try block); when one fails they
// are reset and the last child (the catch block) runs, after which TryCatch fails.
class TryCatchNode final : public ControlNode {
 public:
  using ControlNode::ControlNode;
  static PortsList ProvidedPorts() {
    return {InputPort<bool>("catch_on_halt", false,
                            "If true, execute the catch child when the node is halted during the try-block")};
  }

 private:
  NodeStatus Tick() override {
    const std::size_t n = children_.size();
    if (n < 2) throw RuntimeError("[" + name() + "]: TryCatch requires at least 2 children");
    if (!IsActive(status())) {
      skipped_ = 0;
      in_catch_ = false;
    }
    SetStatus(NodeStatus::kRunning);
    const std::size_t try_count = n - 1;
    while (true) {
      if (in_catch_) {
        const NodeStatus s = children_.back()->ExecuteTick();
        if (s == NodeStatus::kRunning) return NodeStatus::kRunning;
        ResetChildren();
        current_ = 0;
        in_catch_ = false;
        return NodeStatus::kFailure;
      }
      bool failed = false;
      while (current_ < try_count && !failed) {
        switch (children_[current_]->ExecuteTick()) {
          case NodeStatus::kRunning: return NodeStatus::kRunning;
          case NodeStatus::kFailure:
            ResetChildren();
            current_ = 0;
            in_catch_ = true;
            failed = true;
            break;
          case NodeStatus::kSuccess: ++current_; break;
          case NodeStatus::kSkipped:
            ++current_;
            ++skipped_;
            break;
          case NodeStatus::kIdle: ThrowIdleChild(*this);
        }
      }
      if (failed) continue;  // tick the catch child now
      const bool all_skipped = skipped_ == try_count;
      ResetChildren();
      current_ = 0;
      skipped_ = 0;
      return all_skipped ? NodeStatus::kSkipped : NodeStatus::kSuccess;
    }
  }
  void Halt() override {
    bool catch_on_halt = false;
    if (const Expected<bool> r = GetInput<bool>("catch_on_halt")) catch_on_halt = *r;
    if (catch_on_halt && !in_catch_ && IsActive(status()) && children_.size() >= 2) {
      for (std::size_t i = 0; i + 1 < children_.size(); ++i) HaltChild(i);
      if (children_.back()->ExecuteTick() == NodeStatus::kRunning) HaltChild(children_.size() - 1);
    }
    current_ = 0;
    skipped_ = 0;
    in_catch_ = false;
    ControlNode::Halt();
  }
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
  bool in_catch_ = false;
};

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

// Holds a script from a port: parsed once for a literal, re-parsed when a blackboard text changes.
class PortScript {
 public:
  const Script& Get(const TreeNode& node, const char* port, const char* missing_message) {
    const PortBinding* binding = node.FindPort(port);
    if (binding == nullptr || !binding->input) throw RuntimeError(missing_message);
    if (!binding->is_pointer) {
      if (!script_) script_ = Parse(port, binding->raw);
      return *script_;
    }
    const Expected<std::string> code = node.GetInput<std::string>(port);
    if (!code) throw RuntimeError(missing_message);
    if (!script_ || script_->code() != *code) script_ = Parse(port, *code);
    return *script_;
  }

 private:
  static Script Parse(const char* port, const std::string& code) {
    try {
      return Script::Parse(code);
    } catch (const ScriptSyntaxError& e) {
      throw ScriptSyntaxError(std::string(port) + "=\"" + code + "\": " + e.what(), e.position());
    }
  }
  std::optional<Script> script_;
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
std::string EntryKey(const TreeNode& node) {
  const PortBinding* b = node.FindPort("entry");
  if (b == nullptr || b->raw.empty()) throw RuntimeError("Missing port 'entry' in " + node.name());
  return b->is_pointer ? b->key : b->raw;
}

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

template <typename T>
NodeBuilder Builder() {
  return [](const std::string& name, const NodeConfig& config) { return std::unique_ptr<TreeNode>(new T(name, config)); };
}

template <typename T, typename Arg>
NodeBuilder BuilderWith(Arg arg) {
  return [arg](const std::string& name, const NodeConfig& config) {
    return std::unique_ptr<TreeNode>(new T(name, config, arg));
  };
}

NodeManifest Manifest(NodeType type, const std::string& id, PortsList ports = {}) {
  NodeManifest m;
  m.type = type;
  m.registration_id = id;
  m.ports = std::move(ports);
  return m;
}

}  // namespace

PortsList SubTreeNode::ProvidedPorts() {
  return {InputPort<bool>("_autoremap", false, "If true, all the ports with the same name will be remapped")};
}

NodeStatus SubTreeNode::Tick() {
  if (status() == NodeStatus::kIdle) SetStatus(NodeStatus::kRunning);
  const NodeStatus s = child()->ExecuteTick();
  if (IsCompleted(s)) ResetChild();
  return s;
}

void RegisterBuiltinNodes(Factory& f) {
  using NT = NodeType;
  f.Register(Manifest(NT::kControl, "Sequence"), BuilderWith<SequenceNode>(false));
  f.Register(Manifest(NT::kControl, "AsyncSequence"), BuilderWith<SequenceNode>(true));
  f.Register(Manifest(NT::kControl, "SequenceWithMemory"), Builder<SequenceWithMemoryNode>());
  f.Register(Manifest(NT::kControl, "ReactiveSequence"), BuilderWith<ReactiveNode>(true));
  f.Register(Manifest(NT::kControl, "Fallback"), BuilderWith<FallbackNode>(false));
  f.Register(Manifest(NT::kControl, "AsyncFallback"), BuilderWith<FallbackNode>(true));
  f.Register(Manifest(NT::kControl, "ReactiveFallback"), BuilderWith<ReactiveNode>(false));
  f.Register(Manifest(NT::kControl, "Parallel", ParallelNode::ProvidedPorts()), Builder<ParallelNode>());
  f.Register(Manifest(NT::kControl, "ParallelAll", ParallelAllNode::ProvidedPorts()), Builder<ParallelAllNode>());
  f.Register(Manifest(NT::kControl, "IfThenElse"), Builder<IfThenElseNode>());
  f.Register(Manifest(NT::kControl, "WhileDoElse"), Builder<WhileDoElseNode>());
  f.Register(Manifest(NT::kControl, "Switch2", SwitchNode<2>::ProvidedPorts()), Builder<SwitchNode<2>>());
  f.Register(Manifest(NT::kControl, "Switch3", SwitchNode<3>::ProvidedPorts()), Builder<SwitchNode<3>>());
  f.Register(Manifest(NT::kControl, "Switch4", SwitchNode<4>::ProvidedPorts()), Builder<SwitchNode<4>>());
  f.Register(Manifest(NT::kControl, "Switch5", SwitchNode<5>::ProvidedPorts()), Builder<SwitchNode<5>>());
  f.Register(Manifest(NT::kControl, "Switch6", SwitchNode<6>::ProvidedPorts()), Builder<SwitchNode<6>>());

  f.Register(Manifest(NT::kControl, "TryCatch", TryCatchNode::ProvidedPorts()), Builder<TryCatchNode>());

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
  f.Register(Manifest(NT::kSubTree, "SubTree", SubTreeNode::ProvidedPorts()), Builder<SubTreeNode>());
  f.Register(Manifest(NT::kDecorator, "LoopInt", LoopNode<int>::ProvidedPorts()), Builder<LoopNode<int>>());
  f.Register(Manifest(NT::kDecorator, "LoopBool", LoopNode<bool>::ProvidedPorts()), Builder<LoopNode<bool>>());
  f.Register(Manifest(NT::kDecorator, "LoopDouble", LoopNode<double>::ProvidedPorts()), Builder<LoopNode<double>>());
  f.Register(Manifest(NT::kDecorator, "LoopString", LoopNode<std::string>::ProvidedPorts()),
             Builder<LoopNode<std::string>>());
  f.Register(Manifest(NT::kDecorator, "SkipUnlessUpdated", EntryUpdatedDecorator::ProvidedPorts()),
             BuilderWith<EntryUpdatedDecorator>(NodeStatus::kSkipped));
  f.Register(Manifest(NT::kDecorator, "WaitValueUpdate", EntryUpdatedDecorator::ProvidedPorts()),
             BuilderWith<EntryUpdatedDecorator>(NodeStatus::kRunning));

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
