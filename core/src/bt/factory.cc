#include "marionette/core/bt/factory.h"

#include <stdexcept>

namespace marionette::bt {

Factory::Factory() : enums_(std::make_shared<EnumsTable>()) {
  RegisterBuiltinNodes(*this);
  for (const auto& [id, manifest] : manifests_) builtin_ids_.insert(id);
}

void Factory::Register(NodeManifest manifest, NodeBuilder builder) {
  const std::string id = manifest.registration_id;
  if (id.empty()) throw std::invalid_argument("Factory: a node type needs a non-empty ID");
  if (id == "Root" || id == "root" || id == "BehaviorTree" || id == "TreeNodesModel" || id == "include")
    throw std::invalid_argument("Factory: '" + id + "' is a reserved name and cannot be used as a node type");
  if (manifests_.count(id) != 0) throw std::invalid_argument("Factory: ID [" + id + "] already registered");
  for (const auto& [port_name, info] : manifest.ports) {
    (void)info;
    if (port_name != "_autoremap" && !IsPortNameValid(port_name))
      throw std::invalid_argument("Factory: node type '" + id + "' declares an invalid port name '" + port_name + "'");
  }
  manifests_.emplace(id, std::move(manifest));
  builders_.emplace(id, std::move(builder));
}

bool Factory::IsPortNameValid(const std::string& name) {
  if (name.empty() || std::isalpha(static_cast<unsigned char>(name.front())) == 0) return false;
  for (const char c : name) {
    if (std::string_view(" \t\n\r<>&\"'/\\:*?|.").find(c) != std::string_view::npos) return false;
  }
  return name != "name" && name != "ID";
}

void Factory::RegisterSimpleAction(const std::string& id, SimpleTickFunction tick, PortsList ports) {
  NodeManifest m;
  m.type = NodeType::kAction;
  m.registration_id = id;
  m.ports = std::move(ports);
  Register(std::move(m), [tick](const std::string& name, const NodeConfig& config) {
    return std::unique_ptr<TreeNode>(new SimpleActionNode(name, config, tick));
  });
}

void Factory::RegisterSimpleCondition(const std::string& id, SimpleTickFunction tick, PortsList ports) {
  NodeManifest m;
  m.type = NodeType::kCondition;
  m.registration_id = id;
  m.ports = std::move(ports);
  Register(std::move(m), [tick](const std::string& name, const NodeConfig& config) {
    return std::unique_ptr<TreeNode>(new SimpleConditionNode(name, config, tick));
  });
}

void Factory::RegisterScriptingEnum(std::string_view name, int value) { (*enums_)[std::string(name)] = value; }

const NodeManifest* Factory::Manifest(std::string_view id) const {
  const auto it = manifests_.find(std::string(id));
  return it == manifests_.end() ? nullptr : &it->second;
}

std::unique_ptr<TreeNode> Factory::Instantiate(const std::string& id, const std::string& name,
                                               const NodeConfig& config) const {
  const auto it = builders_.find(id);
  if (it == builders_.end()) throw std::invalid_argument("Factory: ID [" + id + "] not registered");
  std::unique_ptr<TreeNode> node = it->second(name, config);
  node->SetRegistrationId(id);
  return node;
}

}  // namespace marionette::bt
