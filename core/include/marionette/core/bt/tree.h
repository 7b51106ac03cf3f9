#pragma once
// An instantiated behavior tree: owns its nodes, blackboards and context; ticked from its root.
//
// One tick = one TickOnce() call (BehaviorTree.CPP's Tree::tickOnce): the root is ticked, and
// ticked again at once while it is RUNNING and a node asked for it (SequenceWithMemory, Repeat,
// RetryUntilSuccessful, AsyncSequence/AsyncFallback do after each synchronously completed child);
// a completed root is reset to IDLE. Time only advances through the injected Clock.
// Not thread-safe, except that TickOnce/HaltTree hold mutex(), which a monitor may lock to read
// a consistent state from another thread.

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "marionette/core/bt/blackboard.h"
#include "marionette/core/bt/clock.h"
#include "marionette/core/bt/factory.h"
#include "marionette/core/bt/tree_node.h"

namespace marionette::bt {

class Tree {
 public:
  // One <BehaviorTree> instance: the main tree, or a SubTree call (instance_name is its path).
  struct Subtree {
    std::string instance_name;  // "" for the main tree, else e.g. "Talk::3" or "outer/inner"
    std::string tree_id;
    std::shared_ptr<Blackboard> blackboard;
    std::vector<TreeNode*> nodes;  // in creation (UID) order; nodes.front() is the subtree root
  };

  Tree();
  ~Tree();  // halts the tree
  Tree(Tree&&) noexcept;
  Tree& operator=(Tree&&) noexcept;

  // Throws NodeExecutionError (or RuntimeError for an empty tree). At most 1e6 immediate
  // re-ticks per call (the reference has no bound: an endless Repeat of a synchronous child
  // would never return); then RUNNING is returned.
  NodeStatus TickOnce();
  // Without the immediate re-ticks requested by nodes.
  NodeStatus TickExactlyOnce();
  // Halts every node (running _onHalted scripts, as the reference) and resets the root.
  void HaltTree();

  TreeNode* root() const { return nodes_.empty() ? nullptr : nodes_.front().get(); }
  const std::shared_ptr<Blackboard>& root_blackboard() const { return subtrees_.front()->blackboard; }
  const std::vector<std::unique_ptr<Subtree>>& subtrees() const { return subtrees_; }
  const std::vector<std::unique_ptr<TreeNode>>& nodes() const { return nodes_; }
  const std::map<std::string, NodeManifest>& manifests() const { return manifests_; }
  const Clock& clock() const { return *context_->clock; }
  const TreeContext& context() const { return *context_; }

  int AddStatusObserver(StatusChangeCallback callback);
  void RemoveStatusObserver(int id);

  std::mutex& mutex() const { return *mutex_; }

 private:
  friend class TreeBuilder;
  NodeStatus Tick(bool honour_wake_up);

  std::unique_ptr<TreeContext> context_;
  std::unique_ptr<ManualClock> own_clock_;  // when none was injected
  std::vector<std::unique_ptr<TreeNode>> nodes_;
  std::vector<std::unique_ptr<Subtree>> subtrees_;
  std::map<std::string, NodeManifest> manifests_;
  std::unique_ptr<std::mutex> mutex_;
  int next_observer_id_ = 1;
  bool complete_ = false;  // set once the builder finished
};

}  // namespace marionette::bt
