#pragma once
// The SubTree node (the other builtin nodes are reached through the Factory only).

#include <string>

#include "marionette/core/bt/tree_node.h"

namespace marionette::bt {

// Calls another <BehaviorTree> with its own blackboard (see Blackboard for the remapping rules);
// its child is the root of that tree.
class SubTreeNode final : public DecoratorNode {
 public:
  SubTreeNode(const std::string& name, const NodeConfig& config) : DecoratorNode(name, config) {}
  static PortsList ProvidedPorts();
  NodeType type() const override { return NodeType::kSubTree; }
  const std::string& subtree_id() const { return subtree_id_; }
  void set_subtree_id(std::string id) { subtree_id_ = std::move(id); }

 private:
  NodeStatus Tick() override;
  std::string subtree_id_;
};

}  // namespace marionette::bt
