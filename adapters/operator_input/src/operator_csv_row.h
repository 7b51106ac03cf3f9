#pragma once
// One row of the operator CSV format (see csv_pose_source.h): parsing and formatting shared by
// the CSV file source, the UDP stream source and the writers. Private to this adapter.
//
// Parsing never throws and allocates only to describe a rejected row (and for a control-point
// name longer than the small-string buffer).

#include <string>
#include <string_view>

#include "marionette/core/tpo/operator_input.h"

namespace marionette::operator_csv {

enum class RowKind {
  kSkip,      // blank line, '#' comment or (when allowed) the header line: not counted
  kSample,    // `sample` holds a wrist pose
  kEvent,     // `event` holds an operator event
  kRejected,  // `reason` says why
};

struct ParsedRow {
  bool has_time = false;  // the `t` field was non-empty (always true for an accepted file row)
  WristPoseSample sample;
  OperatorEvent event;
};

// Shortest text that reads back as exactly `value` ("0.01", "1e-05", "nan").
std::string NumberText(double value);

// Strips spaces, tabs and carriage returns at both ends.
std::string_view Trim(std::string_view text);

// True if `line` is the header, allowing whitespace around the line and around each field.
bool IsHeader(std::string_view line);

// Parses one line without its '\n'. With `require_time`, an empty `t` is rejected; otherwise
// it leaves row->has_time false (the caller stamps the row). With `skip_header`, a header line
// is skipped rather than rejected (streams may repeat it). Row times are returned as written.
RowKind ParseRow(std::string_view line, bool require_time, bool skip_header, ParsedRow* row,
                 std::string* reason);

// Append one row (with '\n') in the canonical form: shortest round-trip numbers, quaternion
// with qw >= 0, 7 empty pose fields for events, empty event field for samples. Throws
// std::invalid_argument (prefixed by `where`) for a non-finite time or pose, a rotation with no
// quaternion, or a control-point name that cannot be written (empty, surrounding whitespace,
// comma or line break).
void AppendSampleRow(const WristPoseSample& sample, std::string_view where, std::string* out);
void AppendEventRow(const OperatorEvent& event, std::string_view where, std::string* out);

}  // namespace marionette::operator_csv
