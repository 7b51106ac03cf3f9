#include "marionette/operator_input/udp_pose_source.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "marionette/operator_input/csv_pose_source.h"
#include "operator_csv_row.h"

namespace marionette {
namespace {

// Larger than any IPv4 UDP payload (65507 bytes), so MSG_TRUNC only flags the impossible.
constexpr std::size_t kReceiveBufferBytes = 65536;

std::string Endpoint(const std::string& address, int port) {
  return address + ":" + std::to_string(port);
}

// IPv4 address in network byte order; "localhost" is 127.0.0.1.
std::uint32_t ParseIpv4(const std::string& address, int port, const char* what) {
  const std::string numeric = address == "localhost" ? "127.0.0.1" : address;
  in_addr parsed{};
  if (inet_pton(AF_INET, numeric.c_str(), &parsed) != 1) {
    throw std::invalid_argument(std::string(what) + " " + Endpoint(address, port) + ": '" +
                                address + "' is not an IPv4 address, expected e.g. 127.0.0.1");
  }
  return parsed.s_addr;
}

std::string SenderName(std::uint32_t address, std::uint16_t port) {
  in_addr in{};
  in.s_addr = address;
  char text[INET_ADDRSTRLEN] = "?";
  inet_ntop(AF_INET, &in, text, sizeof(text));
  return std::string(text) + ":" + std::to_string(ntohs(port));
}

}  // namespace

UdpPoseSource::UdpPoseSource(const UdpPoseSourceParams& params)
    : params_(params), buffer_(kReceiveBufferBytes) {
  const std::string where = "UDP pose source " + Endpoint(params_.bind_address, params_.port);
  if (params_.port < 0 || params_.port > 65535) {
    throw std::invalid_argument(where + ": port " + std::to_string(params_.port) +
                                " is out of range, expected 0 (ephemeral) to 65535");
  }
  if (params_.max_datagrams_per_poll < 1) {
    throw std::invalid_argument(where + ": max_datagrams_per_poll is " +
                                std::to_string(params_.max_datagrams_per_poll) + ", expected >= 1");
  }
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_port = htons(static_cast<std::uint16_t>(params_.port));
  local.sin_addr.s_addr = ParseIpv4(params_.bind_address, params_.port, "UDP pose source");

  // Non-blocking datagram socket bound to the requested address.
  socket_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (socket_ < 0) throw std::invalid_argument(where + ": cannot create a socket (" + std::strerror(errno) + ")");
  if (::bind(socket_, reinterpret_cast<const sockaddr*>(&local), sizeof(local)) != 0) {
    const int error = errno;
    Close();
    throw std::invalid_argument(where + ": cannot bind (" + std::strerror(error) + ")");
  }
  sockaddr_in bound{};
  socklen_t length = sizeof(bound);
  if (::getsockname(socket_, reinterpret_cast<sockaddr*>(&bound), &length) != 0) {
    const int error = errno;
    Close();
    throw std::invalid_argument(where + ": cannot read the bound port (" + std::strerror(error) + ")");
  }
  bound_port_ = ntohs(bound.sin_port);
}

UdpPoseSource::~UdpPoseSource() { Close(); }

void UdpPoseSource::Close() {
  if (socket_ >= 0) ::close(socket_);
  socket_ = -1;
}

void UdpPoseSource::ResetClockOffsets() {
  for (Sender& sender : senders_) sender = Sender{};
}

UdpPoseSource::Sender& UdpPoseSource::FindSender(std::uint32_t address, std::uint16_t port) {
  // A known sender, else a free slot, else the least recently heard one.
  Sender* slot = nullptr;
  for (Sender& sender : senders_) {
    if (sender.in_use && sender.address == address && sender.port == port) return sender;
    if (slot == nullptr || (slot->in_use && (!sender.in_use || sender.last_heard < slot->last_heard)))
      slot = &sender;
  }
  *slot = Sender{};
  slot->in_use = true;
  slot->address = address;
  slot->port = port;
  return *slot;
}

bool UdpPoseSource::Poll(double now, std::vector<WristPoseSample>* samples,
                         std::vector<OperatorEvent>* events) {
  if (socket_ < 0) return false;
  for (int received = 0; received < params_.max_datagrams_per_poll; ++received) {
    // Next queued datagram, if any (never waits).
    sockaddr_in from{};
    socklen_t from_length = sizeof(from);
    const ssize_t size = ::recvfrom(socket_, buffer_.data(), buffer_.size(), MSG_DONTWAIT | MSG_TRUNC,
                                    reinterpret_cast<sockaddr*>(&from), &from_length);
    if (size < 0) {
      if (errno == EINTR) continue;
      break;  // EAGAIN: nothing queued; other errors: try again next Poll
    }
    ++datagrams_received_;
    Sender& sender = FindSender(from.sin_addr.s_addr, from.sin_port);
    sender.last_heard = datagrams_received_;
    if (static_cast<std::size_t>(size) > buffer_.size()) {
      Reject(sender, 0, "datagram of " + std::to_string(size) + " bytes exceeds the " +
                            std::to_string(buffer_.size()) + "-byte buffer");
      continue;
    }
    HandleDatagram(std::string_view(buffer_.data(), static_cast<std::size_t>(size)), now, &sender,
                   samples, events);
  }
  return true;
}

void UdpPoseSource::HandleDatagram(std::string_view datagram, double now, Sender* sender,
                                   std::vector<WristPoseSample>* samples,
                                   std::vector<OperatorEvent>* events) {
  operator_csv::ParsedRow row;
  std::string reason;
  int line_number = 0;
  std::size_t begin = 0;
  while (begin < datagram.size()) {
    const std::size_t end = std::min(datagram.find('\n', begin), datagram.size());
    const std::string_view line = datagram.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;

    const operator_csv::RowKind kind =
        operator_csv::ParseRow(line, /*require_time=*/false, /*skip_header=*/true, &row, &reason);
    if (kind == operator_csv::RowKind::kSkip) continue;
    if (kind == operator_csv::RowKind::kRejected) {
      Reject(*sender, line_number, reason);
      continue;
    }

    // Sender time onto the controller's clock (see the header comment).
    double t = now;
    if (row.has_time) {
      const double t_sender = kind == operator_csv::RowKind::kSample ? row.sample.t : row.event.t;
      if (!sender->has_offset) {
        sender->has_offset = true;
        sender->offset = now - t_sender;
      } else if (t_sender < sender->last_t) {
        Reject(*sender, line_number,
               "t = " + operator_csv::NumberText(t_sender) + " goes back in time (previous row t = " +
                   operator_csv::NumberText(sender->last_t) + "), expected non-decreasing times");
        continue;
      }
      sender->last_t = t_sender;
      t = std::min(t_sender + sender->offset, now);
    }
    if (kind == operator_csv::RowKind::kSample) {
      row.sample.t = t;
      samples->push_back(row.sample);
    } else {
      row.event.t = t;
      events->push_back(row.event);
    }
  }
}

void UdpPoseSource::Reject(const Sender& sender, int line, const std::string& reason) {
  ++rejected_;
  if (rejection_log_.size() >= kMaxLoggedRejections) return;
  rejection_log_.push_back("udp " + SenderName(sender.address, sender.port) + " datagram " +
                           std::to_string(datagrams_received_) + " line " + std::to_string(line) +
                           ": " + reason);
}

UdpPoseSender::UdpPoseSender(const std::string& address, int port) {
  if (port < 1 || port > 65535) {
    throw std::invalid_argument("UDP pose sender " + Endpoint(address, port) + ": port " +
                                std::to_string(port) + " is out of range, expected 1 to 65535");
  }
  address_ = ParseIpv4(address, port, "UDP pose sender");
  port_ = htons(static_cast<std::uint16_t>(port));
  socket_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (socket_ < 0) {
    throw std::invalid_argument("UDP pose sender " + Endpoint(address, port) +
                                ": cannot create a socket (" + std::strerror(errno) + ")");
  }
}

UdpPoseSender::~UdpPoseSender() {
  if (socket_ >= 0) ::close(socket_);
}

bool UdpPoseSender::Send(std::string_view datagram) {
  sockaddr_in destination{};
  destination.sin_family = AF_INET;
  destination.sin_port = port_;
  destination.sin_addr.s_addr = address_;
  const ssize_t sent = ::sendto(socket_, datagram.data(), datagram.size(), 0,
                                reinterpret_cast<const sockaddr*>(&destination), sizeof(destination));
  if (sent < 0 || static_cast<std::size_t>(sent) != datagram.size()) {
    last_error_ = sent < 0 ? std::strerror(errno) : "datagram sent only in part";
    return false;
  }
  return true;
}

bool UdpPoseSender::SendSample(const WristPoseSample& sample) {
  row_.clear();
  operator_csv::AppendSampleRow(sample, "UdpPoseSender::SendSample", &row_);
  return Send(row_);
}

bool UdpPoseSender::SendEvent(const OperatorEvent& event) {
  row_.clear();
  operator_csv::AppendEventRow(event, "UdpPoseSender::SendEvent", &row_);
  return Send(row_);
}

bool UdpPoseSender::SendRows(const std::vector<WristPoseSample>& samples,
                             const std::vector<OperatorEvent>& events, std::size_t max_datagram_bytes) {
  const std::string text = FormatOperatorCsv(samples, events);
  // Pack whole rows (after the header line) into datagrams.
  std::size_t begin = text.find('\n') + 1;
  std::size_t packet_begin = begin;
  bool ok = true;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin) + 1;  // every row ends with '\n'
    if (end - packet_begin > max_datagram_bytes && begin > packet_begin) {
      ok = Send(std::string_view(text).substr(packet_begin, begin - packet_begin)) && ok;
      packet_begin = begin;
    }
    begin = end;
  }
  if (begin > packet_begin) ok = Send(std::string_view(text).substr(packet_begin, begin - packet_begin)) && ok;
  return ok;
}

bool ParseAddressPort(std::string_view text, std::string* address, int* port) {
  const std::size_t colon = text.rfind(':');
  const std::string digits(colon == std::string_view::npos ? text : text.substr(colon + 1));
  if (digits.empty() || digits.size() > 5 || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  const int value = std::stoi(digits);
  if (value < 1 || value > 65535) return false;
  *port = value;
  *address = colon == std::string_view::npos ? std::string() : std::string(text.substr(0, colon));
  return true;
}

}  // namespace marionette
