#pragma once
// What the builtin node families (controls.cc, decorators.cc, actions.cc) share: the errors
// BehaviorTree.CPP raises for them, the script-from-a-port helper, each family's registration.
// Private to core/src/bt.

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "marionette/core/bt/factory.h"
#include "marionette/core/bt/script.h"
#include "marionette/core/bt/tree_node.h"

namespace marionette::bt::detail {

[[noreturn]] inline void ThrowMissing(const char* port, const char* node) {
  throw RuntimeError(std::string("Missing parameter [") + port + "] in " + node);
}

[[noreturn]] inline void ThrowIdleChild(const TreeNode& node) {
  throw RuntimeError("[" + node.name() + "]: A children should not return IDLE");
}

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

// The blackboard entry named by a node's 'entry' port (SkipUnlessUpdated, WasEntryUpdated).
inline std::string EntryKey(const TreeNode& node) {
  const PortBinding* b = node.FindPort("entry");
  if (b == nullptr || b->raw.empty()) throw RuntimeError("Missing port 'entry' in " + node.name());
  return b->is_pointer ? b->key : b->raw;
}

// A node's builder and manifest for the registrations.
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

inline NodeManifest Manifest(NodeType type, const std::string& id, PortsList ports = {}) {
  NodeManifest m;
  m.type = type;
  m.registration_id = id;
  m.ports = std::move(ports);
  return m;
}

void RegisterControlNodes(Factory& f);
void RegisterDecoratorNodes(Factory& f);
void RegisterActionNodes(Factory& f);

}  // namespace marionette::bt::detail
