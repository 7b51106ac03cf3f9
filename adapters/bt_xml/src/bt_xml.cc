#include "marionette/bt_xml/bt_xml.h"

#include <tinyxml2.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "marionette/core/bt/builtin_nodes.h"

namespace marionette::bt_xml {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

constexpr int kMaxIncludeDepth = 32;

[[noreturn]] void Fail(const std::string& file, int line, const std::string& problem) {
  throw std::invalid_argument(file + ":" + std::to_string(line) + ": " + problem);
}

bt::NodeDescription ReadElement(const XMLElement* e, const std::string& file, int depth) {
  if (depth > 256) Fail(file, e->GetLineNum(), "maximum XML nesting depth (256) exceeded");
  bt::NodeDescription d;
  d.tag = e->Name();
  d.location = {file, e->GetLineNum()};
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next())
    d.attributes.emplace_back(a->Name(), a->Value());
  for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
    d.children.push_back(ReadElement(c, file, depth + 1));
  return d;
}

void ReadSubTreeModels(const XMLElement* models, const std::string& file, bt::TreeDocument& doc) {
  for (const XMLElement* sub = models->FirstChildElement("SubTree"); sub != nullptr;
       sub = sub->NextSiblingElement("SubTree")) {
    const char* id = sub->Attribute("ID");
    if (id == nullptr) Fail(file, sub->GetLineNum(), "missing attribute 'ID' in SubTree element within TreeNodesModel");
    if (std::string(id) == "SubTree") continue;  // the builtin node's own model, as exported by `bt nodes`
    bt::SubTreeModel& model = doc.subtree_models[id];
    const std::pair<const char*, bt::PortDirection> kinds[] = {{"input_port", bt::PortDirection::kInput},
                                                               {"output_port", bt::PortDirection::kOutput},
                                                               {"inout_port", bt::PortDirection::kInOut}};
    for (const auto& [tag, direction] : kinds) {
      for (const XMLElement* p = sub->FirstChildElement(tag); p != nullptr; p = p->NextSiblingElement(tag)) {
        const char* name = p->Attribute("name");
        if (name == nullptr) Fail(file, p->GetLineNum(), "missing attribute [name] in port (SubTree model)");
        if (!bt::IsAllowedPortName(name))
          Fail(file, p->GetLineNum(), std::string("invalid port name '") + name + "' in SubTree model");
        bt::SubTreeModel::Port port;
        port.name = name;
        port.direction = direction;
        if (const char* def = p->Attribute("default")) port.default_value = def;
        if (const char* text = p->GetText()) port.description = text;
        model.ports.push_back(std::move(port));
      }
    }
  }
}

// Adds the trees and models of one document (recursively its includes) to `doc`.
void ReadDocument(XMLDocument& xml, const std::string& file, const std::filesystem::path& base_directory,
                  bt::TreeDocument& doc, bool is_main, int include_depth) {
  if (xml.Error()) {
    // tinyxml2's text is "Error=NAME ErrorID=N (0xN) Line number=L: detail"; keep NAME and detail.
    const int line = xml.ErrorLineNum();
    std::string detail = xml.ErrorStr();
    if (const std::size_t colon = detail.find(": "); colon != std::string::npos) {
      detail = detail.substr(colon + 2);
    } else {
      detail.clear();
    }
    Fail(file, line > 0 ? line : 1,
         std::string("malformed XML (") + xml.ErrorName() + ")" + (detail.empty() ? "" : ": " + detail));
  }
  const XMLElement* root = xml.RootElement();
  if (root == nullptr) Fail(file, 1, "invalid XML: missing root element");
  if (std::string(root->Name()) != "root")
    Fail(file, root->GetLineNum(), std::string("the XML must have a root node called <root> (found <") + root->Name() + ">)");
  if (const char* format = root->Attribute("BTCPP_format"); format != nullptr && std::string(format) != "4")
    Fail(file, root->GetLineNum(), std::string("unsupported BTCPP_format=\"") + format + "\" (expected \"4\")");

  for (const XMLElement* inc = root->FirstChildElement("include"); inc != nullptr;
       inc = inc->NextSiblingElement("include")) {
    const char* path_attr = inc->Attribute("path");
    if (path_attr == nullptr) Fail(file, inc->GetLineNum(), "invalid <include> tag: missing 'path' attribute");
    if (inc->Attribute("ros_pkg") != nullptr)
      Fail(file, inc->GetLineNum(), "<include ros_pkg=...> needs ROS, which Marionette does not use");
    if (include_depth >= kMaxIncludeDepth)
      Fail(file, inc->GetLineNum(), "too many nested <include>s (an include cycle?)");
    std::filesystem::path path(path_attr);
    if (!path.is_absolute()) path = base_directory / path;
    XMLDocument included;
    if (included.LoadFile(path.string().c_str()) == tinyxml2::XML_ERROR_FILE_NOT_FOUND ||
        included.ErrorID() == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED)
      Fail(file, inc->GetLineNum(), "cannot open the included file '" + path.string() + "'");
    ReadDocument(included, path.string(), std::filesystem::absolute(path).parent_path(), doc, false,
                 include_depth + 1);
  }

  const XMLElement* models = root->FirstChildElement("TreeNodesModel");
  if (models != nullptr) {
    if (const XMLElement* second = models->NextSiblingElement("TreeNodesModel"))
      Fail(file, second->GetLineNum(), "only a single node <TreeNodesModel> is supported");
    ReadSubTreeModels(models, file, doc);
  }

  int tree_count = 0;
  for (const XMLElement* t = root->FirstChildElement("BehaviorTree"); t != nullptr;
       t = t->NextSiblingElement("BehaviorTree"))
    ++tree_count;
  std::string single_id;
  for (const XMLElement* t = root->FirstChildElement("BehaviorTree"); t != nullptr;
       t = t->NextSiblingElement("BehaviorTree")) {
    bt::TreeDescription tree;
    tree.location = {file, t->GetLineNum()};
    if (const char* id = t->Attribute("ID")) {
      tree.id = id;
    } else if (tree_count > 1) {
      Fail(file, t->GetLineNum(), "the tag <BehaviorTree> must have the attribute [ID]");
    } else {
      tree.id = "BehaviorTree_" + std::to_string(doc.trees.size());
    }
    single_id = tree.id;
    for (const XMLElement* c = t->FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
      tree.children.push_back(ReadElement(c, file, 1));
    // A later definition of the same ID replaces an earlier one, as in the reference.
    for (auto it = doc.trees.begin(); it != doc.trees.end();) {
      it = it->id == tree.id ? doc.trees.erase(it) : it + 1;
    }
    doc.trees.push_back(std::move(tree));
  }

  if (is_main) {
    doc.file = file;
    if (const char* main = root->Attribute("main_tree_to_execute")) {
      doc.main_tree_id = main;
    } else if (tree_count == 1) {
      doc.main_tree_id = single_id;
    }
  }
}

void AddModel(XMLDocument& doc, XMLElement* parent, const bt::NodeManifest& model) {
  XMLElement* element = doc.NewElement(bt::ToString(model.type));
  element->SetAttribute("ID", model.registration_id.c_str());
  for (const auto& [name, port] : model.ports) {
    const char* tag = port.direction == bt::PortDirection::kInput    ? "input_port"
                      : port.direction == bt::PortDirection::kOutput ? "output_port"
                                                                     : "inout_port";
    XMLElement* p = doc.NewElement(tag);
    p->SetAttribute("name", name.c_str());
    p->SetAttribute("type", bt::DemangledTypeName(*port.type.type).c_str());
    if (port.has_default) p->SetAttribute("default", port.default_value.c_str());
    if (!port.description.empty()) p->SetText(port.description.c_str());
    element->InsertEndChild(p);
  }
  if (!model.description.empty()) {
    XMLElement* d = doc.NewElement("description");
    d->SetText(model.description.c_str());
    element->InsertEndChild(d);
  }
  parent->InsertEndChild(element);
}

std::string Print(XMLDocument& doc) {
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return std::string(printer.CStr(), static_cast<std::size_t>(printer.CStrSize() - 1));
}

void AddNode(XMLDocument& doc, XMLElement* parent, const bt::TreeNode& node, bool add_metadata) {
  XMLElement* e = doc.NewElement(node.registration_id().c_str());
  if (const auto* sub = dynamic_cast<const bt::SubTreeNode*>(&node)) {
    e->SetAttribute("ID", sub->subtree_id().c_str());
    if (add_metadata) e->SetAttribute("_fullpath", node.full_path().c_str());
  } else {
    e->SetAttribute("name", node.name().c_str());
  }
  if (add_metadata) e->SetAttribute("_uid", node.uid());
  for (const bt::PortBinding& b : node.config().ports) e->SetAttribute(b.name.c_str(), b.raw.c_str());
  for (std::size_t i = 0; i < 4; ++i) {
    if (!node.config().pre_conditions[i].empty())
      e->SetAttribute(bt::kPreConditionNames[i], node.config().pre_conditions[i].c_str());
    if (!node.config().post_conditions[i].empty())
      e->SetAttribute(bt::kPostConditionNames[i], node.config().post_conditions[i].c_str());
  }
  parent->InsertEndChild(e);
  if (node.type() == bt::NodeType::kSubTree) return;
  for (const bt::TreeNode* child : node.children()) AddNode(doc, e, *child, add_metadata);
}

}  // namespace

bt::TreeDocument LoadDocument(const std::filesystem::path& file) {
  XMLDocument xml;
  const tinyxml2::XMLError err = xml.LoadFile(file.string().c_str());
  if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND || err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED ||
      err == tinyxml2::XML_ERROR_FILE_READ_ERROR)
    throw std::invalid_argument(file.string() + ": cannot read the file");
  bt::TreeDocument doc;
  ReadDocument(xml, file.string(), std::filesystem::absolute(file).parent_path(), doc, true, 0);
  return doc;
}

bt::TreeDocument ParseDocument(const std::string& xml_text, const std::string& file,
                               const std::filesystem::path& base_directory) {
  XMLDocument xml;
  xml.Parse(xml_text.c_str(), xml_text.size());
  bt::TreeDocument doc;
  ReadDocument(xml, file, base_directory, doc, true, 0);
  return doc;
}

bt::Tree LoadTree(const std::filesystem::path& file, const bt::Factory& factory, bt::TreeOptions options) {
  return bt::BuildTree(LoadDocument(file), factory, std::move(options));
}

bt::Tree ParseTree(const std::string& xml_text, const bt::Factory& factory, bt::TreeOptions options) {
  return bt::BuildTree(ParseDocument(xml_text), factory, std::move(options));
}

std::string WriteTreeNodesModel(const bt::Factory& factory, bool include_builtin) {
  XMLDocument doc;
  XMLElement* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  doc.InsertFirstChild(root);
  XMLElement* models = doc.NewElement("TreeNodesModel");
  root->InsertEndChild(models);
  for (const auto& [id, model] : factory.manifests())
    if (include_builtin || !factory.IsBuiltin(id)) AddModel(doc, models, model);
  return Print(doc);
}

std::string WriteTreeToXml(const bt::Tree& tree, bool add_metadata, bool add_builtin_models) {
  XMLDocument doc;
  XMLElement* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", 4);
  doc.InsertFirstChild(root);
  for (const auto& subtree : tree.subtrees()) {
    XMLElement* t = doc.NewElement("BehaviorTree");
    t->SetAttribute("ID", subtree->tree_id.c_str());
    t->SetAttribute("_fullpath", subtree->instance_name.c_str());
    root->InsertEndChild(t);
    AddNode(doc, t, *subtree->nodes.front(), add_metadata);
  }
  XMLElement* models = doc.NewElement("TreeNodesModel");
  root->InsertEndChild(models);
  static const bt::Factory kBuiltins;
  for (const auto& [id, model] : tree.manifests())
    if (add_builtin_models || !kBuiltins.IsBuiltin(id)) AddModel(doc, models, model);
  return Print(doc);
}

}  // namespace marionette::bt_xml
