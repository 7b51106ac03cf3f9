// Reading BehaviorTree.CPP v4 XML: documents, includes, SubTree models, error messages with
// file and line; writing the TreeNodesModel and the instantiated tree for Groot2.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "marionette/bt_xml/bt_xml.h"

namespace marionette::bt_xml {
namespace {

std::filesystem::path WriteFile(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "marionette_bt_xml_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

// The message of the std::invalid_argument thrown by loading `xml`, or "no error".
std::string LoadError(const std::string& xml) {
  const auto path = WriteFile("error.xml", xml);
  try {
    bt::Factory factory;
    LoadTree(path, factory);
  } catch (const std::invalid_argument& e) {
    return std::string(e.what()).substr(path.string().size());  // drop the directory
  }
  return "no error";
}

TEST(BtXml, ReadsTreesModelsAndTheMainTree) {
  const bt::TreeDocument doc = ParseDocument(R"(<root BTCPP_format="4" main_tree_to_execute="B">
  <BehaviorTree ID="A"><AlwaysSuccess/></BehaviorTree>
  <BehaviorTree ID="B">
    <Sequence name="s"><Action ID="AlwaysSuccess" name="x"/></Sequence>
  </BehaviorTree>
  <TreeNodesModel><SubTree ID="A"><input_port name="p" default="3">help</input_port></SubTree></TreeNodesModel>
</root>)",
                                             "doc.xml");
  ASSERT_EQ(doc.trees.size(), 2u);
  EXPECT_EQ(doc.main_tree_id, "B");
  EXPECT_EQ(doc.trees[1].children[0].tag, "Sequence");
  EXPECT_EQ(doc.trees[1].children[0].location.line, 4);
  EXPECT_EQ(*doc.trees[1].children[0].children[0].Attribute("ID"), "AlwaysSuccess");
  ASSERT_EQ(doc.subtree_models.at("A").ports.size(), 1u);
  EXPECT_EQ(*doc.subtree_models.at("A").ports[0].default_value, "3");
  EXPECT_EQ(doc.subtree_models.at("A").ports[0].description, "help");
}

TEST(BtXml, SingleTreeNeedsNoMainTreeAttribute) {
  bt::Factory factory;
  bt::Tree tree = ParseTree(R"(<root BTCPP_format="4"><BehaviorTree><AlwaysFailure/></BehaviorTree></root>)", factory);
  EXPECT_EQ(tree.TickOnce(), bt::NodeStatus::kFailure);
}

TEST(BtXml, IncludesResolveRelativeToTheIncludingFile) {
  const auto dir = std::filesystem::temp_directory_path() / "marionette_bt_xml_test" / "inc";
  std::filesystem::create_directories(dir / "sub");
  std::ofstream(dir / "sub" / "lib.xml")
      << R"(<root BTCPP_format="4"><include path="leaf.xml"/><BehaviorTree ID="Lib"><SubTree ID="Leaf"/></BehaviorTree></root>)";
  std::ofstream(dir / "sub" / "leaf.xml")
      << R"(<root BTCPP_format="4"><BehaviorTree ID="Leaf"><Script code="x := 7"/></BehaviorTree></root>)";
  std::ofstream(dir / "main.xml") << R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <include path="sub/lib.xml"/>
  <BehaviorTree ID="Main"><SubTree ID="Lib" _autoremap="true"/></BehaviorTree></root>)";
  bt::Factory factory;
  bt::Tree tree = LoadTree(dir / "main.xml", factory);
  EXPECT_EQ(tree.TickOnce(), bt::NodeStatus::kSuccess);
  EXPECT_EQ(tree.subtrees().size(), 3u);
  // x is created in Leaf's own blackboard (Lib -> Leaf is not autoremapped).
  EXPECT_EQ(tree.root_blackboard()->GetEntry("x"), nullptr);
}

TEST(BtXml, ErrorsNameTheFileTheLineAndTheNode) {
  EXPECT_EQ(LoadError("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"M\">\n<Sequence>\n</BehaviorTree></root>"),
            ":3: malformed XML (XML_ERROR_MISMATCHED_ELEMENT): XMLElement name=Sequence");
  EXPECT_EQ(LoadError("<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"M\">\n  <Sequence>\n    <Bogus/>\n  </Sequence>\n"
                      "</BehaviorTree></root>"),
            ":4: node 'Bogus' (Bogus): unknown node type 'Bogus' (not a builtin node nor registered)");
  EXPECT_EQ(LoadError("<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">\n<Inverter name=\"inv\">"
                      "<AlwaysSuccess/><AlwaysFailure/></Inverter></BehaviorTree></root>"),
            ":2: node 'inv' (Inverter): the decorator 'Inverter' must have exactly 1 child (it has 2)");
  EXPECT_EQ(LoadError("<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">\n\n<Sleep/></BehaviorTree></root>"),
            ":3: node 'Sleep' (Sleep): missing required port 'msec'");
  EXPECT_EQ(LoadError("<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">\n<Sleep msec=\"soon\"/></BehaviorTree></root>")
                .substr(0, 98),
            ":2: node 'Sleep' (Sleep): port 'msec' has value 'soon', which can not be converted to unsigned int");
  EXPECT_NE(LoadError("<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">\n<Script code=\"a := (1\"/></BehaviorTree></root>")
                .find(":2: node 'Script' (Script): script syntax error: code=\"a := (1\": Parse error at position 7: "
                      "expected ')' (got end of script)"),
            std::string::npos);
  EXPECT_EQ(LoadError("<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">\n<SubTree ID=\"Gone\"/></BehaviorTree></root>"),
            ":2: node 'Gone' (Gone): no <BehaviorTree ID=\"Gone\"> is defined (missing SubTree)");
  EXPECT_EQ(LoadError("<root BTCPP_format=\"4\" main_tree_to_execute=\"X\"><BehaviorTree ID=\"M\"><AlwaysSuccess/>"
                      "</BehaviorTree></root>"),
            ": the main tree 'X' is not defined");
  EXPECT_EQ(LoadError("<root BTCPP_format=\"4\">\n<include path=\"nowhere.xml\"/></root>").substr(0, 36),
            ":2: cannot open the included file '/");
  EXPECT_EQ(LoadError("<tree/>"), ":1: the XML must have a root node called <root> (found <tree>)");
  EXPECT_EQ(LoadError(""), ":1: malformed XML (XML_ERROR_EMPTY_DOCUMENT)");
  EXPECT_EQ(LoadError("<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\">\n<AlwaysSuccess>\n<AlwaysSuccess/>"
                      "</AlwaysSuccess></BehaviorTree></root>"),
            ":2: node 'AlwaysSuccess' (AlwaysSuccess): the leaf node 'AlwaysSuccess' must not have children (it has 1)");
}

TEST(BtXml, MissingFileIsAClearError) {
  bt::Factory factory;
  try {
    LoadTree("/nonexistent/tree.xml", factory);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/tree.xml: cannot read the file");
  }
}

TEST(BtXml, TreeNodesModelListsPortsForGroot2) {
  bt::Factory factory;
  factory.RegisterSimpleAction(
      "MoveTo", [](bt::TreeNode&) { return bt::NodeStatus::kSuccess; },
      {bt::InputPort<double>("speed", 0.2, "m/s"), bt::OutputPort<int>("reached")});
  const std::string all = WriteTreeNodesModel(factory);
  EXPECT_NE(all.find("<Control ID=\"Sequence\"/>"), std::string::npos);
  EXPECT_NE(all.find("<input_port name=\"msec\" type=\"unsigned int\"/>"), std::string::npos);
  const std::string custom = WriteTreeNodesModel(factory, false);
  EXPECT_EQ(custom.find("Sequence"), std::string::npos);
  EXPECT_NE(custom.find("<Action ID=\"MoveTo\">"), std::string::npos);
  EXPECT_NE(custom.find("<input_port name=\"speed\" type=\"double\" default=\"0.200000\">m/s</input_port>"),
            std::string::npos)
      << custom;
  EXPECT_NE(custom.find("<output_port name=\"reached\" type=\"int\"/>"), std::string::npos);
  // The model is itself a valid document.
  EXPECT_NO_THROW(ParseDocument(all));
}

TEST(BtXml, TreeXmlCarriesUidsAndSubtreePaths) {
  bt::Factory factory;
  bt::Tree tree = ParseTree(R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main"><Sequence><SubTree ID="Sub" x="{y}"/><Sleep msec="5" _skipIf="false"/></Sequence></BehaviorTree>
  <BehaviorTree ID="Sub"><AlwaysSuccess/></BehaviorTree></root>)",
                            factory);
  const std::string xml = WriteTreeToXml(tree);
  EXPECT_NE(xml.find("<BehaviorTree ID=\"Main\" _fullpath=\"\">"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<SubTree ID=\"Sub\" _fullpath=\"Sub::2\" _uid=\"2\" x=\"{y}\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<BehaviorTree ID=\"Sub\" _fullpath=\"Sub::2\">"), std::string::npos);
  EXPECT_NE(xml.find("<Sleep name=\"Sleep\" _uid=\"4\" msec=\"5\" _skipIf=\"false\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<TreeNodesModel>"), std::string::npos);
}

}  // namespace
}  // namespace marionette::bt_xml
