// Validation and instantiation of a TreeDocument, following BehaviorTree.CPP 4.x's
// VerifyXML, createNodeFromXML and recursivelyCreateSubtree: node UIDs in creation order
// (depth first, a SubTree's nodes right after the SubTree node), full paths, blackboard
// entries created with the port types, SubTree remapping and literal values.

#include <charconv>
#include <set>
#include <stdexcept>

#include "marionette/core/bt/builtin_nodes.h"
#include "marionette/core/bt/tree_description.h"

namespace marionette::bt {

const std::string* NodeDescription::Attribute(std::string_view name) const {
  for (const auto& [key, value] : attributes)
    if (key == name) return &value;
  return nullptr;
}

bool IsBlackboardPointer(std::string_view text, std::string_view* key) {
  std::size_t a = 0, b = text.size();
  while (a < b && text[a] == ' ') ++a;
  while (b > a && text[b - 1] == ' ') --b;
  if (b - a < 3 || text[a] != '{' || text[b - 1] != '}') return false;
  if (key != nullptr) *key = text.substr(a + 1, b - a - 2);
  return true;
}

bool IsReservedAttribute(std::string_view name) {
  for (const char* n : kPreConditionNames)
    if (name == n) return true;
  for (const char* n : kPostConditionNames)
    if (name == n) return true;
  return name == "name" || name == "ID" || name == "_autoremap";
}

bool IsAllowedPortName(std::string_view name) {
  if (name.empty() || std::isalpha(static_cast<unsigned char>(name.front())) == 0) return false;
  for (const char c : name) {
    const auto uc = static_cast<unsigned char>(c);
    if (uc >= 0x80) continue;
    if (uc < 32 || uc == 127 || std::string_view(" \t\n\r<>&\"'/\\:*?|.").find(c) != std::string_view::npos) return false;
  }
  return !IsReservedAttribute(name);
}

std::string ResolveMainTreeId(const TreeDocument& document, const std::string& override_id) {
  if (!override_id.empty()) return override_id;
  if (!document.main_tree_id.empty()) return document.main_tree_id;
  std::set<std::string> ids;
  for (const TreeDescription& t : document.trees) ids.insert(t.id);
  if (ids.size() == 1) return *ids.begin();
  throw std::invalid_argument(document.file + ": [main_tree_to_execute] was not specified correctly (" +
                              std::to_string(ids.size()) + " BehaviorTrees and no main_tree_to_execute)");
}

namespace {

constexpr int kMaxDepth = 256;

bool IsExplicitTag(std::string_view tag) {
  return tag == "Action" || tag == "Condition" || tag == "Control" || tag == "Decorator" || tag == "SubTree";
}

// The node's ID: the ID attribute for <Action ID=...>-style tags, else the tag itself.
std::string NodeId(const NodeDescription& e) {
  if (IsExplicitTag(e.tag)) {
    const std::string* id = e.Attribute("ID");
    return id != nullptr ? *id : std::string();
  }
  return e.tag;
}

std::string InstanceName(const NodeDescription& e) {
  const std::string* name = e.Attribute("name");
  return name != nullptr ? *name : NodeId(e);
}

[[noreturn]] void Fail(const NodeDescription& e, const std::string& problem) {
  throw std::invalid_argument(LocationPrefix(e.location) + "node '" + InstanceName(e) + "' (" + NodeId(e) +
                              "): " + problem);
}

[[noreturn]] void FailTree(const TreeDescription& t, const std::string& problem) {
  throw std::invalid_argument(LocationPrefix(t.location) + "BehaviorTree '" + t.id + "': " + problem);
}

std::string PortNames(const NodeManifest& m) {
  if (m.ports.empty()) return "it has no ports";
  std::string out = "its ports: ";
  bool first = true;
  for (const auto& [name, info] : m.ports) {
    (void)info;
    out += (first ? "" : ", ") + name;
    first = false;
  }
  return out;
}

void ValidateElement(const NodeDescription& e, const Factory& factory, int depth) {
  if (depth > kMaxDepth) Fail(e, "maximum nesting depth (" + std::to_string(kMaxDepth) + ") exceeded");
  const std::string id = NodeId(e);
  const std::size_t n = e.children.size();
  if (IsExplicitTag(e.tag) && id.empty()) Fail(e, "the tag <" + e.tag + "> must have the attribute [ID]");
  if (!IsExplicitTag(e.tag) && e.Attribute("ID") != nullptr)
    Fail(e, "attribute [ID] is not allowed in <" + e.tag + ">");
  if (e.tag == "SubTree") {
    if (n != 0) Fail(e, "a <SubTree> must not have children (it has " + std::to_string(n) + ")");
    if (factory.Manifest(id) != nullptr)
      Fail(e, "the ID of a <SubTree> must not be the name of a registered node type");
    return;
  }
  const NodeManifest* manifest = factory.Manifest(id);
  if (manifest == nullptr) Fail(e, "unknown node type '" + id + "' (not a builtin node nor registered)");
  switch (manifest->type) {
    case NodeType::kDecorator:
    case NodeType::kSubTree:
      if (n != 1)
        Fail(e, "the decorator '" + id + "' must have exactly 1 child (it has " + std::to_string(n) + ")");
      break;
    case NodeType::kControl:
      if (n == 0) Fail(e, "the control node '" + id + "' must have 1 or more children");
      break;
    default:
      if (n != 0) Fail(e, "the leaf node '" + id + "' must not have children (it has " + std::to_string(n) + ")");
  }
  for (const NodeDescription& c : e.children) ValidateElement(c, factory, depth + 1);
}

// Ports whose absence the reference reports only when the node is first ticked; we report it
// when the tree is built.
bool IsRequiredPort(const std::string& id, const std::string& port) {
  static const std::set<std::pair<std::string, std::string>> kRequired = {
      {"Sleep", "msec"},          {"Timeout", "msec"},           {"Delay", "delay_msec"},
      {"Repeat", "num_cycles"},   {"RetryUntilSuccessful", "num_attempts"},
      {"Script", "code"},         {"ScriptCondition", "code"},   {"Precondition", "if"},
      {"SetBlackboard", "value"}, {"SetBlackboard", "output_key"}, {"UnsetBlackboard", "key"}};
  return kRequired.count({id, port}) > 0;
}

void FillBinding(PortBinding& b) {
  std::string_view key;
  if (b.raw == "{=}" || b.raw == "=") {
    b.is_pointer = true;
    b.key = b.name;
  } else if (IsBlackboardPointer(b.raw, &key)) {
    b.is_pointer = true;
    b.key = std::string(key);
  } else {
    b.is_pointer = false;
    b.key.clear();
  }
}

}  // namespace

void ValidateDocument(const TreeDocument& document, const Factory& factory) {
  for (const TreeDescription& t : document.trees) {
    if (t.id.empty()) FailTree(t, "the tag <BehaviorTree> must have the attribute [ID]");
    if (factory.Manifest(t.id) != nullptr) FailTree(t, "the ID must not be the name of a registered node type");
    if (t.children.size() != 1)
      FailTree(t, "must have exactly 1 child (it has " + std::to_string(t.children.size()) + ")");
    ValidateElement(t.children.front(), factory, 0);
  }
}

class TreeBuilder {
 public:
  TreeBuilder(const TreeDocument& document, const Factory& factory, Tree& tree)
      : document_(document), factory_(factory), tree_(tree) {
    for (const TreeDescription& t : document.trees) trees_[t.id] = &t;
  }

  void Build(const std::string& main_id, std::shared_ptr<Blackboard> root_bb, const Clock* clock) {
    if (clock != nullptr) tree_.context_->clock = clock;
    tree_.manifests_ = factory_.manifests();
    tree_.context_->enums = factory_.enums();
    if (trees_.count(main_id) == 0)
      throw std::invalid_argument(document_.file + ": the main tree '" + main_id + "' is not defined");
    CreateSubtree(main_id, "", "", std::move(root_bb), nullptr, nullptr);
    tree_.complete_ = true;
  }

 private:
  void CreateSubtree(const std::string& id, const std::string& instance_name, const std::string& prefix,
                     std::shared_ptr<Blackboard> bb, TreeNode* parent, const NodeDescription* caller) {
    const auto it = trees_.find(id);
    if (it == trees_.end()) Fail(*caller, "no <BehaviorTree ID=\"" + id + "\"> is defined (missing SubTree)");
    if (!ancestors_.insert(id).second)
      Fail(*caller, "recursive behavior tree: tree '" + id + "' references itself (directly or indirectly)");
    auto subtree = std::make_unique<Tree::Subtree>();
    subtree->instance_name = instance_name;
    subtree->tree_id = id;
    subtree->blackboard = bb;
    Tree::Subtree* raw = subtree.get();
    tree_.subtrees_.push_back(std::move(subtree));
    CreateNode(it->second->children.front(), bb, parent, prefix, *raw, 0);
    ancestors_.erase(id);
  }

  void CreateNode(const NodeDescription& e, const std::shared_ptr<Blackboard>& bb, TreeNode* parent,
                  const std::string& prefix, Tree::Subtree& subtree, int depth) {
    if (depth > kMaxDepth) Fail(e, "maximum nesting depth exceeded");
    const bool is_subtree = e.tag == "SubTree";
    const std::string type_id = NodeId(e);
    const std::string name = InstanceName(e);
    const NodeManifest* manifest = nullptr;
    if (!is_subtree) {
      const auto m = tree_.manifests_.find(type_id);
      if (m == tree_.manifests_.end()) Fail(e, "unknown node type '" + type_id + "'");
      manifest = &m->second;
    }

    NodeConfig config;
    config.blackboard = bb;
    config.context = tree_.context_.get();
    config.location = e.location;
    config.manifest = manifest;
    config.uid = ++uid_;
    if (uid_ == 0) Fail(e, "too many nodes (more than 65535)");
    config.path = prefix + name;
    if (type_id == name) config.path += "::" + std::to_string(config.uid);

    // Attributes: ports, pre/post conditions, other attributes.
    std::vector<std::pair<std::string, std::string>> remap;
    for (const auto& [attr, value] : e.attributes) {
      bool condition = false;
      for (std::size_t i = 0; i < 4; ++i) {
        if (attr == kPreConditionNames[i]) {
          config.pre_conditions[i] = value;
          condition = true;
        }
        if (attr == kPostConditionNames[i]) {
          config.post_conditions[i] = value;
          condition = true;
        }
      }
      if (condition) continue;
      if (IsAllowedPortName(attr)) {
        if (manifest != nullptr) {
          const auto port = manifest->ports.find(attr);
          if (port == manifest->ports.end())
            Fail(e, "'" + attr + "' is not a port of '" + type_id + "' (" + PortNames(*manifest) + ")");
          const PortInfo& info = port->second;
          const bool is_pointer = value.size() >= 3 && value.front() == '{' && value.back() == '}';
          if (!is_pointer && info.type.converter && info.type.IsStronglyTyped()) {
            try {
              info.type.converter(value);
            } catch (const std::exception& ex) {
              Fail(e, "port '" + attr + "' has value '" + value + "', which can not be converted to " +
                          info.type.type_name + " (" + ex.what() + ")");
            }
          }
        }
        remap.emplace_back(attr, value);
      } else if (!IsReservedAttribute(attr)) {
        config.other_attributes.emplace_back(attr, value);
      }
    }

    std::unique_ptr<TreeNode> node;
    try {
      if (is_subtree) {
        for (const auto& [port, value] : remap) {
          PortBinding b;
          b.name = port;
          b.raw = value;
          b.input = true;
          FillBinding(b);
          config.ports.push_back(std::move(b));
        }
        node = factory_.Instantiate("SubTree", name, config);
        static_cast<SubTreeNode*>(node.get())->set_subtree_id(type_id);
      } else {
        BindPorts(e, *manifest, remap, bb, config);
        node = factory_.Instantiate(type_id, name, config);
      }
      node->ParseConditionScripts();
    } catch (const ScriptSyntaxError& ex) {
      Fail(e, std::string("script syntax error: ") + ex.what());
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::exception& ex) {
      Fail(e, ex.what());
    }

    TreeNode* raw = node.get();
    tree_.nodes_.push_back(std::move(node));
    subtree.nodes.push_back(raw);
    if (parent != nullptr) parent->AddChild(raw);

    if (!is_subtree) {
      for (const NodeDescription& c : e.children) CreateNode(c, bb, raw, prefix, subtree, depth + 1);
      return;
    }
    CreateSubtreeCall(e, type_id, bb, raw, subtree);
  }

  void BindPorts(const NodeDescription& e, const NodeManifest& manifest,
                 const std::vector<std::pair<std::string, std::string>>& remap, const std::shared_ptr<Blackboard>& bb,
                 NodeConfig& config) {
    // Blackboard entries of the remapped ports get the port's type (checked against earlier uses).
    for (const auto& [port, value] : remap) {
      const PortInfo& info = manifest.ports.at(port);
      PortBinding b;
      b.name = port;
      b.raw = value;
      b.info = &info;
      b.input = info.direction != PortDirection::kOutput;
      b.output = info.direction != PortDirection::kInput;
      FillBinding(b);
      if (b.is_pointer) {
        if (const Blackboard::Entry* prev = bb->GetEntry(b.key)) {
          const bool mismatch = prev->info.IsStronglyTyped() && info.type.IsStronglyTyped() &&
                                *prev->info.type != *info.type.type;
          if (mismatch && *prev->info.type != typeid(std::string))
            Fail(e, "port '" + port + "': the blackboard entry [" + b.key + "] was created with type [" +
                        DemangledTypeName(*prev->info.type) + "] and is used here as [" + info.type.type_name + "]");
        } else {
          try {
            bb->CreateEntry(b.key, info.type);
          } catch (const std::exception& ex) {
            Fail(e, "port '" + port + "': " + ex.what());
          }
        }
      }
      config.ports.push_back(std::move(b));
    }
    // Defaults for the ports the XML does not set.
    for (const auto& [port, info] : manifest.ports) {
      bool present = false;
      for (const PortBinding& b : config.ports) present = present || b.name == port;
      if (present) continue;
      if (info.has_default && !info.default_value.empty()) {
        PortBinding b;
        b.name = port;
        b.raw = info.default_value;
        b.info = &info;
        b.input = info.direction != PortDirection::kOutput;
        b.output = info.direction != PortDirection::kInput && IsBlackboardPointer(info.default_value);
        FillBinding(b);
        if (b.input || b.output) config.ports.push_back(std::move(b));
      } else if (IsRequiredPort(manifest.registration_id, port)) {
        Fail(e, "missing required port '" + port + "'");
      }
    }
  }

  void CreateSubtreeCall(const NodeDescription& e, const std::string& subtree_id,
                         const std::shared_ptr<Blackboard>& bb, TreeNode* node, const Tree::Subtree& caller) {
    auto new_bb = Blackboard::Create(bb);
    std::map<std::string, std::string> remapping;
    bool autoremap = false;
    for (const auto& [attr, raw_value] : e.attributes) {
      std::string value = raw_value == "{=}" ? "{" + attr + "}" : raw_value;
      if (attr == "_autoremap") {
        try {
          autoremap = ConvertFromString<bool>(value);
        } catch (const std::exception& ex) {
          Fail(e, "_autoremap='" + value + "': " + ex.what());
        }
        new_bb->EnableAutoRemapping(autoremap);
        continue;
      }
      if (!IsAllowedPortName(attr)) continue;
      remapping.emplace(attr, value);
    }
    if (const auto model = document_.subtree_models.find(subtree_id); model != document_.subtree_models.end()) {
      for (const SubTreeModel::Port& port : model->second.ports) {
        if (remapping.count(port.name) != 0 || autoremap) continue;
        if (!port.default_value || port.default_value->empty())
          Fail(e, "the <TreeNodesModel> declares the mandatory port [" + port.name + "] of SubTree '" + subtree_id +
                      "', but it is not remapped");
        remapping.emplace(port.name, *port.default_value);
      }
    }
    for (const auto& [attr, value] : remapping) {
      std::string_view key;
      if (IsBlackboardPointer(value, &key)) {
        new_bb->AddSubtreeRemapping(attr, key);
        continue;
      }
      // A literal: stored in the SubTree's own blackboard, as a number when it is one.
      new_bb->EnableAutoRemapping(false);
      SetLiteral(*new_bb, attr, value);
      new_bb->EnableAutoRemapping(autoremap);
    }

    std::string path = caller.instance_name;
    if (!path.empty()) path += "/";
    if (const std::string* n = e.Attribute("name")) {
      path += *n;
    } else {
      path += subtree_id + "::" + std::to_string(node->uid());
    }
    for (const auto& s : tree_.subtrees_)
      if (s->instance_name == path)
        Fail(e, "duplicate SubTree path '" + path + "': give SubTrees under the same parent distinct names");
    CreateSubtree(subtree_id, path, path + "/", new_bb, node, &e);
  }

  static void SetLiteral(Blackboard& bb, const std::string& key, const std::string& text) {
    if (!text.empty()) {
      const char* first = text.data();
      const char* last = first + text.size();
      if (text.find_first_of(".eE") == std::string::npos) {
        int64_t i = 0;
        const auto [ptr, ec] = std::from_chars(first, last, i);
        if (ec == std::errc() && ptr == last) {
          if (i >= std::numeric_limits<int>::min() && i <= std::numeric_limits<int>::max()) {
            bb.Set(key, static_cast<int>(i));
          } else {
            bb.Set(key, i);
          }
          return;
        }
      }
      double d = 0;
      const auto [ptr, ec] = std::from_chars(first, last, d);
      if (ec == std::errc() && ptr == last) {
        bb.Set(key, d);
        return;
      }
    }
    bb.Set(key, text);
  }

  const TreeDocument& document_;
  const Factory& factory_;
  Tree& tree_;
  std::map<std::string, const TreeDescription*> trees_;
  std::set<std::string> ancestors_;
  uint16_t uid_ = 0;
};

Tree BuildTree(const TreeDocument& document, const Factory& factory, TreeOptions options) {
  ValidateDocument(document, factory);
  const std::string main_id = ResolveMainTreeId(document, options.main_tree_id);
  Tree tree;
  if (!options.root_blackboard) options.root_blackboard = Blackboard::Create();
  TreeBuilder builder(document, factory, tree);
  builder.Build(main_id, options.root_blackboard, options.clock);
  return tree;
}

}  // namespace marionette::bt
