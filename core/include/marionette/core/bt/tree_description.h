#pragma once
// A parsed tree document, independent of XML: what the bt_xml adapter reads from
// BehaviorTree.CPP v4 files (<BehaviorTree ID> elements, SubTree models from <TreeNodesModel>),
// and what BuildTree() instantiates with a Factory, checking node IDs, children counts, ports,
// port types, scripts and SubTree references. Errors throw std::invalid_argument as
// "FILE:LINE: node 'NAME' (ID): problem".

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "marionette/core/bt/clock.h"
#include "marionette/core/bt/factory.h"
#include "marionette/core/bt/tree.h"

namespace marionette::bt {

// One element: <Sequence name="x">, <Action ID="MoveTo" goal="{g}"/>, <SubTree ID="T" .../>.
struct NodeDescription {
  std::string tag;
  std::vector<std::pair<std::string, std::string>> attributes;  // in document order
  std::vector<NodeDescription> children;
  SourceLocation location;

  const std::string* Attribute(std::string_view name) const;
};

struct TreeDescription {
  std::string id;
  std::vector<NodeDescription> children;  // exactly one is valid
  SourceLocation location;
};

// The ports a <SubTree ID> declares in <TreeNodesModel> (mandatory unless they have a default).
struct SubTreeModel {
  struct Port {
    std::string name;
    PortDirection direction = PortDirection::kInput;
    std::optional<std::string> default_value;
    std::string description;
  };
  std::vector<Port> ports;
};

struct TreeDocument {
  std::vector<TreeDescription> trees;  // a later tree with the same ID replaces an earlier one
  std::map<std::string, SubTreeModel> subtree_models;
  std::string main_tree_id;  // "" when the document does not say
  std::string file;          // for messages
};

struct TreeOptions {
  std::string main_tree_id;                     // overrides the document's
  const Clock* clock = nullptr;                 // null: a ManualClock owned by the tree, at 0
  std::shared_ptr<Blackboard> root_blackboard;  // null: a new one
};

// Structure checks of every tree in the document (the reference's VerifyXML): known node IDs,
// one child per BehaviorTree and decorator, children for controls, none for leaves and SubTrees.
void ValidateDocument(const TreeDocument& document, const Factory& factory);

// Validates and instantiates the main tree. Throws std::invalid_argument.
Tree BuildTree(const TreeDocument& document, const Factory& factory, TreeOptions options = {});

// The ID of the tree BuildTree would run (option, document's main_tree_id, or the only tree).
std::string ResolveMainTreeId(const TreeDocument& document, const std::string& override_id = "");

// Helpers shared with the XML adapter.
bool IsBlackboardPointer(std::string_view text, std::string_view* key = nullptr);
bool IsReservedAttribute(std::string_view name);
bool IsAllowedPortName(std::string_view name);

}  // namespace marionette::bt
