#include "marionette/operator_input/udp_pose_source.h"

#include <algorithm>
#include <stdexcept>

#include "marionette/operator_input/csv_pose_source.h"
#include "marionette/transport/udp_socket.h"
#include "operator_csv_row.h"

namespace marionette {
namespace {

// Larger than any IPv4 UDP payload (65507 bytes), so MSG_TRUNC only flags the impossible.
constexpr std::size_t kReceiveBufferBytes = 65536;

std::string Endpoint(const std::string& address, int port) {
  return address + ":" + std::to_string(port);
}

}  // namespace

UdpPoseSource::UdpPoseSource(const UdpPoseSourceParams& params)
    : params_(params), buffer_(kReceiveBufferBytes) {
  const std::string where = "UDP pose source " + Endpoint(params_.bind_address, params_.port);
  if (params_.max_datagrams_per_poll < 1) {
    throw std::invalid_argument(where + ": max_datagrams_per_poll is " +
                                std::to_string(params_.max_datagrams_per_poll) + ", expected >= 1");
  }
  // The socket checks the address and the port (0 = ephemeral .. 65535), naming the source.
  socket_ = std::make_unique<UdpSocket>(params_.bind_address, params_.port, "UDP pose source");
  bound_port_ = socket_->port();
}

UdpPoseSource::~UdpPoseSource() { Close(); }

void UdpPoseSource::Close() { socket_.reset(); }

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
  if (!socket_) return false;
  for (int received = 0; received < params_.max_datagrams_per_poll; ++received) {
    // Next queued datagram, if any (never waits).
    std::size_t size = 0;
    UdpEndpoint from;
    if (!socket_->Receive(buffer_.data(), buffer_.size(), &size, &from)) break;
    ++datagrams_received_;
    Sender& sender = FindSender(from.address, from.port);
    sender.last_heard = datagrams_received_;
    if (size > buffer_.size()) {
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
  rejection_log_.push_back("udp " + UdpEndpoint{sender.address, sender.port}.ToString() + " datagram " +
                           std::to_string(datagrams_received_) + " line " + std::to_string(line) +
                           ": " + reason);
}

UdpPoseSender::UdpPoseSender(const std::string& address, int port) {
  if (port < 1 || port > 65535) {
    throw std::invalid_argument("UDP pose sender " + Endpoint(address, port) + ": port " +
                                std::to_string(port) + " is out of range, expected 1 to 65535");
  }
  const UdpEndpoint to = ParseUdpEndpoint(Endpoint(address, port), "UDP pose sender");
  address_ = to.address;
  port_ = to.port;
  socket_ = std::make_unique<UdpSocket>("0.0.0.0", 0, "UDP pose sender");
}

UdpPoseSender::~UdpPoseSender() = default;

bool UdpPoseSender::Send(std::string_view datagram) {
  if (socket_->SendTo(UdpEndpoint{address_, port_}, datagram.data(), datagram.size())) return true;
  last_error_ = socket_->last_error();
  return false;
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
