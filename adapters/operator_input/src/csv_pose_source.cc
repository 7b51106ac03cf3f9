#include "marionette/operator_input/csv_pose_source.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <numeric>
#include <stdexcept>

#include "operator_csv_row.h"

namespace marionette {
namespace {

std::string ReadFile(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw std::invalid_argument(path.string() + ": cannot read operator CSV: it is a directory");
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw std::invalid_argument(path.string() + ": cannot read operator CSV (" +
                                std::strerror(errno) + ")");
  }
  std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  if (file.bad()) throw std::invalid_argument(path.string() + ": error reading operator CSV");
  return text;
}

}  // namespace

CsvPoseSource::CsvPoseSource(const std::filesystem::path& path) : name_(path.string()) {
  Parse(ReadFile(path));
}

CsvPoseSource CsvPoseSource::FromText(std::string_view text, const std::string& name) {
  CsvPoseSource source;
  source.name_ = name;
  source.Parse(text);
  return source;
}

void CsvPoseSource::Parse(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 byte-order mark

  bool have_header = false;
  bool have_row = false;
  double last_t = 0.0;
  long line_number = 0;
  operator_csv::ParsedRow row;
  std::string reason;
  std::size_t begin = 0;
  while (begin < text.size()) {
    // Next line, without its '\n' ('\r' is trimmed as whitespace).
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    const std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;

    const std::string_view trimmed = operator_csv::Trim(line);
    if (trimmed.empty() || trimmed.front() == '#') continue;

    // The first meaningful line is the header.
    if (!have_header) {
      if (!operator_csv::IsHeader(trimmed)) {
        throw std::invalid_argument(name_ + ":" + std::to_string(line_number) +
                                    ": expected header '" + std::string(kOperatorCsvHeader) +
                                    "', found '" + std::string(trimmed) + "'");
      }
      have_header = true;
      continue;
    }

    // A data row: parsed, then checked for time order.
    const operator_csv::RowKind kind =
        operator_csv::ParseRow(trimmed, /*require_time=*/true, /*skip_header=*/false, &row, &reason);
    if (kind == operator_csv::RowKind::kSkip) continue;
    if (kind == operator_csv::RowKind::kRejected) {
      Reject(line_number, reason);
      continue;
    }
    const double t = kind == operator_csv::RowKind::kSample ? row.sample.t : row.event.t;
    if (have_row && t < last_t) {
      Reject(line_number, "t = " + operator_csv::NumberText(t) + " goes back in time (previous row t = " +
                              operator_csv::NumberText(last_t) + "), expected non-decreasing times");
      continue;
    }
    have_row = true;
    last_t = t;
    if (kind == operator_csv::RowKind::kSample) {
      samples_.push_back(row.sample);
    } else {
      events_.push_back(row.event);
    }
  }
  if (!have_header) {
    throw std::invalid_argument(name_ + ":" + std::to_string(std::max(line_number, 1L)) +
                                ": expected header '" + std::string(kOperatorCsvHeader) +
                                "', found ''");
  }
  end_time_ = have_row ? last_t : 0.0;
}

void CsvPoseSource::Reject(long line, const std::string& reason) {
  ++rejected_;
  if (rejection_log_.size() < kMaxLoggedRejections)
    rejection_log_.push_back(name_ + ":" + std::to_string(line) + ": " + reason);
}

bool CsvPoseSource::Poll(double now, std::vector<WristPoseSample>* samples,
                         std::vector<OperatorEvent>* events) {
  // Release every row due by now, shifted onto the controller's clock.
  const double due = now + time_offset_;
  while (next_sample_ < samples_.size() && samples_[next_sample_].t <= due) {
    samples->push_back(samples_[next_sample_++]);
    samples->back().t -= time_offset_;
  }
  while (next_event_ < events_.size() && events_[next_event_].t <= due) {
    events->push_back(events_[next_event_++]);
    events->back().t -= time_offset_;
  }
  return next_sample_ < samples_.size() || next_event_ < events_.size();
}

void CsvPoseSource::SetTimeOffset(double offset) {
  if (!std::isfinite(offset)) {
    throw std::invalid_argument(name_ + ": time offset " + operator_csv::NumberText(offset) +
                                " is not finite, expected seconds");
  }
  time_offset_ = offset;
}

void CsvPoseSource::Rewind() {
  next_sample_ = 0;
  next_event_ = 0;
}

std::string FormatOperatorCsv(const std::vector<WristPoseSample>& samples,
                              const std::vector<OperatorEvent>& events) {
  // Time order, stable within each list (times checked first: NaN cannot be sorted).
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (!std::isfinite(samples[i].t))
      throw std::invalid_argument("samples[" + std::to_string(i) + "]: time is not finite");
  for (std::size_t i = 0; i < events.size(); ++i)
    if (!std::isfinite(events[i].t))
      throw std::invalid_argument("events[" + std::to_string(i) + "]: time is not finite");
  std::vector<std::size_t> sample_order(samples.size());
  std::vector<std::size_t> event_order(events.size());
  std::iota(sample_order.begin(), sample_order.end(), 0);
  std::iota(event_order.begin(), event_order.end(), 0);
  std::stable_sort(sample_order.begin(), sample_order.end(),
                   [&](std::size_t a, std::size_t b) { return samples[a].t < samples[b].t; });
  std::stable_sort(event_order.begin(), event_order.end(),
                   [&](std::size_t a, std::size_t b) { return events[a].t < events[b].t; });

  // Merge: at equal times the samples come first.
  std::string text(kOperatorCsvHeader);
  text.push_back('\n');
  text.reserve(text.size() + 64 * samples.size() + 32 * events.size());
  std::size_t s = 0;
  std::size_t e = 0;
  while (s < sample_order.size() || e < event_order.size()) {
    const bool take_sample =
        e == event_order.size() ||
        (s < sample_order.size() && samples[sample_order[s]].t <= events[event_order[e]].t);
    if (take_sample) {
      const std::size_t i = sample_order[s++];
      operator_csv::AppendSampleRow(samples[i], "samples[" + std::to_string(i) + "]", &text);
    } else {
      const std::size_t i = event_order[e++];
      operator_csv::AppendEventRow(events[i], "events[" + std::to_string(i) + "]", &text);
    }
  }
  return text;
}

void WriteOperatorCsv(const std::filesystem::path& path, const std::vector<WristPoseSample>& samples,
                      const std::vector<OperatorEvent>& events) {
  const std::string text = FormatOperatorCsv(samples, events);
  std::error_code error;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), error);
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) {
    throw std::runtime_error(path.string() + ": cannot write operator CSV (" +
                             std::strerror(errno) + ")");
  }
  file.write(text.data(), static_cast<std::streamsize>(text.size()));
  file.close();
  if (!file) throw std::runtime_error(path.string() + ": error writing operator CSV");
}

}  // namespace marionette
