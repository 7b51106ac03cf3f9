#include "marionette/report/plot.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "subprocess.h"

namespace marionette {
namespace {

constexpr std::array<const char*, 10> kSeriesPalette = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                        "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                                                        "#bcbd22", "#17becf"};
constexpr std::array<const char*, 6> kIntervalPalette = {"#e6ab02", "#1b9e77", "#7570b3",
                                                         "#e7298a", "#66a61e", "#d95f02"};

// A gnuplot single-quoted string: nothing is special inside but the quote, written twice.
std::string GnuplotString(std::string_view text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') {
      quoted += "''";
    } else if (c == '\n' || c == '\r') {
      quoted += ' ';
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

std::string FormatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.12g", value);
  return buffer;
}

bool IsValidColour(std::string_view colour) {
  if (colour.size() == 7 && colour[0] == '#') {
    return std::all_of(colour.begin() + 1, colour.end(),
                       [](char c) { return std::isxdigit(static_cast<unsigned char>(c)); });
  }
  return !colour.empty() && std::all_of(colour.begin(), colour.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-';
  });
}

std::string CheckedColour(const std::string& colour, const std::string& what) {
  if (!IsValidColour(colour)) {
    throw std::invalid_argument("plot: " + what + " colour '" + colour +
                                "' is not \"#rrggbb\" or a gnuplot colour name");
  }
  return colour;
}

// Column names of `csv` (its header line) mapped to gnuplot's 1-based column numbers.
struct CsvColumns {
  std::filesystem::path csv;
  std::vector<std::string> names;

  static CsvColumns Read(const std::filesystem::path& csv) {
    std::ifstream in(csv);
    std::string header;
    if (!in || !std::getline(in, header)) {
      throw std::runtime_error("plot: cannot read the header line of " + csv.string());
    }
    if (!header.empty() && header.back() == '\r') header.pop_back();
    CsvColumns columns{csv, {}};
    std::size_t begin = 0;
    while (true) {
      const std::size_t comma = header.find(',', begin);
      columns.names.push_back(
          header.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin));
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
    return columns;
  }

  int Number(const std::string& name, const std::string& what) const {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it != names.end()) return static_cast<int>(it - names.begin()) + 1;
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "'" : ", '") + n + "'";
    throw std::invalid_argument("plot: " + what + " column '" + name + "' is not in " +
                                csv.string() + "; its columns are " + list);
  }
};

// The widest legend entry, characters, to size the right margin that holds the legend.
std::size_t LegendWidth(const PlotSpec& spec) {
  std::size_t width = 0;
  for (const PlotSeries& series : spec.series) {
    width = std::max(width, (series.label.empty() ? series.column : series.label).size());
  }
  for (const ShadedInterval& interval : spec.intervals) {
    width = std::max(width, interval.label.size());
  }
  for (const ReferenceLine& line : spec.lines) width = std::max(width, line.label.size());
  return width;
}

// Commands that draw one panel: labels, ranges, background bands, then the plot command.
std::string PanelScript(const CsvColumns& columns, const PlotSpec& spec, bool show_x_label) {
  if (spec.series.empty()) {
    throw std::invalid_argument("plot '" + spec.title + "': no series to plot");
  }
  if (spec.x_column.empty()) {
    throw std::invalid_argument("plot '" + spec.title + "': x_column is empty");
  }
  const std::string data = GnuplotString(columns.csv.string());
  const int x = columns.Number(spec.x_column, "x");

  std::string script;
  script += "unset object\n";
  script += "set title " + GnuplotString(spec.title) + "\n";
  script += show_x_label ? "set xlabel " + GnuplotString(spec.x_label) + "\n" : "unset xlabel\n";
  script += "set ylabel " + GnuplotString(spec.y_label) + "\n";
  if (spec.y_range) {
    script += "set yrange [" + FormatNumber((*spec.y_range)[0]) + ":" +
              FormatNumber((*spec.y_range)[1]) + "]\n";
  } else {
    script += "set autoscale y\n";
  }

  // Background bands, one colour per label; the first band of a label gets a legend entry.
  std::map<std::string, std::string> interval_colours;
  std::vector<std::pair<std::string, std::string>> interval_legend;  // label, colour
  std::vector<double> interval_opacity;
  int object = 1;
  for (const ShadedInterval& interval : spec.intervals) {
    if (!std::isfinite(interval.begin) || !std::isfinite(interval.end) ||
        interval.end < interval.begin) {
      throw std::invalid_argument("plot '" + spec.title + "': interval '" + interval.label + "' [" +
                                  FormatNumber(interval.begin) + ", " + FormatNumber(interval.end) +
                                  "] must be finite with end >= begin");
    }
    std::string colour;
    if (!interval.colour.empty()) {
      colour = CheckedColour(interval.colour, "interval '" + interval.label + "'");
    } else if (auto it = interval_colours.find(interval.label); it != interval_colours.end()) {
      colour = it->second;
    } else {
      colour = kIntervalPalette[interval_colours.size() % kIntervalPalette.size()];
    }
    if (interval_colours.emplace(interval.label, colour).second && !interval.label.empty()) {
      interval_legend.emplace_back(interval.label, colour);
      interval_opacity.push_back(interval.opacity);
    }
    script += "set object " + std::to_string(object++) + " rect from " +
              FormatNumber(interval.begin) + ", graph 0 to " + FormatNumber(interval.end) +
              ", graph 1 behind fillcolor rgb " + GnuplotString(colour) +
              " fillstyle transparent solid " + FormatNumber(interval.opacity) + " noborder\n";
  }

  // Series, then legend entries for the bands.
  std::string plot = "plot ";
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    const PlotSeries& series = spec.series[i];
    const int y = columns.Number(series.column, "series");
    const std::string colour = series.colour.empty()
                                   ? std::string(kSeriesPalette[i % kSeriesPalette.size()])
                                   : CheckedColour(series.colour, "series '" + series.column + "'");
    plot += (i == 0 ? "" : ", \\\n     ") + data + " using " + std::to_string(x) + ":" +
            std::to_string(y) + " skip 1 with " + (series.points ? "linespoints pt 7 ps 1.2" : "lines") + " lw " +
            FormatNumber(series.line_width) +
            (series.dashed ? " dt (8,5)" : " dt solid") + " lc rgb " + GnuplotString(colour) +
            " title " + GnuplotString(series.label.empty() ? series.column : series.label);
  }
  for (const ReferenceLine& line : spec.lines) {
    if (!std::isfinite(line.y))
      throw std::invalid_argument("plot '" + spec.title + "': reference line '" + line.label + "' is not finite");
    plot += ", \\\n     " + FormatNumber(line.y) + " with lines lw 1.5 dt (4,4) lc rgb " +
            GnuplotString(CheckedColour(line.colour, "line '" + line.label + "'")) +
            (line.label.empty() ? std::string(" notitle") : " title " + GnuplotString(line.label));
  }
  for (std::size_t i = 0; i < interval_legend.size(); ++i) {
    plot += ", \\\n     keyentry with boxes fillcolor rgb " +
            GnuplotString(interval_legend[i].second) + " fillstyle transparent solid " +
            FormatNumber(std::max(interval_opacity[i], 0.3)) + " noborder title " +
            GnuplotString(interval_legend[i].first);
  }
  script += plot + "\n";
  return script;
}

std::string Preamble(const std::filesystem::path& png, int width, int height,
                     std::size_t legend_width) {
  std::string script;
  script += "set terminal pngcairo size " + std::to_string(width) + "," + std::to_string(height) +
            " noenhanced font 'Sans,11' linewidth 1\n";
  script += "set output " + GnuplotString(png.string()) + "\n";
  script += "set datafile separator ','\n";
  script += "set grid xtics ytics lc rgb '#d0d0d0' lw 1 dt solid\n";
  script += "set border 3 lc rgb '#404040'\n";
  script += "set tics nomirror\n";
  script += "set key outside right top vertical Left reverse samplen 3 spacing 1.1\n";
  script += "set lmargin 12\n";
  script += "set rmargin " + std::to_string(legend_width + 10) + "\n";
  script += "set autoscale xfix\n";
  return script;
}

void RunGnuplot(const std::string& script, const std::filesystem::path& png) {
  if (internal::FindExecutable("gnuplot").empty()) {
    throw std::runtime_error("plot: cannot draw " + png.string() +
                             ": gnuplot is not on PATH (Debian package gnuplot-nox)");
  }
  if (png.has_parent_path()) {
    std::error_code ignored;
    std::filesystem::create_directories(png.parent_path(), ignored);
  }
  const internal::ProcessResult result = internal::RunProcess({"gnuplot"}, script);
  std::error_code error;
  const auto size = std::filesystem::file_size(png, error);
  if (result.exit_code != 0 || error || size == 0) {
    throw std::runtime_error("plot: gnuplot failed (exit code " + std::to_string(result.exit_code) +
                             ") drawing " + png.string() + ":\n" + result.output);
  }
}

void CheckSize(int width, int height) {
  if (width < 100 || height < 100 || width > 10000 || height > 10000) {
    throw std::invalid_argument("plot: size " + std::to_string(width) + "x" +
                                std::to_string(height) + " out of range, expected 100 .. 10000");
  }
}

}  // namespace

PlotSpec TimePlot(std::string title, std::string y_label) {
  PlotSpec spec;
  spec.title = std::move(title);
  spec.x_label = "time [s]";
  spec.y_label = std::move(y_label);
  spec.x_column = "t";
  return spec;
}

void WritePlotPng(const std::filesystem::path& csv, const PlotSpec& spec,
                  const std::filesystem::path& png, int width, int height) {
  CheckSize(width, height);
  const CsvColumns columns = CsvColumns::Read(csv);
  std::string script = Preamble(png, width, height, LegendWidth(spec));
  script += PanelScript(columns, spec, true);
  RunGnuplot(script, png);
}

void WriteMultiPlotPng(const std::filesystem::path& csv, const std::vector<PlotSpec>& panels,
                       const std::filesystem::path& png, int width, int panel_height,
                       const std::string& figure_title) {
  if (panels.empty()) throw std::invalid_argument("plot: no panels for " + png.string());
  const int height =
      panel_height * static_cast<int>(panels.size()) + (figure_title.empty() ? 0 : 30);
  CheckSize(width, height);
  const CsvColumns columns = CsvColumns::Read(csv);
  std::size_t legend_width = 0;
  for (const PlotSpec& panel : panels) legend_width = std::max(legend_width, LegendWidth(panel));
  std::string script = Preamble(png, width, height, legend_width);
  script += "set multiplot layout " + std::to_string(panels.size()) + ",1";
  if (!figure_title.empty()) script += " title " + GnuplotString(figure_title) + " font ',13'";
  script += "\n";
  for (std::size_t i = 0; i < panels.size(); ++i) {
    script += PanelScript(columns, panels[i], i + 1 == panels.size());
  }
  script += "unset multiplot\n";
  RunGnuplot(script, png);
}

void WriteSpiderPlotPng(const std::string& title, const std::vector<std::string>& axes,
                        const std::vector<SpiderSeries>& series, double max_value,
                        const std::filesystem::path& png, int width, int height) {
  CheckSize(width, height);
  if (axes.size() < 3) throw std::invalid_argument("spider plot " + png.string() + ": needs at least 3 axes");
  if (series.empty()) throw std::invalid_argument("spider plot " + png.string() + ": no series");
  if (!(max_value > 0.0)) throw std::invalid_argument("spider plot " + png.string() + ": the range must be positive");
  std::string data;
  for (const SpiderSeries& s : series) {
    if (s.values.size() != axes.size())
      throw std::invalid_argument("spider plot " + png.string() + ": series '" + s.label + "' has " +
                                  std::to_string(s.values.size()) + " values for " + std::to_string(axes.size()) + " axes");
    std::string label = s.label;
    std::replace(label.begin(), label.end(), '"', '\'');
    data += "\"" + label + "\"";
    for (double v : s.values) {
      if (!(v >= 0.0 && v <= max_value))
        throw std::invalid_argument("spider plot " + png.string() + ": series '" + s.label + "' value " + FormatNumber(v) +
                                    " outside [0, " + FormatNumber(max_value) + "]");
      data += " " + FormatNumber(v);
    }
    data += "\n";
  }
  const std::string n = std::to_string(axes.size());
  std::string script = "set terminal pngcairo size " + std::to_string(width) + "," + std::to_string(height) +
                       " noenhanced font 'Sans,11' linewidth 1\n";
  script += "set output " + GnuplotString(png.string()) + "\n";
  script += "$DATA << EOD\n" + data + "EOD\n";
  script += "set spiderplot\n";
  script += "set style spiderplot fs transparent solid 0.15 border lw 2\n";
  script += "set for [p=1:" + n + "] paxis p range [0:" + FormatNumber(max_value) + "]\n";
  script += "set for [p=2:" + n + "] paxis p tics format ''\n";
  script += "set paxis 1 tics\n";
  for (std::size_t a = 0; a < axes.size(); ++a)
    script += "set paxis " + std::to_string(a + 1) + " label " + GnuplotString(axes[a]) + "\n";
  script += "set grid spiderplot lt -1 lc rgb '#c0c0c0' lw 1\n";
  script += "set key outside right top\n";
  script += "unset border\nunset tics\nset tmargin 5\n";
  script += "set title " + GnuplotString(title) + " offset 0,2\n";
  script += "plot for [i=2:" + std::to_string(axes.size() + 1) + "] $DATA using i:key(1)\n";
  RunGnuplot(script, png);
}

}  // namespace marionette
