#pragma once
// CsvPoseSource: plays back a recorded TPO operator — wrist poses and events — from the
// operator CSV format, and WriteOperatorCsv writes that format.
//
// Format (one row per line, comma-separated, no quoting):
//
//   t,source,x,y,z,qx,qy,qz,qw,event
//   0.00,right,0.10,0.00,0.00,0,0,0,1,
//   0.00,right,,,,,,,,activate
//   0.01,right,0.11,0.00,0.00,0,0,0,1,
//   1.50,left,,,,,,,,cp=left_hand
//
// - Header: the first line that is not blank or a '#' comment must be exactly
//   `t,source,x,y,z,qx,qy,qz,qw,event` (spaces and tabs around the line and around each name,
//   a UTF-8 byte-order mark and "\r\n" line ends are tolerated).
// - Every other line has exactly 10 fields; spaces and tabs around a field are ignored.
//   `t`: time in seconds (finite, required); rows must be in non-decreasing time order
//   (equal times are fine). `source`: `left` or `right` (lower case).
// - Pose row: `x,y,z` tracker position in its origin frame O (metres), `qx,qy,qz,qw` its
//   orientation as a quaternion (normalised on reading; a zero quaternion is rejected), all 7
//   finite decimal numbers; `event` empty. The sample is X_OI.
// - Event row: the 7 pose fields empty; `event` one of
//     activate | deactivate | reset_reference | cp=<control point name> | mirror=on|off |
//     blocking=on|off
//   and Marionette's teaching extensions (not part of the original TPO format):
//     record   — record the current pose of this input's control point (kRecordPose)
//     replay   — replay the recorded poses autonomously (kReplay)
//   Event words are lower case; the control point name is everything after `cp=`, trimmed.
// - Blank lines and lines whose first non-blank character is '#' are skipped, not counted.
// - Any other line — wrong field count, unknown source or event, a number that does not parse
//   or is NaN/inf, both pose fields and an event, neither, a pose with missing fields, a time
//   before the previous accepted row — is rejected: counted in rejected_samples(), described
//   in rejection_log() as "FILE:LINE: reason", never forwarded. A rejected row does not move
//   the time-order reference.
//
// The whole file is parsed at construction. Poll(now) then releases, in file order, every
// row with t_csv <= now + time_offset() and forwards it with controller time
// t = t_csv − time_offset(), so forwarded times never exceed `now`. By default
// (time_offset() == 0) CSV time 0 is controller time 0; SetTimeOffset(c) makes CSV time c play
// at controller time 0 (for a mission that starts at controller time T0 and wants CSV time 0
// then, SetTimeOffset(−T0)).
//
// Throws (construction): std::invalid_argument naming the file for a missing or unreadable
// file, "FILE:LINE: expected header 't,source,x,y,z,qx,qy,qz,qw,event', found '...'" for a
// wrong header. Real-time: Poll does not throw or block, and allocates only to grow the
// caller's vectors and to copy control-point names longer than the small-string buffer.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/core/tpo/operator_input.h"
#include "marionette/core/tpo/pose_source.h"

namespace marionette {

inline constexpr std::string_view kOperatorCsvHeader = "t,source,x,y,z,qx,qy,qz,qw,event";

class CsvPoseSource final : public PoseSource {
 public:
  // At most this many rejections are described in rejection_log(); all are counted.
  static constexpr std::size_t kMaxLoggedRejections = 1000;

  explicit CsvPoseSource(const std::filesystem::path& path);

  // Parses `text` as the contents of a file called `name` (used in messages).
  static CsvPoseSource FromText(std::string_view text, const std::string& name);

  bool Poll(double now, std::vector<WristPoseSample>* samples,
            std::vector<OperatorEvent>* events) override;
  long rejected_samples() const override { return rejected_; }

  // "FILE:LINE: reason" for the first kMaxLoggedRejections rejected rows, in file order.
  const std::vector<std::string>& rejection_log() const { return rejection_log_; }

  // CSV time that plays at controller time 0 (seconds). Throws std::invalid_argument unless
  // finite.
  void SetTimeOffset(double offset);
  double time_offset() const { return time_offset_; }

  // Starts the playback again from the first row.
  void Rewind();

  // Everything accepted from the file, in file order, with CSV times.
  const std::vector<WristPoseSample>& samples() const { return samples_; }
  const std::vector<OperatorEvent>& events() const { return events_; }
  // CSV time of the last accepted row (0 when there is none).
  double end_time() const { return end_time_; }
  const std::string& name() const { return name_; }

 private:
  CsvPoseSource() = default;
  void Parse(std::string_view text);
  void Reject(long line, const std::string& reason);

  std::string name_;  // file name used in messages
  std::vector<WristPoseSample> samples_;
  std::vector<OperatorEvent> events_;
  std::vector<std::string> rejection_log_;
  long rejected_ = 0;
  double end_time_ = 0.0;
  double time_offset_ = 0.0;
  std::size_t next_sample_ = 0;
  std::size_t next_event_ = 0;
};

// Writes samples and events in the operator CSV format above (creating parent directories),
// merged into one time-ordered table: a stable sort by time, samples before events at equal
// times, each list keeping its own order. Numbers are written in their shortest exact form, so
// CsvPoseSource reads back the same times and positions (rotations to rounding).
// Throws std::invalid_argument naming the entry ("samples[3]: ...") for a non-finite time or
// pose, a rotation that is not one, or a control point name that cannot be written (empty, a
// comma, a line break, surrounding whitespace); std::runtime_error naming the path when the
// file cannot be written.
void WriteOperatorCsv(const std::filesystem::path& path, const std::vector<WristPoseSample>& samples,
                      const std::vector<OperatorEvent>& events);

// The same table as text (header included).
std::string FormatOperatorCsv(const std::vector<WristPoseSample>& samples,
                              const std::vector<OperatorEvent>& events);

}  // namespace marionette
