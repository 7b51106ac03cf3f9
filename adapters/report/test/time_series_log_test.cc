// Specification of TimeSeriesLog: columns fixed at construction, rows appended, CSV out and in.

#include "marionette/report/time_series_log.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace marionette {
namespace {

std::filesystem::path FreshDirectory(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("marionette_tsl_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

std::vector<std::string> ReadLines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

TEST(TimeSeriesLog, WritesHeaderThenRowsWithNineSignificantDigits) {
  TimeSeriesLog log({"t_s", "q_1_rad", "force_N"}, 16);
  log.Append({0.0, 0.123456789012, -1.5});
  const std::vector<double> row = {0.002, 1e-12, 3.0};
  log.Append(row);
  const auto csv = FreshDirectory("format") / "sub" / "log.csv";
  log.WriteCsv(csv);  // creates the directories
  const std::vector<std::string> lines = ReadLines(csv);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "t_s,q_1_rad,force_N");
  EXPECT_EQ(lines[1], "0,0.123456789,-1.5");
  EXPECT_EQ(lines[2], "0.002,1e-12,3");
}

TEST(TimeSeriesLog, CsvRoundTripsThroughReadCsv) {
  TimeSeriesLog log({"t_s", "x_m", "y_m"});
  for (int i = 0; i < 100; ++i) log.Append({i * 0.001, std::sin(i * 0.1), -i * 1e3});
  log.Append({1.0, std::numeric_limits<double>::quiet_NaN(), 0.0});
  const auto csv = FreshDirectory("round_trip") / "log.csv";
  log.WriteCsv(csv);
  const TimeSeriesLog read = TimeSeriesLog::ReadCsv(csv);
  ASSERT_EQ(read.column_names(), log.column_names());
  ASSERT_EQ(read.num_rows(), log.num_rows());
  for (std::size_t r = 0; r + 1 < log.num_rows(); ++r) {
    for (std::size_t c = 0; c < log.num_columns(); ++c) {
      EXPECT_NEAR(read.at(r, c), log.at(r, c), 1e-8 * std::max(1.0, std::abs(log.at(r, c))));
    }
  }
  EXPECT_TRUE(std::isnan(read.at(100, 1)));
}

TEST(TimeSeriesLog, LooksUpColumnsByName) {
  TimeSeriesLog log({"t_s", "x_m"});
  log.Append({0.0, 1.0});
  log.Append({0.1, 2.0});
  EXPECT_EQ(log.ColumnIndex("x_m"), 1u);
  EXPECT_TRUE(log.HasColumn("t_s"));
  EXPECT_FALSE(log.HasColumn("y_m"));
  EXPECT_EQ(log.Column("x_m"), (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(log.Row(1)[0], 0.1);
  try {
    log.ColumnIndex("y_m");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "no column 'y_m'"));
    EXPECT_TRUE(Contains(e.what(), "'t_s', 'x_m'"));
  }
}

TEST(TimeSeriesLog, AppendRejectsRowOfWrongWidth) {
  TimeSeriesLog log({"t_s", "x_m"});
  try {
    log.Append({1.0, 2.0, 3.0});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "row has 3 values, expected 2"));
  }
  EXPECT_EQ(log.num_rows(), 0u);
}

TEST(TimeSeriesLog, AppendDoesNotReallocateWithinReservedRows) {
  TimeSeriesLog log({"a", "b"}, 1000);
  log.Append({0.0, 0.0});
  const double* first = log.Row(0).data();
  for (int i = 1; i < 1000; ++i) log.Append({1.0 * i, 2.0 * i});
  EXPECT_EQ(log.Row(0).data(), first);
  log.Clear();
  EXPECT_EQ(log.num_rows(), 0u);
}

TEST(TimeSeriesLog, RejectsEmptyDuplicateAndCsvUnsafeColumnNames) {
  EXPECT_THROW(TimeSeriesLog({}), std::invalid_argument);
  EXPECT_THROW(TimeSeriesLog({"t", ""}), std::invalid_argument);
  try {
    TimeSeriesLog({"t", "x", "t"});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "duplicate column name 't'"));
  }
  try {
    TimeSeriesLog({"t", "x,y"});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "'x,y'"));
  }
}

TEST(TimeSeriesLog, ReadCsvNamesFileLineAndBadValue) {
  const auto dir = FreshDirectory("bad_value");
  std::filesystem::create_directories(dir);
  const auto csv = dir / "bad.csv";
  std::ofstream(csv) << "t_s,x_m\n0,1\n0.1,oops\n";
  try {
    TimeSeriesLog::ReadCsv(csv);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), csv.string() + ":3: column 'x_m': 'oops' is not a number"));
  }
  EXPECT_THROW(TimeSeriesLog::ReadCsv(dir / "absent.csv"), std::runtime_error);
}

TEST(TimeSeriesLog, WriteCsvNamesPathItCannotWrite) {
  TimeSeriesLog log({"t"});
  try {
    log.WriteCsv("/proc/marionette/log.csv");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "/proc/marionette/log.csv"));
  }
}

}  // namespace
}  // namespace marionette
