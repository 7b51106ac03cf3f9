#pragma once
// Behavior-tree vocabulary shared by every node: the status a tick returns, the kind of node,
// the direction of a port. Values and names match BehaviorTree.CPP 4.x (the Groot2 protocol
// and the .btlog file carry the numeric values).

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace marionette::bt {

// Result of one tick. IDLE: not started (or reset); SKIPPED: a precondition skipped the node,
// the parent treats it as neutral and the node itself stays IDLE.
enum class NodeStatus : uint8_t { kIdle = 0, kRunning = 1, kSuccess = 2, kFailure = 3, kSkipped = 4 };

enum class NodeType : uint8_t { kUndefined = 0, kAction, kCondition, kControl, kDecorator, kSubTree };

enum class PortDirection : uint8_t { kInput = 0, kOutput, kInOut };

inline bool IsCompleted(NodeStatus s) { return s == NodeStatus::kSuccess || s == NodeStatus::kFailure; }
// RUNNING, SUCCESS or FAILURE: the node was ticked and not skipped.
inline bool IsActive(NodeStatus s) { return s != NodeStatus::kIdle && s != NodeStatus::kSkipped; }

// "SUCCESS", "FAILURE", "RUNNING", "IDLE", "SKIPPED".
const char* ToString(NodeStatus status);
// "Action", "Condition", "Control", "Decorator", "SubTree" ("Undefined" otherwise).
const char* ToString(NodeType type);
// "Input", "Output", "InOut".
const char* ToString(PortDirection direction);

// Tick-time failure: a script error, an ill-typed blackboard entry, a missing input port read by
// a node. BehaviorTree.CPP throws in these cases too; `Tree::TickOnce` lets it propagate.
class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace marionette::bt
