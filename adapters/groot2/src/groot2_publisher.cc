#include "marionette/groot2/groot2_publisher.h"

#include <zmq.hpp>
#include <zmq_addon.hpp>

#include <atomic>
#include <chrono>
#include <cstring>
#include <deque>
#include <map>
#include <mutex>
#include <random>
#include <stdexcept>
#include <thread>
#include <unordered_map>

#include "marionette/bt_xml/bt_xml.h"
#include "marionette/groot2/bt_json.h"

namespace marionette::groot2 {
namespace {

constexpr uint8_t kProtocolId = 2;
constexpr std::size_t kRequestHeaderSize = 6;

struct RecordedTransition {
  uint64_t time_us;
  uint16_t uid;
  uint8_t status;
};

std::array<char, 16> RandomUuid() {
  std::random_device rd;
  std::mt19937 gen(rd());
  std::uniform_int_distribution<uint32_t> dist;
  std::array<char, 16> out{};
  for (int i = 0; i < 16; i += 4) {
    const uint32_t v = dist(gen);
    std::memcpy(out.data() + i, &v, 4);
  }
  out[8] = static_cast<char>((out[8] & 0xBF) | 0x80);  // variant 10xxxxxx
  out[6] = static_cast<char>((out[6] & 0x4F) | 0x40);  // version 4
  return out;
}

}  // namespace

struct Groot2Publisher::Impl {
  bt::Tree& tree;
  std::string tree_xml;
  std::mutex status_mutex;
  std::string status_buffer;                      // 3 bytes per node
  std::unordered_map<uint16_t, std::size_t> status_offset;  // uid -> offset of its status byte
  bool recording = false;
  std::chrono::microseconds recording_start{0};
  std::deque<RecordedTransition> transitions;
  std::map<std::string, std::shared_ptr<bt::Blackboard>> blackboards;  // by subtree instance name
  std::array<char, 16> uuid = RandomUuid();
  zmq::context_t context;
  zmq::socket_t server{context, zmq::socket_type::rep};
  zmq::socket_t publisher{context, zmq::socket_type::pub};
  std::atomic<bool> active{true};
  std::atomic<std::size_t> served{0};
  std::thread thread;
  int observer = 0;

  explicit Impl(bt::Tree& t) : tree(t) {}

  void OnStatus(std::chrono::nanoseconds time, const bt::TreeNode& node, bt::NodeStatus previous,
                bt::NodeStatus next) {
    const std::lock_guard<std::mutex> lock(status_mutex);
    const auto it = status_offset.find(node.uid());
    if (it == status_offset.end()) return;
    status_buffer[it->second] = static_cast<char>(next == bt::NodeStatus::kIdle ? 10 + static_cast<int>(previous)
                                                                                : static_cast<int>(next));
    if (recording) {
      const auto us = std::chrono::duration_cast<std::chrono::microseconds>(time) - recording_start;
      transitions.push_back({static_cast<uint64_t>(std::max<int64_t>(us.count(), 0)), node.uid(),
                             static_cast<uint8_t>(next)});
      while (transitions.size() > 1000) transitions.pop_front();
    }
  }

  std::string BlackboardDump(const std::string& names) {
    nlohmann::json json = nlohmann::json::object();
    const std::lock_guard<std::mutex> tree_lock(tree.mutex());
    for (std::string_view name : bt::SplitString(names, ';')) {
      const auto it = blackboards.find(std::string(name));
      if (it != blackboards.end()) json[std::string(name)] = BlackboardToJson(*it->second);
    }
    const std::vector<uint8_t> packed = nlohmann::json::to_msgpack(json);
    return std::string(packed.begin(), packed.end());
  }

  void SendError(const std::string& message) {
    zmq::multipart_t reply;
    reply.addstr("error");
    reply.addstr(message);
    try {
      reply.send(server);
    } catch (const zmq::error_t&) {
    }
  }

  void Serve() {
    while (active) {
      zmq::multipart_t request;
      try {
        if (!request.recv(server) || request.empty()) continue;
      } catch (const zmq::error_t&) {
        break;
      }
      ++served;
      const std::string head = request[0].to_string();
      if (head.size() != kRequestHeaderSize) {
        SendError("wrong request header");
        continue;
      }
      const char type = head[1];
      std::string reply_head = head;
      reply_head[0] = static_cast<char>(kProtocolId);
      reply_head.append(uuid.data(), uuid.size());
      zmq::multipart_t reply;
      reply.addstr(reply_head);
      try {
        switch (type) {
          case 'T': reply.addstr(tree_xml); break;
          case 'S': {
            const std::lock_guard<std::mutex> lock(status_mutex);
            reply.addstr(status_buffer);
            break;
          }
          case 'B':
            if (request.size() != 2) {
              SendError("must be 2 parts message");
              continue;
            }
            reply.addstr(BlackboardDump(request[1].to_string()));
            break;
          case 'r': {
            if (request.size() != 2) {
              SendError("must be 2 parts message");
              continue;
            }
            const std::string command = request[1].to_string();
            const std::lock_guard<std::mutex> lock(status_mutex);
            if (command == "start") {
              recording = true;
              recording_start = std::chrono::duration_cast<std::chrono::microseconds>(tree.clock().Now());
              transitions.clear();
              const auto now = std::chrono::duration_cast<std::chrono::microseconds>(
                  std::chrono::system_clock::now().time_since_epoch());
              reply.addstr(std::to_string(now.count()));
            } else if (command == "stop") {
              recording = false;
            }
            break;
          }
          case 't': {
            std::deque<RecordedTransition> taken;
            {
              const std::lock_guard<std::mutex> lock(status_mutex);
              std::swap(taken, transitions);
            }
            std::string out;
            out.reserve(taken.size() * 9);
            for (const RecordedTransition& t : taken) {
              char record[9];
              for (int i = 0; i < 6; ++i) record[i] = static_cast<char>((t.time_us >> (8 * i)) & 0xFF);
              record[6] = static_cast<char>(t.uid & 0xFF);
              record[7] = static_cast<char>(t.uid >> 8);
              record[8] = static_cast<char>(t.status);
              out.append(record, 9);
            }
            reply.addstr(out);
            break;
          }
          case 'D': reply.addstr("[]"); break;
          case 'A':
          case 'X': break;
          case 'I':
          case 'R':
          case 'U':
            SendError("breakpoints are not supported by this executor");
            continue;
          default:
            SendError("Request not recognized");
            continue;
        }
      } catch (const std::exception& e) {
        SendError(e.what());
        continue;
      }
      try {
        reply.send(server);
      } catch (const zmq::error_t&) {
        break;
      }
    }
  }
};

Groot2Publisher::Groot2Publisher(bt::Tree& tree, unsigned port, const std::string& interface)
    : impl_(std::make_unique<Impl>(tree)) {
  Impl& p = *impl_;
  p.tree_xml = bt_xml::WriteTreeToXml(tree, true, true);
  std::size_t offset = 0;
  for (const auto& subtree : tree.subtrees()) {
    p.blackboards[subtree->instance_name.empty() ? subtree->tree_id : subtree->instance_name] = subtree->blackboard;
    for (const bt::TreeNode* node : subtree->nodes) {
      const uint16_t uid = node->uid();
      p.status_buffer.push_back(static_cast<char>(uid & 0xFF));
      p.status_buffer.push_back(static_cast<char>(uid >> 8));
      p.status_buffer.push_back(static_cast<char>(node->status()));
      p.status_offset[uid] = offset + 2;
      offset += 3;
    }
  }
  try {
    p.server.set(zmq::sockopt::linger, 0);
    p.publisher.set(zmq::sockopt::linger, 0);
    p.server.set(zmq::sockopt::rcvtimeo, 100);
    p.server.set(zmq::sockopt::sndtimeo, 1000);
    p.publisher.set(zmq::sockopt::sndtimeo, 1000);
    p.server.bind("tcp://" + interface + ":" + std::to_string(port));
    p.publisher.bind("tcp://" + interface + ":" + std::to_string(port + 1));
  } catch (const zmq::error_t& e) {
    throw std::invalid_argument("Groot2 monitor: cannot bind tcp://" + interface + ":" + std::to_string(port) +
                                " and port " + std::to_string(port + 1) + ": " + e.what());
  }
  p.observer = tree.AddStatusObserver([&p](std::chrono::nanoseconds t, const bt::TreeNode& node, bt::NodeStatus a,
                                           bt::NodeStatus b) { p.OnStatus(t, node, a, b); });
  p.thread = std::thread([&p] { p.Serve(); });
}

Groot2Publisher::~Groot2Publisher() {
  Impl& p = *impl_;
  p.tree.RemoveStatusObserver(p.observer);
  p.active = false;
  if (p.thread.joinable()) p.thread.join();
  p.server.close();
  p.publisher.close();
}

std::size_t Groot2Publisher::requests_served() const { return impl_->served; }

}  // namespace marionette::groot2
