#include "marionette_fw/protocol.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "marionette_fw/json_reader.h"

namespace marionette_fw {
namespace {

constexpr int kMaxTokens = 260;  // the most a 512-byte datagram can hold ([0,0,...])

struct Doc {
  const char* text;
  JsonToken tokens[kMaxTokens];
  int count = 0;
};

// Parses the common part: object, version, arm, seq.
ParseStatus ParseHeader(const char* data, std::size_t length, Doc* doc, Arm* arm, std::uint32_t* seq) {
  if (data == nullptr || length == 0 || length > kMaxDatagram) return ParseStatus::kBadJson;
  doc->text = data;
  doc->count = TokeniseJson(data, length, doc->tokens, kMaxTokens);
  if (doc->count <= 0 || doc->tokens[0].type != JsonType::kObject) return ParseStatus::kBadJson;
  double v = 0.0;
  const int iv = JsonFind(data, doc->tokens, 0, "v");
  if (iv == -2) return ParseStatus::kBadField;  // given twice
  if (iv < 0 || !JsonNumber(data, doc->tokens[iv], &v) || v != kProtocolVersion) return ParseStatus::kBadVersion;
  const int ia = JsonFind(data, doc->tokens, 0, "arm");
  if (ia < 0) return ParseStatus::kBadField;
  if (JsonStringEquals(data, doc->tokens[ia], "left")) *arm = Arm::kLeft;
  else if (JsonStringEquals(data, doc->tokens[ia], "right")) *arm = Arm::kRight;
  else return ParseStatus::kBadField;
  const int is = JsonFind(data, doc->tokens, 0, "seq");
  double s = 0.0;
  if (is < 0 || !JsonNumber(data, doc->tokens[is], &s)) return ParseStatus::kBadField;
  if (!(s >= 0.0 && s <= 4294967295.0) || s != std::floor(s)) return ParseStatus::kOutOfRange;
  *seq = static_cast<std::uint32_t>(s);
  return ParseStatus::kOk;
}

// A number member of `object` in [lo, hi].
ParseStatus NumberIn(const Doc& doc, int object, const char* key, double lo, double hi, double* value) {
  const int i = JsonFind(doc.text, doc.tokens, object, key);
  if (i < 0 || !JsonNumber(doc.text, doc.tokens[i], value)) return ParseStatus::kBadField;
  if (!std::isfinite(*value) || *value < lo || *value > hi) return ParseStatus::kOutOfRange;
  return ParseStatus::kOk;
}

bool InUnit(double x) { return std::isfinite(x) && x >= 0.0 && x <= 1.0; }

}  // namespace

const char* ArmName(Arm arm) { return arm == Arm::kLeft ? "left" : "right"; }
const char* PlaceName(Place place) { return place == Place::kForearm ? "forearm" : "finger"; }
const char* PatternName(Pattern pattern) {
  switch (pattern) {
    case Pattern::kEngaged: return "engaged";
    case Pattern::kDisengaged: return "disengaged";
    case Pattern::kAlert: return "alert";
    default: return "none";
  }
}

const char* ParseStatusName(ParseStatus status) {
  switch (status) {
    case ParseStatus::kOk: return "ok";
    case ParseStatus::kBadJson: return "bad_json";
    case ParseStatus::kBadVersion: return "bad_version";
    case ParseStatus::kBadField: return "bad_field";
    default: return "out_of_range";
  }
}

ParseStatus ParseCommand(const char* data, std::size_t length, CommandMessage* out) {
  Doc doc;  // ~2 kB of stack
  CommandMessage m;
  ParseStatus status = ParseHeader(data, length, &doc, &m.arm, &m.seq);
  if (status != ParseStatus::kOk) return status;
  if ((status = NumberIn(doc, 0, "t", 0.0, std::numeric_limits<double>::max(), &m.t)) != ParseStatus::kOk) return status;
  const int sq = JsonFind(data, doc.tokens, 0, "squeeze");
  if (sq < 0 || doc.tokens[sq].type != JsonType::kObject) return ParseStatus::kBadField;
  if ((status = NumberIn(doc, sq, "forearm", 0.0, 1.0, &m.squeeze_forearm)) != ParseStatus::kOk) return status;
  if ((status = NumberIn(doc, sq, "finger", 0.0, 1.0, &m.squeeze_finger)) != ParseStatus::kOk) return status;
  const int vib = JsonFind(data, doc.tokens, 0, "vibrate");
  if (vib == -2) return ParseStatus::kBadField;
  if (vib >= 0) {
    const JsonToken& array = doc.tokens[vib];
    if (array.type != JsonType::kArray || array.size > kMaxVibrations) return ParseStatus::kBadField;
    int k = vib + 1;
    for (int n = 0; n < array.size; ++n) {
      if (doc.tokens[k].type != JsonType::kObject) return ParseStatus::kBadField;
      const int ip = JsonFind(data, doc.tokens, k, "place"), it = JsonFind(data, doc.tokens, k, "pattern");
      if (ip < 0 || it < 0) return ParseStatus::kBadField;
      CommandMessage::Vibration& v = m.vibrations[n];
      if (JsonStringEquals(data, doc.tokens[ip], "forearm")) v.place = Place::kForearm;
      else if (JsonStringEquals(data, doc.tokens[ip], "finger")) v.place = Place::kFinger;
      else return ParseStatus::kBadField;
      if (JsonStringEquals(data, doc.tokens[it], "engaged")) v.pattern = Pattern::kEngaged;
      else if (JsonStringEquals(data, doc.tokens[it], "disengaged")) v.pattern = Pattern::kDisengaged;
      else if (JsonStringEquals(data, doc.tokens[it], "alert")) v.pattern = Pattern::kAlert;
      else return ParseStatus::kBadField;
      k = doc.tokens[k].next;
    }
    m.num_vibrations = array.size;
  }
  *out = m;
  return ParseStatus::kOk;
}

ParseStatus ParseDeviceMessage(const char* data, std::size_t length, DeviceMessage* out) {
  Doc doc;
  DeviceMessage m;
  ParseStatus status = ParseHeader(data, length, &doc, &m.arm, &m.seq);
  if (status != ParseStatus::kOk) return status;
  const int ib = JsonFind(data, doc.tokens, 0, "buttons");
  if (ib < 0 || doc.tokens[ib].type != JsonType::kArray || doc.tokens[ib].size != 2) return ParseStatus::kBadField;
  for (int k = 0; k < 2; ++k) {
    const JsonType type = doc.tokens[ib + 1 + k].type;
    if (type != JsonType::kTrue && type != JsonType::kFalse) return ParseStatus::kBadField;
    m.buttons[k] = type == JsonType::kTrue;
  }
  const int bat = JsonFind(data, doc.tokens, 0, "battery");
  if (bat == -2) return ParseStatus::kBadField;
  if (bat >= 0) {
    if ((status = NumberIn(doc, 0, "battery", 0.0, 1.0, &m.battery)) != ParseStatus::kOk) return status;
    m.has_battery = true;
  }
  *out = m;
  return ParseStatus::kOk;
}

std::size_t BuildCommand(const CommandMessage& m, char* buffer, std::size_t capacity) {
  if (!InUnit(m.squeeze_forearm) || !InUnit(m.squeeze_finger) || !std::isfinite(m.t) || m.t < 0.0 ||
      m.num_vibrations < 0 || m.num_vibrations > kMaxVibrations)
    return 0;
  int n = std::snprintf(buffer, capacity, "{\"v\":%d,\"arm\":\"%s\",\"seq\":%lu,\"t\":%.3f,\"squeeze\":{\"forearm\":%.4f,\"finger\":%.4f}",
                        kProtocolVersion, ArmName(m.arm), static_cast<unsigned long>(m.seq), m.t, m.squeeze_forearm,
                        m.squeeze_finger);
  if (n < 0 || static_cast<std::size_t>(n) >= capacity) return 0;
  std::size_t used = static_cast<std::size_t>(n);
  if (m.num_vibrations > 0) {
    for (int k = 0; k < m.num_vibrations; ++k) {
      if (m.vibrations[k].pattern == Pattern::kNone) return 0;
      n = std::snprintf(buffer + used, capacity - used, "%s{\"place\":\"%s\",\"pattern\":\"%s\"}", k == 0 ? ",\"vibrate\":[" : ",",
                        PlaceName(m.vibrations[k].place), PatternName(m.vibrations[k].pattern));
      if (n < 0 || used + static_cast<std::size_t>(n) >= capacity) return 0;
      used += static_cast<std::size_t>(n);
    }
    if (used + 1 >= capacity) return 0;
    buffer[used++] = ']';
  }
  if (used + 1 >= capacity) return 0;
  buffer[used++] = '}';
  buffer[used] = '\0';
  return used;
}

std::size_t BuildDeviceMessage(const DeviceMessage& m, char* buffer, std::size_t capacity) {
  if (m.has_battery && !InUnit(m.battery)) return 0;
  int n = 0;
  if (m.has_battery)
    n = std::snprintf(buffer, capacity, "{\"v\":%d,\"arm\":\"%s\",\"seq\":%lu,\"buttons\":[%s,%s],\"battery\":%.3f}",
                      kProtocolVersion, ArmName(m.arm), static_cast<unsigned long>(m.seq), m.buttons[0] ? "true" : "false",
                      m.buttons[1] ? "true" : "false", m.battery);
  else
    n = std::snprintf(buffer, capacity, "{\"v\":%d,\"arm\":\"%s\",\"seq\":%lu,\"buttons\":[%s,%s]}", kProtocolVersion,
                      ArmName(m.arm), static_cast<unsigned long>(m.seq), m.buttons[0] ? "true" : "false",
                      m.buttons[1] ? "true" : "false");
  if (n < 0 || static_cast<std::size_t>(n) >= capacity) return 0;
  return static_cast<std::size_t>(n);
}

bool SeqGate::Accept(std::uint32_t seq, std::uint32_t now_ms) {
  const bool stale = !started_ || static_cast<std::uint32_t>(now_ms - last_ms_) > resync_ms_;
  if (!stale && seq <= last_seq_) return false;
  started_ = true;
  last_seq_ = seq;
  last_ms_ = now_ms;
  return true;
}

void LinkCounters::Count(ParseStatus status) {
  switch (status) {
    case ParseStatus::kOk: ++accepted; break;
    case ParseStatus::kBadJson: ++bad_json; break;
    case ParseStatus::kBadVersion: ++bad_version; break;
    case ParseStatus::kBadField: ++bad_field; break;
    default: ++out_of_range; break;
  }
}

}  // namespace marionette_fw
