#include "marionette/report/html_report.h"

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>

namespace marionette {
namespace {

using Json = nlohmann::ordered_json;  // keeps the summary's key order

constexpr char kStyle[] = R"(
:root { --ink: #1d2330; --muted: #5b6475; --line: #dde1e8; --accent: #2b6cb0; }
* { box-sizing: border-box; }
body { margin: 0; font: 15px/1.5 system-ui, -apple-system, "Segoe UI", Roboto,
       "DejaVu Sans", sans-serif; color: var(--ink); background: #f5f6f8; }
main { max-width: 1040px; margin: 0 auto; padding: 28px 24px 48px; }
h1 { font-size: 26px; margin: 0 0 4px; }
h2 { font-size: 18px; margin: 32px 0 10px; padding-bottom: 4px;
     border-bottom: 1px solid var(--line); }
p.description { color: var(--muted); margin: 4px 0 0; white-space: pre-wrap; }
section.card { background: #fff; border: 1px solid var(--line); border-radius: 8px;
               padding: 16px 20px; margin-top: 16px; }
table { border-collapse: collapse; width: 100%; font-variant-numeric: tabular-nums; }
th, td { text-align: left; padding: 6px 10px; border-bottom: 1px solid var(--line);
         vertical-align: top; font-family: ui-monospace, "DejaVu Sans Mono", monospace;
         font-size: 13px; }
th { width: 34%; font-weight: 600; color: var(--muted); }
td { word-break: break-word; }
tr:last-child th, tr:last-child td { border-bottom: none; }
figure { margin: 0 0 20px; }
figure img { display: block; max-width: 100%; height: auto; border: 1px solid var(--line);
             border-radius: 4px; background: #fff; }
figcaption { color: var(--muted); font-size: 13px; margin-top: 6px; }
video { display: block; max-width: 100%; border-radius: 4px; background: #000; }
ul.files { margin: 0; padding-left: 20px; }
a { color: var(--accent); }
.missing { color: #b03030; }
.size { color: var(--muted); font-size: 12px; }
)";

// `path` as written in the page: relative to `dir` when inside it, '/'-separated, with the
// characters that are special in a URL percent-encoded.
std::string Href(const std::filesystem::path& dir, const std::filesystem::path& path) {
  std::filesystem::path relative = path;
  if (path.is_absolute()) {
    const std::filesystem::path inside = path.lexically_normal().lexically_relative(
        std::filesystem::absolute(dir).lexically_normal());
    if (!inside.empty() && *inside.begin() != "..") relative = inside;
  }
  std::string href;
  for (unsigned char c : relative.generic_string()) {
    if (std::isalnum(c) || std::strchr("/._-~", c) != nullptr) {
      href += static_cast<char>(c);
    } else {
      char encoded[4];
      std::snprintf(encoded, sizeof(encoded), "%%%02X", c);
      href += encoded;
    }
  }
  return EscapeHtml(href);
}

std::filesystem::path Resolve(const std::filesystem::path& dir, const std::filesystem::path& path) {
  return path.is_absolute() ? path : dir / path;
}

std::string HumanSize(std::uintmax_t bytes) {
  char buffer[32];
  if (bytes < 1024) {
    std::snprintf(buffer, sizeof(buffer), "%ju B", bytes);
  } else if (bytes < 1024 * 1024) {
    std::snprintf(buffer, sizeof(buffer), "%.1f KiB", bytes / 1024.0);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%.1f MiB", bytes / (1024.0 * 1024.0));
  }
  return buffer;
}

// Rows "key", "value" of a JSON object, nested objects flattened into dotted keys.
void FlattenSummary(const Json& value, const std::string& prefix,
                    std::vector<std::pair<std::string, std::string>>* rows) {
  if (value.is_object() && !value.empty()) {
    for (const auto& [key, item] : value.items()) {
      FlattenSummary(item, prefix.empty() ? key : prefix + "." + key, rows);
    }
  } else if (value.is_string()) {
    rows->emplace_back(prefix, value.get<std::string>());
  } else if (value.is_number_float()) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.6g", value.get<double>());
    rows->emplace_back(prefix, buffer);
  } else {
    rows->emplace_back(prefix, value.dump());
  }
}

Json ParseSummary(const std::filesystem::path& dir, const ReportContent& content) {
  std::string text = content.summary_json;
  std::string source = "ReportContent::summary_json";
  if (text.empty()) {
    const std::filesystem::path file = dir / "summary.json";
    if (!std::filesystem::exists(file)) return Json::object();
    std::ifstream in(file);
    std::stringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
    source = file.string();
  }
  Json summary;
  try {
    summary = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw std::invalid_argument("WriteHtmlReport: " + source + " is not valid JSON: " + e.what());
  }
  if (!summary.is_object()) {
    throw std::invalid_argument("WriteHtmlReport: " + source + " must be a JSON object, got " +
                                std::string(summary.type_name()));
  }
  return summary;
}

}  // namespace

std::string EscapeHtml(const std::string& text) {
  std::string escaped;
  escaped.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&#39;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

std::filesystem::path WriteHtmlReport(const std::filesystem::path& dir,
                                      const ReportContent& content) {
  const Json summary = ParseSummary(dir, content);
  std::ostringstream html;
  const std::string title = content.title.empty() ? "Mission report" : content.title;

  // Head and title.
  html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
       << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       << "<title>" << EscapeHtml(title) << "</title>\n<style>" << kStyle << "</style>\n"
       << "</head>\n<body>\n<main>\n<h1>" << EscapeHtml(title) << "</h1>\n";
  if (!content.description.empty()) {
    html << "<p class=\"description\">" << EscapeHtml(content.description) << "</p>\n";
  }

  // Summary table.
  std::vector<std::pair<std::string, std::string>> rows;
  FlattenSummary(summary, "", &rows);
  if (!rows.empty()) {
    html << "<h2>Summary</h2>\n<section class=\"card\">\n<table>\n";
    for (const auto& [key, value] : rows) {
      html << "<tr><th>" << EscapeHtml(key) << "</th><td>" << EscapeHtml(value) << "</td></tr>\n";
    }
    html << "</table>\n</section>\n";
  }

  // Video.
  std::filesystem::path video = content.video;
  if (video.empty() && std::filesystem::exists(dir / "video.mp4")) video = "video.mp4";
  if (!video.empty()) {
    html << "<h2>Video</h2>\n<section class=\"card\">\n";
    if (std::filesystem::exists(Resolve(dir, video))) {
      html << "<video controls preload=\"metadata\" src=\"" << Href(dir, video)
           << "\">Your browser cannot play <a href=\"" << Href(dir, video) << "\">"
           << EscapeHtml(video.filename().string()) << "</a>.</video>\n";
    } else {
      html << "<p class=\"missing\">missing: " << EscapeHtml(video.string()) << "</p>\n";
    }
    html << "</section>\n";
  }

  // Figures.
  if (!content.figures.empty()) {
    html << "<h2>Plots</h2>\n<section class=\"card\">\n";
    for (const ReportFigure& figure : content.figures) {
      html << "<figure>\n";
      if (std::filesystem::exists(Resolve(dir, figure.image))) {
        html << "<a href=\"" << Href(dir, figure.image) << "\"><img src=\""
             << Href(dir, figure.image) << "\" alt=\"" << EscapeHtml(figure.caption) << "\"></a>\n";
      } else {
        html << "<p class=\"missing\">missing: " << EscapeHtml(figure.image.string()) << "</p>\n";
      }
      if (!figure.caption.empty()) {
        html << "<figcaption>" << EscapeHtml(figure.caption) << "</figcaption>\n";
      }
      html << "</figure>\n";
    }
    html << "</section>\n";
  }

  // Data files.
  if (!content.data_files.empty()) {
    html << "<h2>Data</h2>\n<section class=\"card\">\n<ul class=\"files\">\n";
    for (const std::filesystem::path& file : content.data_files) {
      std::error_code error;
      const auto size = std::filesystem::file_size(Resolve(dir, file), error);
      if (error) {
        html << "<li class=\"missing\">missing: " << EscapeHtml(file.string()) << "</li>\n";
      } else {
        html << "<li><a href=\"" << Href(dir, file) << "\">" << EscapeHtml(file.filename().string())
             << "</a> <span class=\"size\">" << HumanSize(size) << "</span></li>\n";
      }
    }
    html << "</ul>\n</section>\n";
  }
  html << "</main>\n</body>\n</html>\n";

  // Write the page.
  std::error_code ignored;
  std::filesystem::create_directories(dir, ignored);
  const std::filesystem::path page = dir / "report.html";
  std::ofstream out(page, std::ios::binary);
  out << html.str();
  out.close();
  if (!out) {
    throw std::runtime_error("WriteHtmlReport: cannot write " + page.string() + ": " +
                             std::strerror(errno));
  }
  return page;
}

}  // namespace marionette
