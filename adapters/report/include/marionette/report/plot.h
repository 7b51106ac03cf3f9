#pragma once
// Line plots of CSV columns (as written by TimeSeriesLog) rendered to PNG by gnuplot.
//
// Each plot draws series y(x) from named columns of one CSV, solid or dashed (dashed is meant
// for references), over translucent background bands for time intervals (active actions,
// control points). Text is drawn literally (no gnuplot "enhanced" markup), so names such as
// `q_ref_1` show their underscores. Figures use the pngcairo terminal, a grid, the legend
// outside on the right, and fixed margins so that stacked panels line up.
//
// Requires `gnuplot` (Debian package gnuplot-nox) on PATH. Throws std::invalid_argument for a
// bad spec (the message names the CSV, the column and the columns it has, or the bad colour),
// std::runtime_error when gnuplot is missing or fails (with gnuplot's own messages) or the CSV
// cannot be read.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace marionette {

struct PlotSeries {
  std::string column;   // CSV column plotted against PlotSpec::x_column
  std::string label;    // legend entry; empty = the column name
  bool dashed = false;  // dashed line, for reference signals
  std::string colour;   // "#rrggbb" or a gnuplot colour name ("black"); empty = palette
  double line_width = 2.0;
  bool points = false;  // a marker at every sample too (sparse data: trials, a single row)
};

struct ShadedInterval {
  double begin = 0.0;  // x-axis units (usually seconds)
  double end = 0.0;
  std::string label;   // legend entry; intervals sharing a label share one entry and colour
  std::string colour;  // as PlotSeries::colour; empty = pastel palette by label
  double opacity = 0.18;
};

// A constant y value drawn across the plot (thresholds, limits), dashed.
struct ReferenceLine {
  double y = 0.0;
  std::string label;
  std::string colour = "#606060";
};

struct PlotSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::string x_column;
  std::vector<PlotSeries> series;
  std::vector<ShadedInterval> intervals;
  std::vector<ReferenceLine> lines;
  std::optional<std::array<double, 2>> y_range;  // [min, max]; empty = autoscale
};

// A spec plotted against the CSV's time column "t", with the x label "time [s]" (series and
// intervals still to add).
PlotSpec TimePlot(std::string title, std::string y_label);

// Draws `spec` from `csv` into a width x height pixel PNG.
void WritePlotPng(const std::filesystem::path& csv, const PlotSpec& spec,
                  const std::filesystem::path& png, int width = 900, int height = 500);

// Draws `panels` stacked top to bottom, all from `csv` and sharing the x range of the data;
// only the bottom panel shows its x label. The image is width x (panels * panel_height) pixels,
// plus 30 rows for `figure_title` when it is not empty.
void WriteMultiPlotPng(const std::filesystem::path& csv, const std::vector<PlotSpec>& panels,
                       const std::filesystem::path& png, int width = 900, int panel_height = 300,
                       const std::string& figure_title = "");

// A spider (radar) chart: one axis per `axes` label, all on [0, max_value], one translucent
// polygon per series (its `values` has one entry per axis). Throws std::invalid_argument for
// fewer than 3 axes, a series of the wrong length or a value outside the range.
struct SpiderSeries {
  std::string label;
  std::vector<double> values;
};
void WriteSpiderPlotPng(const std::string& title, const std::vector<std::string>& axes,
                        const std::vector<SpiderSeries>& series, double max_value,
                        const std::filesystem::path& png, int width = 760, int height = 700);

}  // namespace marionette
