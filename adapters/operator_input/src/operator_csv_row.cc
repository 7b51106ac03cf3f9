#include "operator_csv_row.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

#include <Eigen/Geometry>

#include "marionette/operator_input/csv_pose_source.h"

namespace marionette::operator_csv {
namespace {

constexpr int kNumFields = 10;
constexpr std::array<std::string_view, kNumFields> kFieldNames = {
    "t", "source", "x", "y", "z", "qx", "qy", "qz", "qw", "event"};
constexpr int kFirstPoseField = 2;
constexpr int kNumPoseFields = 7;
constexpr int kEventField = 9;
// Quaternions shorter than this are taken as zero: they give no direction to normalise.
constexpr double kMinQuaternionNorm = 1e-9;
// Longest piece of a bad value quoted back in a rejection reason.
constexpr std::size_t kMaxQuotedChars = 40;

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::string Quoted(std::string_view text) {
  if (text.size() <= kMaxQuotedChars) return "'" + std::string(text) + "'";
  return "'" + std::string(text.substr(0, kMaxQuotedChars)) + "...'";
}

enum class NumberStatus { kOk, kNotANumber, kNotFinite, kOutOfRange };

// The whole of `text` must be one decimal floating-point number (an optional leading '+' is
// accepted, like strtod; hexadecimal is not).
NumberStatus ParseNumber(std::string_view text, double* value) {
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (text.empty() || text.front() == '+' || text.front() == '-') return NumberStatus::kNotANumber;
  }
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  if (ec == std::errc::invalid_argument || ptr != end) return NumberStatus::kNotANumber;
  if (ec == std::errc::result_out_of_range) return NumberStatus::kOutOfRange;
  if (ec != std::errc()) return NumberStatus::kNotANumber;
  if (!std::isfinite(*value)) return NumberStatus::kNotFinite;
  return NumberStatus::kOk;
}

// Sets `reason` and returns false unless field `index` holds a finite number.
bool ParseField(const std::array<std::string_view, kNumFields>& fields, int index, double* value,
                std::string* reason) {
  const std::string_view text = fields[index];
  switch (ParseNumber(text, value)) {
    case NumberStatus::kOk:
      return true;
    case NumberStatus::kNotANumber:
      *reason = std::string(kFieldNames[index]) + ": " + Quoted(text) + " is not a number";
      return false;
    case NumberStatus::kNotFinite:
      *reason = std::string(kFieldNames[index]) + ": " + Quoted(text) + " is not finite";
      return false;
    case NumberStatus::kOutOfRange:
      *reason = std::string(kFieldNames[index]) + ": " + Quoted(text) +
                " is out of the range of a double";
      return false;
  }
  return false;
}

// Splits at commas into `fields` (trimmed); returns the number of fields found, which may
// exceed kNumFields (only the first kNumFields are stored).
int SplitFields(std::string_view line, std::array<std::string_view, kNumFields>* fields) {
  int count = 0;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    const std::string_view field =
        line.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin);
    if (count < kNumFields) (*fields)[count] = Trim(field);
    ++count;
    if (comma == std::string_view::npos) return count;
    begin = comma + 1;
  }
}

bool ParseOnOff(std::string_view value, bool* enabled) {
  if (value == "on") {
    *enabled = true;
    return true;
  }
  if (value == "off") {
    *enabled = false;
    return true;
  }
  return false;
}

bool ParseEvent(std::string_view text, OperatorEvent* event, std::string* reason) {
  event->control_point.clear();
  event->enabled = false;
  using Type = OperatorEventType;
  if (text == "activate") {
    event->type = Type::kActivate;
  } else if (text == "deactivate") {
    event->type = Type::kDeactivate;
  } else if (text == "reset_reference") {
    event->type = Type::kResetReference;
  } else if (text == "record") {
    event->type = Type::kRecordPose;
  } else if (text == "replay") {
    event->type = Type::kReplay;
  } else if (text.starts_with("cp=")) {
    const std::string_view name = Trim(text.substr(3));
    if (name.empty()) {
      *reason = "event: " + Quoted(text) + " names no control point, expected cp=<name>";
      return false;
    }
    event->type = Type::kSetControlPoint;
    event->control_point.assign(name);
  } else if (text.starts_with("mirror=")) {
    if (!ParseOnOff(text.substr(7), &event->enabled)) {
      *reason = "event: " + Quoted(text) + ", expected mirror=on or mirror=off";
      return false;
    }
    event->type = Type::kMirror;
  } else if (text.starts_with("blocking=")) {
    if (!ParseOnOff(text.substr(9), &event->enabled)) {
      *reason = "event: " + Quoted(text) + ", expected blocking=on or blocking=off";
      return false;
    }
    event->type = Type::kBlocking;
  } else {
    *reason = "event: unknown " + Quoted(text) +
              ", expected activate, deactivate, reset_reference, cp=<name>, mirror=on|off, "
              "blocking=on|off, record or replay";
    return false;
  }
  return true;
}

void AppendNumber(double value, std::string* out) {
  char buffer[32];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, ec == std::errc() ? ptr : buffer);
}

void AppendTimeAndSide(double t, InputSide side, std::string* out) {
  AppendNumber(t, out);
  out->push_back(',');
  out->append(ToString(side));
  out->push_back(',');
}

std::string_view EventText(const OperatorEvent& event) {
  switch (event.type) {
    case OperatorEventType::kActivate: return "activate";
    case OperatorEventType::kDeactivate: return "deactivate";
    case OperatorEventType::kResetReference: return "reset_reference";
    case OperatorEventType::kSetControlPoint: return "cp=";
    case OperatorEventType::kMirror: return event.enabled ? "mirror=on" : "mirror=off";
    case OperatorEventType::kBlocking: return event.enabled ? "blocking=on" : "blocking=off";
    case OperatorEventType::kRecordPose: return "record";
    case OperatorEventType::kReplay: return "replay";
  }
  return "";
}

bool IsValidSide(InputSide side) { return side == InputSide::kLeft || side == InputSide::kRight; }

}  // namespace

std::string NumberText(double value) {
  std::string text;
  AppendNumber(value, &text);
  return text;
}

std::string_view Trim(std::string_view text) {
  while (!text.empty() && IsSpace(text.front())) text.remove_prefix(1);
  while (!text.empty() && IsSpace(text.back())) text.remove_suffix(1);
  return text;
}

bool IsHeader(std::string_view line) {
  std::array<std::string_view, kNumFields> fields;
  if (SplitFields(Trim(line), &fields) != kNumFields) return false;
  for (int i = 0; i < kNumFields; ++i)
    if (fields[i] != kFieldNames[i]) return false;
  return true;
}

RowKind ParseRow(std::string_view line, bool require_time, bool skip_header, ParsedRow* row,
                 std::string* reason) {
  // Blank lines and comments carry nothing.
  line = Trim(line);
  if (line.empty() || line.front() == '#') return RowKind::kSkip;
  if (skip_header && IsHeader(line)) return RowKind::kSkip;

  // Exactly ten fields.
  std::array<std::string_view, kNumFields> fields;
  const int count = SplitFields(line, &fields);
  if (count != kNumFields) {
    *reason = "expected 10 fields (" + std::string(kOperatorCsvHeader) + "), found " +
              std::to_string(count);
    return RowKind::kRejected;
  }

  // Time: seconds, finite; empty only where the caller stamps the row itself.
  double t = 0.0;
  row->has_time = !fields[0].empty();
  if (!row->has_time) {
    if (require_time) {
      *reason = "t: empty, expected a time in seconds";
      return RowKind::kRejected;
    }
  } else if (!ParseField(fields, 0, &t, reason)) {
    return RowKind::kRejected;
  }

  // Source: which wrist.
  InputSide side = InputSide::kLeft;
  if (fields[1] == "left") {
    side = InputSide::kLeft;
  } else if (fields[1] == "right") {
    side = InputSide::kRight;
  } else {
    *reason = "source: " + (fields[1].empty() ? std::string("empty") : Quoted(fields[1])) +
              ", expected 'left' or 'right'";
    return RowKind::kRejected;
  }

  // A row is either a pose (7 numbers, no event) or an event (no pose fields).
  int num_pose_fields = 0;
  for (int i = kFirstPoseField; i < kFirstPoseField + kNumPoseFields; ++i)
    if (!fields[i].empty()) ++num_pose_fields;
  const std::string_view event_text = fields[kEventField];
  if (num_pose_fields > 0 && !event_text.empty()) {
    *reason = "has both pose fields and an event " + Quoted(event_text) +
              ", expected one or the other";
    return RowKind::kRejected;
  }
  if (num_pose_fields == 0 && event_text.empty()) {
    *reason = "has neither a pose (x,y,z,qx,qy,qz,qw) nor an event";
    return RowKind::kRejected;
  }

  // Event row.
  if (!event_text.empty()) {
    if (!ParseEvent(event_text, &row->event, reason)) return RowKind::kRejected;
    row->event.t = t;
    row->event.side = side;
    return RowKind::kEvent;
  }

  // Pose row: position in metres, quaternion x,y,z,w normalised.
  std::array<double, kNumPoseFields> v;
  for (int i = 0; i < kNumPoseFields; ++i) {
    const int index = kFirstPoseField + i;
    if (fields[index].empty()) {
      *reason = std::string(kFieldNames[index]) +
                ": empty, a pose row needs all 7 numbers x,y,z,qx,qy,qz,qw";
      return RowKind::kRejected;
    }
    if (!ParseField(fields, index, &v[i], reason)) return RowKind::kRejected;
  }
  // Scale by the largest component first so that the norm cannot overflow.
  Eigen::Vector4d q_xyzw(v[3], v[4], v[5], v[6]);
  const double largest = q_xyzw.cwiseAbs().maxCoeff();
  const double norm = largest > 0.0 ? largest * (q_xyzw / largest).norm() : 0.0;
  if (!(norm >= kMinQuaternionNorm)) {
    *reason = "quaternion (qx,qy,qz,qw) has zero norm, expected a rotation";
    return RowKind::kRejected;
  }
  q_xyzw = (q_xyzw / largest).normalized();
  row->sample.t = t;
  row->sample.side = side;
  row->sample.X_OI.translation = Eigen::Vector3d(v[0], v[1], v[2]);
  row->sample.X_OI.rotation =
      Eigen::Quaterniond(q_xyzw[3], q_xyzw[0], q_xyzw[1], q_xyzw[2]).toRotationMatrix();
  return RowKind::kSample;
}

void AppendSampleRow(const WristPoseSample& sample, std::string_view where, std::string* out) {
  const std::string prefix(where);
  if (!std::isfinite(sample.t)) throw std::invalid_argument(prefix + ": time is not finite");
  if (!IsValidSide(sample.side)) throw std::invalid_argument(prefix + ": side is not left or right");
  if (!sample.X_OI.AllFinite()) throw std::invalid_argument(prefix + ": pose X_OI is not finite");
  const Eigen::Matrix3d& R = sample.X_OI.rotation;
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
      R.determinant() < 0.0) {
    throw std::invalid_argument(prefix + ": pose X_OI rotation is not a rotation matrix");
  }
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  AppendTimeAndSide(sample.t, sample.side, out);
  for (double value : {sample.X_OI.translation.x(), sample.X_OI.translation.y(),
                       sample.X_OI.translation.z(), q.x(), q.y(), q.z(), q.w()}) {
    AppendNumber(value, out);
    out->push_back(',');
  }
  out->push_back('\n');
}

void AppendEventRow(const OperatorEvent& event, std::string_view where, std::string* out) {
  const std::string prefix(where);
  if (!std::isfinite(event.t)) throw std::invalid_argument(prefix + ": time is not finite");
  if (!IsValidSide(event.side)) throw std::invalid_argument(prefix + ": side is not left or right");
  const std::string_view text = EventText(event);
  if (text.empty()) throw std::invalid_argument(prefix + ": unknown event type");
  if (event.type == OperatorEventType::kSetControlPoint) {
    const std::string& name = event.control_point;
    if (name.empty() || Trim(name).size() != name.size() ||
        name.find_first_of(",\n") != std::string::npos) {
      throw std::invalid_argument(prefix + ": control point name " + Quoted(name) +
                                  " cannot be written, expected a non-empty name without "
                                  "commas, line breaks or surrounding whitespace");
    }
  }
  AppendTimeAndSide(event.t, event.side, out);
  out->append(",,,,,,,");  // the 7 empty pose fields
  out->append(text);
  if (event.type == OperatorEventType::kSetControlPoint) out->append(event.control_point);
  out->push_back('\n');
}

}  // namespace marionette::operator_csv
