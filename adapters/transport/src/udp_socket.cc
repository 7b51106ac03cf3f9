#include "marionette/transport/udp_socket.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace marionette {
namespace {

std::uint32_t ParseAddress(const std::string& host, const std::string& what) {
  const std::string numeric = host == "localhost" ? "127.0.0.1" : host;
  in_addr parsed{};
  if (inet_pton(AF_INET, numeric.c_str(), &parsed) != 1)
    throw std::invalid_argument(what + ": '" + host + "' is not an IPv4 address (or localhost)");
  return parsed.s_addr;
}

}  // namespace

std::string UdpEndpoint::ToString() const {
  char text[INET_ADDRSTRLEN] = {};
  in_addr in{};
  in.s_addr = address;
  inet_ntop(AF_INET, &in, text, sizeof text);
  return std::string(text) + ":" + std::to_string(port);
}

UdpEndpoint ParseUdpEndpoint(const std::string& text, const std::string& what) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0)
    throw std::invalid_argument(what + " '" + text + "': expected HOST:PORT (e.g. 127.0.0.1:7400)");
  const std::string port_text = text.substr(colon + 1);
  char* end = nullptr;
  const long port = std::strtol(port_text.c_str(), &end, 10);
  if (port_text.empty() || *end != '\0' || port < 1 || port > 65535)
    throw std::invalid_argument(what + " '" + text + "': the port must be 1..65535");
  return {ParseAddress(text.substr(0, colon), what + " '" + text + "'"), static_cast<std::uint16_t>(port)};
}

UdpSocket::UdpSocket(const std::string& bind_address, int port, const std::string& what) {
  const std::string where = what + " " + bind_address + ":" + std::to_string(port);
  if (port < 0 || port > 65535)
    throw std::invalid_argument(where + ": port " + std::to_string(port) + " is out of range, expected 0 (ephemeral) to 65535");
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_port = htons(static_cast<std::uint16_t>(port));
  local.sin_addr.s_addr = ParseAddress(bind_address, where);
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw std::invalid_argument(where + ": cannot create a socket (" + std::strerror(errno) + ")");
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    const int error = errno;
    ::close(fd_);
    throw std::invalid_argument(where + ": cannot bind (" + std::strerror(error) + ")");
  }
  sockaddr_in bound{};
  socklen_t length = sizeof bound;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &length);
  port_ = ntohs(bound.sin_port);
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

bool UdpSocket::SendTo(const UdpEndpoint& to, const char* data, std::size_t length) {
  sockaddr_in peer{};
  peer.sin_family = AF_INET;
  peer.sin_port = htons(to.port);
  peer.sin_addr.s_addr = to.address;
  const ssize_t sent =
      ::sendto(fd_, data, length, MSG_DONTWAIT | MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&peer), sizeof peer);
  if (sent == static_cast<ssize_t>(length)) return true;
  last_error_ = sent < 0 ? std::strerror(errno) : "datagram sent only in part";
  return false;
}

bool UdpSocket::Receive(char* buffer, std::size_t capacity, std::size_t* length_out, UdpEndpoint* from) {
  sockaddr_in peer{};
  socklen_t length = sizeof peer;
  ssize_t n = -1;
  do {
    n = ::recvfrom(fd_, buffer, capacity, MSG_DONTWAIT | MSG_TRUNC, reinterpret_cast<sockaddr*>(&peer), &length);
  } while (n < 0 && errno == EINTR);
  if (n < 0) return false;  // EAGAIN: nothing queued; other errors: try again next time
  if (from) *from = {peer.sin_addr.s_addr, ntohs(peer.sin_port)};
  *length_out = static_cast<std::size_t>(n);
  return true;
}

}  // namespace marionette
