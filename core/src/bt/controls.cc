// Builtin control nodes (BehaviorTree.CPP 4.x semantics): Sequence, Fallback, Reactive*,
// Parallel, ParallelAll, IfThenElse, WhileDoElse, Switch2..6, TryCatch.

#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <set>
#include <string>

#include "builtin_node_support.h"

namespace marionette::bt {
namespace {

using detail::ThrowIdleChild;
using detail::ThrowMissing;
using std::chrono::milliseconds;
using std::chrono::nanoseconds;

//------------------------------------------------------------------------------------------
// Controls

// Sequence / AsyncSequence (stop_on = FAILURE) and Fallback / AsyncFallback (stop_on =
// SUCCESS): tick children in order, remembering the running one; a child returning stop_on
// ends the node with it, the others move on to the next child.
struct OrderedKind {
  bool sequence = true;
  bool async = false;
};

class OrderedNode final : public ControlNode {
 public:
  OrderedNode(const std::string& name, const NodeConfig& config, OrderedKind kind)
      : ControlNode(name, config), kind_(kind) {}

 private:
  NodeStatus Tick() override {
    const NodeStatus stop_on = kind_.sequence ? NodeStatus::kFailure : NodeStatus::kSuccess;
    const NodeStatus go_on = kind_.sequence ? NodeStatus::kSuccess : NodeStatus::kFailure;
    const std::size_t n = children_.size();
    if (!IsActive(status())) skipped_ = 0;
    SetStatus(NodeStatus::kRunning);
    while (current_ < n) {
      TreeNode* child = children_[current_];
      const NodeStatus previous = child->status();
      const NodeStatus result = child->ExecuteTick();
      if (result == NodeStatus::kRunning) return NodeStatus::kRunning;
      if (result == NodeStatus::kIdle) ThrowIdleChild(*this);
      if (result == stop_on) {
        ResetChildren();
        current_ = 0;
        return stop_on;
      }
      ++current_;
      if (result == NodeStatus::kSkipped) {
        ++skipped_;
      } else if (kind_.async && RequiresWakeUp() && previous == NodeStatus::kIdle && current_ < n) {
        EmitWakeUpSignal();
        return NodeStatus::kRunning;
      }
    }
    const bool all_skipped = skipped_ == n;
    if (current_ == n) {
      ResetChildren();
      current_ = 0;
      skipped_ = 0;
    }
    return all_skipped ? NodeStatus::kSkipped : go_on;
  }
  void Halt() override {
    current_ = 0;
    skipped_ = 0;
    ControlNode::Halt();
  }
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
  OrderedKind kind_;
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

}  // namespace

void detail::RegisterControlNodes(Factory& f) {
  using NT = NodeType;
  using detail::Builder;
  using detail::BuilderWith;
  using detail::Manifest;
  f.Register(Manifest(NT::kControl, "Sequence"), BuilderWith<OrderedNode>(OrderedKind{true, false}));
  f.Register(Manifest(NT::kControl, "AsyncSequence"), BuilderWith<OrderedNode>(OrderedKind{true, true}));
  f.Register(Manifest(NT::kControl, "SequenceWithMemory"), Builder<SequenceWithMemoryNode>());
  f.Register(Manifest(NT::kControl, "ReactiveSequence"), BuilderWith<ReactiveNode>(true));
  f.Register(Manifest(NT::kControl, "Fallback"), BuilderWith<OrderedNode>(OrderedKind{false, false}));
  f.Register(Manifest(NT::kControl, "AsyncFallback"), BuilderWith<OrderedNode>(OrderedKind{false, true}));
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
}

}  // namespace marionette::bt
