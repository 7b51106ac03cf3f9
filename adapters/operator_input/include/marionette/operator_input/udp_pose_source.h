#pragma once
// UdpPoseSource: TPO operator input streamed as text over UDP — a phone or VR app, or
// `marionette tpo stream-csv`, sends the rows of the operator CSV format (csv_pose_source.h).
//
// Datagram format: one or more rows of exactly the CSV row format, '\n'-separated (a final
// '\n' is optional, "\r\n" is fine), no header needed:
//
//   0.01,right,0.10,0.00,0.00,0,0,0,1,
//   0.01,right,,,,,,,,activate
//
// Blank lines, '#' comments and a repeated header line are skipped. Each row stands alone: a
// bad row is rejected (counted in rejected_samples(), described in rejection_log() as
// "udp ADDRESS:PORT datagram N line L: reason") and the datagram's other rows still count.
// A datagram too large for the receive buffer counts as one rejected row.
//
// Time: `t` is the sender's clock (seconds). For each sender (source address and port) the
// first row with a time fixes the clock offset  offset = now_at_arrival − t_first; every
// later row from that sender is stamped t_controller = min(t + offset, now), so a datagram
// that arrives faster than the first one is never dated in the future. Row times must be
// non-decreasing per sender; a row going back in time (a reordered datagram) is rejected. A
// row whose `t` is empty is stamped with its arrival time `now`. ResetClockOffsets() forgets
// the offsets (e.g. after the sender restarted its clock). Up to kMaxSenders senders are
// tracked; beyond that the least recently heard one is forgotten. The clocks are assumed to
// run at the same rate: a sender whose clock runs slow drifts into the past (and goes stale in
// TPO) until the offsets are reset.
//
// Poll never blocks: it reads the datagrams already queued (at most
// max_datagrams_per_poll per call) with non-blocking recvfrom. A stream is never exhausted:
// Poll returns true until Close().
//
// Security: the default binds to loopback only; bind to "0.0.0.0" to accept a phone on the
// network (anyone who can reach the port can then move the robot).
//
// Throws (construction): std::invalid_argument naming the address and port when the address
// is not an IPv4 address, the port is out of range, or the socket cannot be bound.
// Real-time: Poll does not throw or block; it allocates only to describe rejected rows and for
// control point names longer than the small-string buffer.

#include <array>
#include <memory>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/core/tpo/operator_input.h"
#include "marionette/core/tpo/pose_source.h"

namespace marionette {

struct UdpPoseSourceParams {
  std::string bind_address = "127.0.0.1";  // IPv4 dotted address, "0.0.0.0" for any, or "localhost"
  int port = 5005;                         // 0: an ephemeral port (see bound_port())
  int max_datagrams_per_poll = 1000;       // bounds the time one Poll may take
};

class UdpSocket;  // marionette/transport/udp_socket.h

class UdpPoseSource final : public PoseSource {
 public:
  static constexpr std::size_t kMaxLoggedRejections = 1000;
  static constexpr int kMaxSenders = 16;

  explicit UdpPoseSource(const UdpPoseSourceParams& params = {});
  ~UdpPoseSource() override;
  UdpPoseSource(const UdpPoseSource&) = delete;
  UdpPoseSource& operator=(const UdpPoseSource&) = delete;

  // Appends every row received since the last call; returns false only after Close().
  bool Poll(double now, std::vector<WristPoseSample>* samples,
            std::vector<OperatorEvent>* events) override;
  long rejected_samples() const override { return rejected_; }
  // The first kMaxLoggedRejections rejected rows, described.
  const std::vector<std::string>& rejection_log() const { return rejection_log_; }

  int bound_port() const { return bound_port_; }
  const std::string& bind_address() const { return params_.bind_address; }
  long datagrams_received() const { return datagrams_received_; }

  void ResetClockOffsets();
  // Closes the socket; Poll then forwards nothing and returns false.
  void Close();
  bool is_open() const { return socket_ != nullptr; }

 private:
  struct Sender {
    std::uint32_t address = 0;  // network byte order
    std::uint16_t port = 0;     // host byte order
    bool in_use = false;
    bool has_offset = false;
    double offset = 0.0;        // controller time − sender time, s
    double last_t = 0.0;        // last accepted sender time, s
    long last_heard = 0;        // datagram count when last heard (least recently heard goes)
  };

  Sender& FindSender(std::uint32_t address, std::uint16_t port);
  void HandleDatagram(std::string_view datagram, double now, Sender* sender,
                      std::vector<WristPoseSample>* samples, std::vector<OperatorEvent>* events);
  void Reject(const Sender& sender, int line, const std::string& reason);

  UdpPoseSourceParams params_;
  std::unique_ptr<UdpSocket> socket_;
  int bound_port_ = 0;
  std::vector<char> buffer_;  // one datagram, allocated up front
  std::array<Sender, kMaxSenders> senders_;
  std::vector<std::string> rejection_log_;
  long rejected_ = 0;
  long datagrams_received_ = 0;
};

// Sends operator rows to a UdpPoseSource (tests, `marionette tpo stream-csv`).
// Throws std::invalid_argument for an address that is not IPv4 (or "localhost") or a port
// out of 1..65535; the Send functions return false when the datagram could not be sent
// (last_error() says why) and throw std::invalid_argument for a sample or event that cannot
// be written (see WriteOperatorCsv).
// Splits "ADDRESS:PORT" or "PORT" (the text after "udp:" in `--operator udp:...`, or
// `--to ADDRESS:PORT`). Returns false, leaving the outputs unchanged, unless PORT is an
// integer 1..65535; `address` is empty when the text has none.
bool ParseAddressPort(std::string_view text, std::string* address, int* port);

class UdpPoseSender {
 public:
  UdpPoseSender(const std::string& address, int port);
  ~UdpPoseSender();
  UdpPoseSender(const UdpPoseSender&) = delete;
  UdpPoseSender& operator=(const UdpPoseSender&) = delete;

  // One datagram with exactly these bytes (one or more rows).
  bool Send(std::string_view datagram);
  // One row per datagram.
  bool SendSample(const WristPoseSample& sample);
  bool SendEvent(const OperatorEvent& event);
  // All rows, time-ordered as WriteOperatorCsv orders them, packed into datagrams of at most
  // max_datagram_bytes (a row is never split).
  bool SendRows(const std::vector<WristPoseSample>& samples, const std::vector<OperatorEvent>& events,
                std::size_t max_datagram_bytes = 1400);

  const std::string& last_error() const { return last_error_; }

 private:
  std::unique_ptr<UdpSocket> socket_;
  std::uint32_t address_ = 0;  // network byte order
  std::uint16_t port_ = 0;     // host byte order
  std::string row_;                              // reused row buffer
  std::string last_error_;
};

}  // namespace marionette
