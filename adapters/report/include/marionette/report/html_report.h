#pragma once
// A mission's report: one self-contained page `report.html` in the mission's output directory,
// with the mission title, a table of the summary's key/values, the plots, the video and links to
// the data files. The page uses no external resources (inline CSS, no scripts, no network);
// images, video and data are referenced by paths relative to the directory, so the directory
// can be moved or archived as a whole. All text is HTML-escaped.

#include <filesystem>
#include <string>
#include <vector>

namespace marionette {

struct ReportFigure {
  std::filesystem::path image;  // PNG, relative to the report directory (or absolute inside it)
  std::string caption;
};

struct ReportContent {
  std::string title;        // mission title
  std::string description;  // plain-text paragraph under the title; may be empty
  // The summary as a JSON object; nested objects are shown as dotted keys ("error.max_m"),
  // arrays and scalars as compact JSON, strings as they are. Empty = read `summary.json` from
  // the report directory if it exists.
  std::string summary_json;
  std::vector<ReportFigure> figures;
  std::vector<std::filesystem::path> data_files;  // CSV and other files to link
  // The video; empty = `video.mp4` in the report directory if it exists.
  std::filesystem::path video;
};

// Writes `dir`/report.html (creating `dir`) and returns its path. Figures or files that do not
// exist are listed as missing rather than linked. Throws std::invalid_argument when the summary
// is not a JSON object (the message gives the parse error) and std::runtime_error naming the
// path when the page cannot be written.
std::filesystem::path WriteHtmlReport(const std::filesystem::path& dir,
                                      const ReportContent& content);

// `text` with & < > " ' replaced by character references.
std::string EscapeHtml(const std::string& text);

}  // namespace marionette
