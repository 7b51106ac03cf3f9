// Specification of WritePlotPng / WriteMultiPlotPng: gnuplot draws PNG figures from CSV columns
// named by the caller. Skips when gnuplot is not installed.

#include "marionette/report/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "marionette/report/time_series_log.h"

namespace marionette {
namespace {

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

struct PngInfo {
  bool signature_ok = false;
  std::uint32_t width = 0, height = 0;
  std::size_t bytes = 0;
};

PngInfo ReadPngInfo(const std::filesystem::path& png) {
  std::ifstream in(png, std::ios::binary);
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
  PngInfo info;
  info.bytes = bytes.size();
  if (bytes.size() < 24) return info;
  const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  info.signature_ok = std::equal(signature, signature + 8, bytes.begin());
  auto be32 = [&](int at) {
    return (std::uint32_t{bytes[at]} << 24) | (std::uint32_t{bytes[at + 1]} << 16) |
           (std::uint32_t{bytes[at + 2]} << 8) | bytes[at + 3];
  };
  info.width = be32(16);
  info.height = be32(20);
  return info;
}

class PlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("marionette_plot_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    TimeSeriesLog log({"t_s", "q_ref_1", "q_1", "dq_1"});
    for (int i = 0; i <= 200; ++i) {
      const double t = i * 0.01;
      log.Append({t, std::sin(t), std::sin(t - 0.1) * 0.95, std::cos(t)});
    }
    csv_ = dir_ / "joints.csv";
    log.WriteCsv(csv_);
    spec_.title = "Joint 1 (q_1) tracking";
    spec_.x_label = "time t_s [s]";
    spec_.y_label = "angle [rad]";
    spec_.x_column = "t_s";
    spec_.series = {{"q_ref_1", "reference q_ref_1", true, "black"}, {"q_1", "", false, ""}};
    spec_.intervals = {{0.2, 0.6, "approach", ""},
                       {0.9, 1.4, "insert_peg", "#d62728"},
                       {1.6, 1.8, "approach", ""}};
  }

  // Runs `draw`; returns false, with the reason in skip_reason_, when gnuplot is missing.
  template <typename Draw>
  bool Drawn(Draw draw) {
    try {
      draw();
    } catch (const std::runtime_error& e) {
      if (std::string(e.what()).find("not on PATH") == std::string::npos) throw;
      skip_reason_ = e.what();
      return false;
    }
    return true;
  }

  std::string skip_reason_;
  std::filesystem::path dir_;
  std::filesystem::path csv_;
  PlotSpec spec_;
};

TEST_F(PlotTest, WritesPngOfRequestedSize) {
  const auto png = dir_ / "plots" / "q_1.png";
  if (!Drawn([&] { WritePlotPng(csv_, spec_, png, 900, 500); })) GTEST_SKIP() << skip_reason_;
  const PngInfo info = ReadPngInfo(png);
  EXPECT_TRUE(info.signature_ok);
  EXPECT_EQ(info.width, 900u);
  EXPECT_EQ(info.height, 500u);
  EXPECT_GT(info.bytes, 10000u);  // axes, text, curves and bands, not a blank page
}

TEST(TimePlot, PlotsAgainstTheTimeColumn) {
  const PlotSpec spec = TimePlot("Pelvis height", "[m]");
  EXPECT_EQ(spec.title, "Pelvis height");
  EXPECT_EQ(spec.y_label, "[m]");
  EXPECT_EQ(spec.x_column, "t");
  EXPECT_EQ(spec.x_label, "time [s]");
  EXPECT_TRUE(spec.series.empty());
}

TEST_F(PlotTest, StacksPanelsSharingX) {
  PlotSpec velocity;
  velocity.title = "Joint 1 velocity";
  velocity.x_label = "t [s]";
  velocity.y_label = "dq_1 [rad/s]";
  velocity.x_column = "t_s";
  velocity.series = {{"dq_1"}};
  velocity.intervals = spec_.intervals;
  velocity.y_range = std::array<double, 2>{-1.5, 1.5};
  const auto png = dir_ / "panels.png";
  if (!Drawn([&] {
        WriteMultiPlotPng(csv_, {spec_, velocity, spec_}, png, 800, 250, "Mission 1");
      })) {
    GTEST_SKIP() << skip_reason_;
  }
  const PngInfo info = ReadPngInfo(png);
  EXPECT_TRUE(info.signature_ok);
  EXPECT_EQ(info.width, 800u);
  EXPECT_EQ(info.height, 3u * 250u + 30u);
  EXPECT_GT(info.bytes, 20000u);
}

TEST_F(PlotTest, HandlesQuotesInTextAndSpacesInPaths) {
  spec_.title = "it's \"quoted\" and 'single'";
  const auto png = dir_ / "with space" / "it's.png";
  if (!Drawn([&] { WritePlotPng(csv_, spec_, png); })) GTEST_SKIP() << skip_reason_;
  EXPECT_TRUE(ReadPngInfo(png).signature_ok);
}

TEST_F(PlotTest, UnknownColumnErrorListsCsvColumns) {
  spec_.series.push_back({"q_2"});
  try {
    WritePlotPng(csv_, spec_, dir_ / "never.png");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "'q_2' is not in " + csv_.string()));
    EXPECT_TRUE(Contains(e.what(), "'t_s', 'q_ref_1', 'q_1', 'dq_1'"));
  }
  EXPECT_FALSE(std::filesystem::exists(dir_ / "never.png"));
}

TEST_F(PlotTest, RejectsBadColourAndInterval) {
  spec_.series[0].colour = "red'; system('rm -rf x";
  EXPECT_THROW(WritePlotPng(csv_, spec_, dir_ / "never.png"), std::invalid_argument);
  spec_.series[0].colour = "#00ff00";
  spec_.intervals.push_back({2.0, 1.0, "backwards"});
  try {
    WritePlotPng(csv_, spec_, dir_ / "never.png");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "interval 'backwards' [2, 1]"));
  }
}

TEST_F(PlotTest, ReportsGnuplotFailureWithItsMessage) {
  try {
    WritePlotPng(csv_, spec_, "/proc/marionette/never.png");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).find("not on PATH") != std::string::npos) GTEST_SKIP() << e.what();
    EXPECT_TRUE(Contains(e.what(), "gnuplot failed"));
    EXPECT_TRUE(Contains(e.what(), "/proc/marionette/never.png"));
  }
}

TEST_F(PlotTest, MissingCsvIsReported) {
  EXPECT_THROW(WritePlotPng(dir_ / "absent.csv", spec_, dir_ / "never.png"), std::runtime_error);
}

}  // namespace
}  // namespace marionette
