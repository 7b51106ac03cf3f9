#pragma once
// The wearable haptics wire protocol, version 1 (docs/haptics-protocol.md): UDP, one JSON object
// per datagram, both directions. Parsing is strict (anything not exactly as specified is
// dropped with a reason) and allocation-free; building writes into a caller's buffer. The same
// code runs on the board (firmware) and in the controller (adapters/haptics).

#include <cstddef>
#include <cstdint>

namespace marionette_fw {

constexpr int kProtocolVersion = 1;
constexpr std::size_t kMaxDatagram = 512;  // bytes; longer datagrams are dropped
constexpr int kMaxVibrations = 4;          // vibrate entries per command

enum class Arm : std::uint8_t { kLeft, kRight };
enum class Place : std::uint8_t { kForearm, kFinger };
enum class Pattern : std::uint8_t { kNone, kEngaged, kDisengaged, kAlert };

const char* ArmName(Arm arm);
const char* PlaceName(Place place);
const char* PatternName(Pattern pattern);

// Controller -> device, at >= 50 Hz while connected.
struct CommandMessage {
  Arm arm = Arm::kRight;
  std::uint32_t seq = 0;
  double t = 0.0;               // controller time, s (>= 0)
  double squeeze_forearm = 0.0;  // [0, 1] of the user's calibrated range
  double squeeze_finger = 0.0;
  int num_vibrations = 0;        // present only when a pattern starts
  struct Vibration {
    Place place = Place::kForearm;
    Pattern pattern = Pattern::kNone;
  } vibrations[kMaxVibrations];
};

// Device -> controller, on every button change and at 10 Hz.
struct DeviceMessage {
  Arm arm = Arm::kLeft;
  std::uint32_t seq = 0;
  bool buttons[2] = {false, false};  // B1, B2 (the ring's two buttons), true = pressed
  bool has_battery = false;
  double battery = 0.0;              // state of charge, [0, 1]; optional
};

// Why a datagram was dropped.
enum class ParseStatus : std::uint8_t {
  kOk,
  kBadJson,      // not one JSON object (or too long, too deep)
  kBadVersion,   // "v" missing or not 1
  kBadField,     // a required field missing, duplicated, or of the wrong type; an unknown enum
  kOutOfRange,   // a number outside its range (squeeze, battery, seq, t) or not finite
};
const char* ParseStatusName(ParseStatus status);

ParseStatus ParseCommand(const char* data, std::size_t length, CommandMessage* out);
ParseStatus ParseDeviceMessage(const char* data, std::size_t length, DeviceMessage* out);

// Write the message as JSON into `buffer` (NUL-terminated); return its length, or 0 when it
// does not fit (or a value is not finite / out of range: nothing invalid is ever sent).
std::size_t BuildCommand(const CommandMessage& message, char* buffer, std::size_t capacity);
std::size_t BuildDeviceMessage(const DeviceMessage& message, char* buffer, std::size_t capacity);

// Drops replayed and out-of-order datagrams: a sequence number must exceed the last accepted
// one. After `resync_ms` without an accepted datagram (the peer restarted, or the link was
// lost) any number is accepted again. Times are a wrapping millisecond clock (millis()).
class SeqGate {
 public:
  explicit SeqGate(std::uint32_t resync_ms = 500) : resync_ms_(resync_ms) {}
  bool Accept(std::uint32_t seq, std::uint32_t now_ms);
  void Reset() { started_ = false; }

 private:
  std::uint32_t resync_ms_;
  bool started_ = false;
  std::uint32_t last_seq_ = 0, last_ms_ = 0;
};

// Counters of a link's receive side.
struct LinkCounters {
  std::uint32_t accepted = 0, bad_json = 0, bad_version = 0, bad_field = 0, out_of_range = 0;
  std::uint32_t replayed = 0;   // seq not above the last accepted one
  std::uint32_t wrong_arm = 0;  // a valid message for the other arm
  std::uint32_t dropped() const { return bad_json + bad_version + bad_field + out_of_range + replayed + wrong_arm; }
  void Count(ParseStatus status);
};

}  // namespace marionette_fw
