#pragma once
// A non-blocking IPv4 UDP socket (POSIX) for the live links (the TPO operator's stream, the
// haptics boards): bind, send to an endpoint, receive what is queued. Never blocks; errors at
// construction throw std::invalid_argument naming `what` and the address.

#include <cstddef>
#include <cstdint>
#include <string>

namespace marionette {

struct UdpEndpoint {
  std::uint32_t address = 0;  // network byte order
  std::uint16_t port = 0;     // host byte order
  bool operator==(const UdpEndpoint& o) const { return address == o.address && port == o.port; }
  std::string ToString() const;
};

// "HOST:PORT" with HOST an IPv4 address or "localhost"; throws std::invalid_argument naming
// `what` and the text.
UdpEndpoint ParseUdpEndpoint(const std::string& text, const std::string& what);

class UdpSocket {
 public:
  // Binds `bind_address` ("127.0.0.1", "0.0.0.0", "localhost") : `port` (0 = ephemeral);
  // errors read "WHAT ADDRESS:PORT: ...".
  UdpSocket(const std::string& bind_address, int port, const std::string& what = "UDP");
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  int port() const { return port_; }
  // Returns false if the datagram could not be queued whole (the peer is absent: never an
  // error); last_error() then says why.
  bool SendTo(const UdpEndpoint& to, const char* data, std::size_t length);
  const char* last_error() const { return last_error_; }
  // One queued datagram into `buffer`: false when none is queued; `length` is its full length
  // (> capacity: it was truncated, the caller drops it; 0: an empty datagram).
  bool Receive(char* buffer, std::size_t capacity, std::size_t* length, UdpEndpoint* from);

 private:
  int fd_ = -1;
  int port_ = 0;
  const char* last_error_ = "";
};

}  // namespace marionette
