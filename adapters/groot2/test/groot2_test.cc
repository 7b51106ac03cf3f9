// A protocol-level Groot2 client (ZeroMQ REQ over loopback) against Groot2Publisher, and the
// .btlog transition log: written during a run, read back and replayed.

#include <gtest/gtest.h>

#include <zmq.hpp>
#include <zmq_addon.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "marionette/bt_xml/bt_xml.h"
#include "marionette/groot2/bt_json.h"
#include "marionette/groot2/groot2_publisher.h"
#include "marionette/groot2/transition_log.h"

namespace marionette::groot2 {
namespace {

constexpr const char* kTreeXml = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="x := 41; name := 'robot'"/>
      <SubTree ID="Sub" value="{x}"/>
      <Sleep msec="100"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub"><Script code="value += 1; local := 2.5"/></BehaviorTree>
</root>)";

struct Fixture {
  bt::Factory factory;
  bt::ManualClock clock;
  bt::Tree tree;
  std::unique_ptr<Groot2Publisher> publisher;
  unsigned port = 0;
  zmq::context_t context;
  zmq::socket_t client{context, zmq::socket_type::req};

  Fixture() : tree(Build()) {
    // Find two free loopback ports.
    for (unsigned candidate = 47470; candidate < 47570 && !publisher; candidate += 2) {
      try {
        publisher = std::make_unique<Groot2Publisher>(tree, candidate);
        port = candidate;
      } catch (const std::invalid_argument&) {
      }
    }
    client.set(zmq::sockopt::rcvtimeo, 3000);
    client.set(zmq::sockopt::linger, 0);
    client.connect("tcp://127.0.0.1:" + std::to_string(port));
  }
  bt::Tree Build() {
    bt::TreeOptions options;
    options.clock = &clock;
    return bt_xml::ParseTree(kTreeXml, factory, options);
  }
  // Sends [header, extra...], returns the reply parts.
  std::vector<std::string> Request(char type, std::vector<std::string> extra = {}, uint32_t id = 1234) {
    std::string header(6, '\0');
    header[0] = 2;
    header[1] = type;
    std::memcpy(&header[2], &id, 4);
    zmq::multipart_t msg;
    msg.addstr(header);
    for (const std::string& e : extra) msg.addstr(e);
    msg.send(client);
    zmq::multipart_t reply;
    EXPECT_TRUE(reply.recv(client));
    std::vector<std::string> parts;
    for (auto& part : reply) parts.push_back(part.to_string());
    return parts;
  }
};

TEST(Groot2Publisher, AnswersFullTreeStatusAndBlackboardRequests) {
  Fixture f;
  ASSERT_NE(f.publisher, nullptr);
  // Full tree: reply header echoes protocol, type and id, plus a 16-byte tree UUID.
  const std::vector<std::string> tree = f.Request('T', {}, 0xABCD1234);
  ASSERT_EQ(tree.size(), 2u);
  ASSERT_EQ(tree[0].size(), 22u);
  EXPECT_EQ(tree[0][0], 2);
  EXPECT_EQ(tree[0][1], 'T');
  uint32_t id = 0;
  std::memcpy(&id, &tree[0][2], 4);
  EXPECT_EQ(id, 0xABCD1234u);
  EXPECT_NE(tree[1].find("<SubTree ID=\"Sub\" _fullpath=\"Sub::3\" _uid=\"3\""), std::string::npos) << tree[1];
  EXPECT_NE(tree[1].find("<Sleep name=\"Sleep\" _uid=\"5\""), std::string::npos);

  // Status: 3 bytes per node, uid then status; after one tick the Sleep is RUNNING.
  EXPECT_EQ(f.tree.TickOnce(), bt::NodeStatus::kRunning);
  const std::vector<std::string> status = f.Request('S');
  ASSERT_EQ(status.size(), 2u);
  ASSERT_EQ(status[1].size(), 3u * f.tree.nodes().size());
  std::map<uint16_t, int> by_uid;
  for (std::size_t i = 0; i < status[1].size(); i += 3) {
    uint16_t uid = 0;
    std::memcpy(&uid, &status[1][i], 2);
    by_uid[uid] = status[1][i + 2];
  }
  EXPECT_EQ(by_uid.at(1), 1);   // Sequence RUNNING
  EXPECT_EQ(by_uid.at(2), 2);   // Script SUCCESS (reset when the Sequence completes)
  EXPECT_EQ(by_uid.at(4), 12);  // Script in the SubTree: IDLE after SUCCESS
  EXPECT_EQ(by_uid.at(5), 1);   // Sleep RUNNING

  // Blackboards by subtree name, msgpack-encoded.
  const std::vector<std::string> bb = f.Request('B', {"Main;Sub::3"});
  ASSERT_EQ(bb.size(), 2u);
  const nlohmann::json j = nlohmann::json::from_msgpack(bb[1]);
  EXPECT_EQ(j["Main"]["x"], 42);
  EXPECT_EQ(j["Main"]["name"], "robot");
  EXPECT_EQ(j["Sub::3"]["local"], 2.5);
}

TEST(Groot2Publisher, RecordsTransitionsAndRejectsUnknownRequests) {
  Fixture f;
  ASSERT_NE(f.publisher, nullptr);
  const std::vector<std::string> start = f.Request('r', {"start"});
  ASSERT_EQ(start.size(), 2u);
  EXPECT_GT(std::stoll(start[1]), 0);
  f.tree.TickOnce();
  const std::vector<std::string> transitions = f.Request('t');
  ASSERT_EQ(transitions.size(), 2u);
  ASSERT_GT(transitions[1].size(), 0u);
  EXPECT_EQ(transitions[1].size() % 9, 0u);
  uint16_t first_uid = 0;
  std::memcpy(&first_uid, &transitions[1][6], 2);
  EXPECT_EQ(first_uid, 1);                   // the root goes RUNNING first
  EXPECT_EQ(transitions[1][8], 1);
  EXPECT_EQ(f.Request('t')[1].size(), 0u);  // taken
  f.Request('r', {"stop"});
  EXPECT_EQ(f.Request('D')[1], "[]");
  EXPECT_EQ(f.Request('A').size(), 1u);
  EXPECT_EQ(f.Request('I', {"{}"})[0], "error");
  EXPECT_EQ(f.Request('?')[0], "error");
  EXPECT_GE(f.publisher->requests_served(), 7u);
}

TEST(TransitionLog, WritesAReplayableBtlog) {
  bt::Factory factory;
  bt::ManualClock clock;
  bt::TreeOptions options;
  options.clock = &clock;
  bt::Tree tree = bt_xml::ParseTree(kTreeXml, factory, options);
  const auto path = std::filesystem::temp_directory_path() / "marionette_groot2_test.btlog";
  {
    TransitionLogWriter writer(tree, path);
    bt::NodeStatus s = bt::NodeStatus::kRunning;
    while (s == bt::NodeStatus::kRunning) {
      s = tree.TickOnce();
      clock.Advance(std::chrono::milliseconds(10));
    }
    EXPECT_EQ(s, bt::NodeStatus::kSuccess);
    EXPECT_GT(writer.transitions_written(), 0u);
  }
  std::ifstream raw(path, std::ios::binary);
  std::string magic(18, '\0');
  raw.read(magic.data(), 18);
  EXPECT_EQ(magic, "BTCPP4-FileLogger2");
  EXPECT_EQ(raw.get(), 1);

  const TransitionLog log = ReadTransitionLog(path);
  EXPECT_EQ(log.tree_xml, bt_xml::WriteTreeToXml(tree));
  ASSERT_FALSE(log.transitions.empty());
  EXPECT_EQ(log.transitions.front().uid, 1);
  EXPECT_EQ(log.transitions.front().status, bt::NodeStatus::kRunning);
  EXPECT_EQ(log.transitions.back().time_us, 100000u);  // the Sleep ends at t = 100 ms
  // Replay: at 50 ms the Sleep (uid 5) is running; at the end everything is IDLE again.
  std::map<uint16_t, bt::NodeStatus> mid, end;
  for (const auto& [uid, s] : StatusesAt(log, 50000)) mid[uid] = s;
  for (const auto& [uid, s] : StatusesAt(log, 1000000)) end[uid] = s;
  EXPECT_EQ(mid.at(5), bt::NodeStatus::kRunning);
  EXPECT_EQ(end.at(1), bt::NodeStatus::kIdle);

  std::ofstream(path, std::ios::binary) << "garbage";
  EXPECT_THROW(ReadTransitionLog(path), std::invalid_argument);
  EXPECT_THROW(TransitionLogWriter(tree, std::filesystem::temp_directory_path() / "x.txt"), std::invalid_argument);
}

TEST(BtJson, ValuesKeepTheirJsonType) {
  EXPECT_EQ(ValueToJson(bt::Value(3)), 3);
  EXPECT_TRUE(ValueToJson(bt::Value(true)).is_boolean());
  EXPECT_TRUE(ValueToJson(bt::Value(2.5)).is_number_float());
  EXPECT_EQ(ValueToJson(bt::Value(std::string("3"))), "3");
  EXPECT_TRUE(ValueToJson(bt::Value()).is_null());
  EXPECT_EQ(ValueToJson(bt::Value(std::vector<double>{1, 2})), nlohmann::json({1.0, 2.0}));
  EXPECT_EQ(ValueToJson(bt::Value(Eigen::Vector3d(1, 2, 3))), nlohmann::json({1.0, 2.0, 3.0}));
}

}  // namespace
}  // namespace marionette::groot2
