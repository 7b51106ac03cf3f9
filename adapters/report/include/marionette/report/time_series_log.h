#pragma once
// A table of time series: a fixed set of named columns, one row of doubles appended per sample,
// written as CSV for plots and later analysis.
//
// Storage is one row-major block reserved up front; Append does not allocate while the row count
// stays within the reserved capacity (it grows, like std::vector, beyond it). Column names must
// be non-empty, unique and free of commas, quotes and line breaks (they become the CSV header).
// Units belong in the names (`t_s`, `q1_rad`, `force_N`).
//
// CSV format: a header line with the column names, then one line per row, values printed with
// "%.9g" (NaN as "nan", infinities as "inf" / "-inf"), separated by commas, '\n' line ends.

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace marionette {

class TimeSeriesLog {
 public:
  // Throws std::invalid_argument naming the offending column for an empty, duplicate or
  // CSV-unsafe name, or when there are no columns.
  explicit TimeSeriesLog(std::vector<std::string> column_names, std::size_t reserve_rows = 0);

  // Appends one row. Throws std::invalid_argument when row.size() != num_columns().
  void Append(std::span<const double> row);
  void Append(std::initializer_list<double> row);

  void Reserve(std::size_t rows);
  void Clear();  // drops the rows, keeps the columns and the capacity

  std::size_t num_columns() const { return column_names_.size(); }
  std::size_t num_rows() const { return values_.size() / column_names_.size(); }
  const std::vector<std::string>& column_names() const { return column_names_; }

  // Index of column `name`; throws std::invalid_argument naming it and listing the columns.
  std::size_t ColumnIndex(std::string_view name) const;
  bool HasColumn(std::string_view name) const;

  // Value at `row`, column index `column` (unchecked), a whole row, or a copy of a column.
  double at(std::size_t row, std::size_t column) const {
    return values_[row * column_names_.size() + column];
  }
  std::span<const double> Row(std::size_t row) const {
    return {values_.data() + row * column_names_.size(), column_names_.size()};
  }
  std::vector<double> Column(std::string_view name) const;

  // Writes the CSV (creating parent directories). Throws std::runtime_error naming the path
  // when it cannot be written.
  void WriteCsv(const std::filesystem::path& path) const;

  // Reads a CSV written by WriteCsv (or any comma-separated numeric table with a header line).
  // Throws std::runtime_error "PATH:LINE: ..." for an unreadable file, a row of the wrong width
  // or a value that is not a number.
  static TimeSeriesLog ReadCsv(const std::filesystem::path& path);

 private:
  std::vector<std::string> column_names_;
  std::vector<double> values_;  // row-major (num_rows x num_columns)
};

}  // namespace marionette
