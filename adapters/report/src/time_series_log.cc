#include "marionette/report/time_series_log.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <unordered_set>

namespace marionette {
namespace {

std::string Quoted(std::string_view text) { return "'" + std::string(text) + "'"; }

std::string JoinQuoted(const std::vector<std::string>& names) {
  std::string joined;
  for (const std::string& name : names) joined += (joined.empty() ? "" : ", ") + Quoted(name);
  return joined;
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    fields.push_back(
        line.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return fields;
}

}  // namespace

TimeSeriesLog::TimeSeriesLog(std::vector<std::string> column_names, std::size_t reserve_rows)
    : column_names_(std::move(column_names)) {
  if (column_names_.empty()) throw std::invalid_argument("TimeSeriesLog: no columns given");
  std::unordered_set<std::string> seen;
  for (std::size_t i = 0; i < column_names_.size(); ++i) {
    const std::string& name = column_names_[i];
    if (name.empty()) {
      throw std::invalid_argument("TimeSeriesLog: column " + std::to_string(i) +
                                  " has an empty name");
    }
    if (name.find_first_of(",\"\r\n") != std::string::npos) {
      throw std::invalid_argument("TimeSeriesLog: column name " + Quoted(name) +
                                  " contains a comma, quote or line break");
    }
    if (!seen.insert(name).second) {
      throw std::invalid_argument("TimeSeriesLog: duplicate column name " + Quoted(name));
    }
  }
  Reserve(reserve_rows);
}

void TimeSeriesLog::Append(std::span<const double> row) {
  if (row.size() != column_names_.size()) {
    throw std::invalid_argument("TimeSeriesLog::Append: row has " + std::to_string(row.size()) +
                                " values, expected " + std::to_string(column_names_.size()) + " (" +
                                JoinQuoted(column_names_) + ")");
  }
  values_.insert(values_.end(), row.begin(), row.end());
}

void TimeSeriesLog::Append(std::initializer_list<double> row) {
  Append(std::span<const double>(row.begin(), row.size()));
}

void TimeSeriesLog::Reserve(std::size_t rows) { values_.reserve(rows * column_names_.size()); }

void TimeSeriesLog::Clear() { values_.clear(); }

std::size_t TimeSeriesLog::ColumnIndex(std::string_view name) const {
  for (std::size_t i = 0; i < column_names_.size(); ++i) {
    if (column_names_[i] == name) return i;
  }
  throw std::invalid_argument("TimeSeriesLog: no column " + Quoted(name) + "; the columns are " +
                              JoinQuoted(column_names_));
}

bool TimeSeriesLog::HasColumn(std::string_view name) const {
  for (const std::string& column : column_names_) {
    if (column == name) return true;
  }
  return false;
}

std::vector<double> TimeSeriesLog::Column(std::string_view name) const {
  const std::size_t column = ColumnIndex(name);
  std::vector<double> values(num_rows());
  for (std::size_t row = 0; row < values.size(); ++row) values[row] = at(row, column);
  return values;
}

void TimeSeriesLog::WriteCsv(const std::filesystem::path& path) const {
  if (path.has_parent_path()) {
    std::error_code ignored;
    std::filesystem::create_directories(path.parent_path(), ignored);
  }
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) {
    throw std::runtime_error("TimeSeriesLog::WriteCsv: cannot open " + path.string() + ": " +
                             std::strerror(errno));
  }
  // Header, then the rows.
  for (std::size_t c = 0; c < column_names_.size(); ++c) {
    std::fprintf(file, c == 0 ? "%s" : ",%s", column_names_[c].c_str());
  }
  std::fputc('\n', file);
  const std::size_t columns = column_names_.size();
  for (std::size_t r = 0; r < num_rows(); ++r) {
    for (std::size_t c = 0; c < columns; ++c) {
      std::fprintf(file, c == 0 ? "%.9g" : ",%.9g", values_[r * columns + c]);
    }
    std::fputc('\n', file);
  }
  const bool failed = std::ferror(file) != 0;
  if (std::fclose(file) != 0 || failed) {
    throw std::runtime_error("TimeSeriesLog::WriteCsv: error writing " + path.string() + ": " +
                             std::strerror(errno));
  }
}

TimeSeriesLog TimeSeriesLog::ReadCsv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("TimeSeriesLog::ReadCsv: cannot open " + path.string() + ": " +
                             std::strerror(errno));
  }
  std::string line;
  if (!std::getline(in, line)) {
    throw std::runtime_error(path.string() + ":1: empty file, expected a header line");
  }
  if (!line.empty() && line.back() == '\r') line.pop_back();
  TimeSeriesLog log = [&] {
    try {
      return TimeSeriesLog(SplitCsvLine(line));
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(path.string() + ":1: bad header: " + e.what());
    }
  }();
  std::vector<double> row(log.num_columns());
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> fields = SplitCsvLine(line);
    if (fields.size() != log.num_columns()) {
      throw std::runtime_error(path.string() + ":" + std::to_string(line_number) + ": " +
                               std::to_string(fields.size()) + " values, expected " +
                               std::to_string(log.num_columns()));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      char* end = nullptr;
      row[c] = std::strtod(fields[c].c_str(), &end);
      if (fields[c].empty() || *end != '\0') {
        throw std::runtime_error(path.string() + ":" + std::to_string(line_number) + ": column " +
                                 Quoted(log.column_names()[c]) + ": " + Quoted(fields[c]) +
                                 " is not a number");
      }
    }
    log.Append(row);
  }
  return log;
}

}  // namespace marionette
