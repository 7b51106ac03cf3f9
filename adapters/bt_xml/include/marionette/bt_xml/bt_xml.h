#pragma once
// BehaviorTree.CPP v4 XML for the behavior-tree engine (tinyxml2 stays inside this adapter):
// reading <root BTCPP_format="4" main_tree_to_execute=...> documents with several
// <BehaviorTree ID>, <include path> (relative to the including file) and SubTree port models
// from <TreeNodesModel>; writing the TreeNodesModel of a factory (what Groot2 needs to edit
// trees with our custom nodes) and an instantiated tree with UIDs (what Groot2 monitors).
//
// Errors throw std::invalid_argument as "FILE:LINE: problem" or
// "FILE:LINE: node 'NAME' (ID): problem".

#include <filesystem>
#include <string>

#include "marionette/core/bt/factory.h"
#include "marionette/core/bt/tree.h"
#include "marionette/core/bt/tree_description.h"

namespace marionette::bt_xml {

// Reads a file and the files it includes.
bt::TreeDocument LoadDocument(const std::filesystem::path& file);
// Parses XML text; `file` names it in messages, includes resolve against `base_directory`.
bt::TreeDocument ParseDocument(const std::string& xml_text, const std::string& file = "<text>",
                               const std::filesystem::path& base_directory = std::filesystem::current_path());

// LoadDocument + bt::BuildTree.
bt::Tree LoadTree(const std::filesystem::path& file, const bt::Factory& factory, bt::TreeOptions options = {});
bt::Tree ParseTree(const std::string& xml_text, const bt::Factory& factory, bt::TreeOptions options = {});

// <root BTCPP_format="4"><TreeNodesModel> with every registered node type (or only the
// non-builtin ones), ports with type, default and description.
std::string WriteTreeNodesModel(const bt::Factory& factory, bool include_builtin = true);

// The instantiated tree: one <BehaviorTree ID _fullpath> per (sub)tree instance, nodes with
// their ports and conditions, and `_uid` attributes when `add_metadata` (the Groot2 format).
std::string WriteTreeToXml(const bt::Tree& tree, bool add_metadata = true, bool add_builtin_models = true);

}  // namespace marionette::bt_xml
