#pragma once
// Registry of node types: the builtin BehaviorTree.CPP 4.x nodes plus the actions and
// conditions an application registers, each with a manifest (category and typed ports) that the
// loader validates XML against and that `bt nodes` exports as a Groot2 TreeNodesModel.
//
//   class MoveTo : public StatefulActionNode {
//    public:
//     MoveTo(const std::string& name, const NodeConfig& config) : StatefulActionNode(name, config) {}
//     static PortsList ProvidedPorts() { return {InputPort<Eigen::Vector3d>("goal")}; }
//     ...
//   };
//   factory.RegisterNodeType<MoveTo>("MoveTo");
//   factory.RegisterSimpleCondition("IsClose", [](TreeNode& n) { ... }, {InputPort<double>("tol")});

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>

#include "marionette/core/bt/ports.h"
#include "marionette/core/bt/tree_node.h"

namespace marionette::bt {

struct NodeManifest {
  NodeType type = NodeType::kUndefined;
  std::string registration_id;
  PortsList ports;
  std::string description;
};

using NodeBuilder = std::function<std::unique_ptr<TreeNode>(const std::string& name, const NodeConfig& config)>;

namespace detail {
template <typename T, typename = void>
struct HasProvidedPorts : std::false_type {};
template <typename T>
struct HasProvidedPorts<T, std::void_t<decltype(T::ProvidedPorts())>> : std::true_type {};
}  // namespace detail

class Factory {
 public:
  // A factory with all builtin nodes registered.
  Factory();

  // Throws std::invalid_argument for an empty/reserved/duplicate ID.
  void Register(NodeManifest manifest, NodeBuilder builder);

  // T: constructible from (const std::string& name, const NodeConfig& config, extra...), with an
  // optional `static PortsList ProvidedPorts()`.
  template <typename T, typename... Extra>
  void RegisterNodeType(const std::string& id, Extra... extra) {
    NodeManifest manifest;
    manifest.registration_id = id;
    if constexpr (detail::HasProvidedPorts<T>::value) manifest.ports = T::ProvidedPorts();
    if constexpr (std::is_base_of_v<ControlNode, T>) {
      manifest.type = NodeType::kControl;
    } else if constexpr (std::is_base_of_v<DecoratorNode, T>) {
      manifest.type = NodeType::kDecorator;
    } else if constexpr (std::is_base_of_v<ConditionNode, T>) {
      manifest.type = NodeType::kCondition;
    } else {
      manifest.type = NodeType::kAction;
    }
    Register(std::move(manifest), [extra...](const std::string& name, const NodeConfig& config) {
      return std::unique_ptr<TreeNode>(new T(name, config, extra...));
    });
  }

  void RegisterSimpleAction(const std::string& id, SimpleTickFunction tick, PortsList ports = {});
  void RegisterSimpleCondition(const std::string& id, SimpleTickFunction tick, PortsList ports = {});

  // Makes `name` usable in scripts (and in enum-typed ports) as the integer `value`.
  void RegisterScriptingEnum(std::string_view name, int value);

  const std::map<std::string, NodeManifest>& manifests() const { return manifests_; }
  const NodeManifest* Manifest(std::string_view id) const;
  bool IsBuiltin(const std::string& id) const { return builtin_ids_.count(id) > 0; }
  std::shared_ptr<const EnumsTable> enums() const { return enums_; }

  // Builds one node (the tree builder calls this). Throws std::invalid_argument for an unknown ID.
  std::unique_ptr<TreeNode> Instantiate(const std::string& id, const std::string& name,
                                        const NodeConfig& config) const;

  // A port name must start with a letter and hold none of  <>&"'/\:*?|. or whitespace.
  static bool IsPortNameValid(const std::string& name);

 private:
  std::map<std::string, NodeManifest> manifests_;
  std::map<std::string, NodeBuilder> builders_;
  std::set<std::string> builtin_ids_;
  std::shared_ptr<EnumsTable> enums_;
};

// Registers the builtin nodes (called by Factory's constructor).
void RegisterBuiltinNodes(Factory& factory);

}  // namespace marionette::bt
