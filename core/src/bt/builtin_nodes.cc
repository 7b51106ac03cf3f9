// The builtin nodes of BehaviorTree.CPP 4.x, reimplemented with the same tick/halt semantics
// (status returned for every child status, which children are halted or reset and when,
// counters kept or cleared on halt), plus the thesis's InfiniteLoop decorator. Timers read the
// tree's injected clock instead of a timer thread: a deadline is reached on the first tick at
// or after it.
// This file: SubTree and the registration of every family (controls.cc, decorators.cc,
// actions.cc).

#include "marionette/core/bt/builtin_nodes.h"

#include "builtin_node_support.h"
#include "marionette/core/bt/factory.h"

namespace marionette::bt {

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
  using detail::Builder;
  using detail::Manifest;
  detail::RegisterControlNodes(f);
  detail::RegisterDecoratorNodes(f);
  detail::RegisterActionNodes(f);
  f.Register(Manifest(NodeType::kSubTree, "SubTree", SubTreeNode::ProvidedPorts()), Builder<SubTreeNode>());
}

}  // namespace marionette::bt
