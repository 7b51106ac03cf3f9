#pragma once
// Live monitoring of a behavior tree from Groot2, speaking its ZeroMQ protocol (protocol 2 of
// BehaviorTree.CPP's groot2_protocol.h): a REP server on `port` answers multipart requests
// whose first part is a 6-byte header [protocol=2][type][uint32 id]; the reply starts with the
// same header plus a 16-byte tree UUID, then:
//   'T' full tree  the tree XML with _uid attributes and the TreeNodesModel
//   'S' status     3 bytes per node: uint16 uid, uint8 status (10+s: IDLE after s)
//   'B' blackboard second request part "name;name" (subtree instance names, the main tree
//                  by its ID): msgpack of {name: {key: value}}
//   'r' recording  second part "start" (reply: now in us) or "stop"
//   't' transitions 9 bytes per recorded transition (uint48 us, uint16 uid, uint8 status)
//   'D' hooks dump "[]";  'A' / 'X' remove / disable all hooks: header only.
// Breakpoints ('I' 'R' 'U') are not supported: the reply is ["error", reason].
// A PUB socket is bound on port + 1, as Groot2 expects. The server runs in its own thread;
// it locks the tree's mutex while reading blackboards.

#include <memory>
#include <string>

#include "marionette/core/bt/tree.h"

namespace marionette::groot2 {

class Groot2Publisher {
 public:
  // Binds tcp://interface:port and port+1. Throws std::invalid_argument when it cannot bind.
  Groot2Publisher(bt::Tree& tree, unsigned port, const std::string& interface = "127.0.0.1");
  ~Groot2Publisher();
  Groot2Publisher(const Groot2Publisher&) = delete;
  Groot2Publisher& operator=(const Groot2Publisher&) = delete;

  // Number of requests answered so far.
  std::size_t requests_served() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace marionette::groot2
