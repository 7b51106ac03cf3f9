// Specification of WriteHtmlReport: one self-contained page linking the mission's outputs.

#include "marionette/report/html_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace marionette {
namespace {

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "the page does not contain '" << part << "'";
}

class HtmlReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("marionette_html_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "plots");
    for (const char* file : {"plots/q_1.png", "plots/force.png", "video.mp4", "joints.csv"}) {
      std::ofstream(dir_ / file) << "data";
    }
  }

  std::string WriteAndRead(const ReportContent& content) {
    const std::filesystem::path page = WriteHtmlReport(dir_, content);
    EXPECT_EQ(page, dir_ / "report.html");
    std::ifstream in(page);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  std::filesystem::path dir_;
};

TEST_F(HtmlReportTest, ContainsSummaryPlotsVideoAndDataLinks) {
  ReportContent content;
  content.title = "Peg in hole, trial 3";
  content.summary_json = R"({"success": true, "duration_s": 12.5, "actions": 4})";
  content.figures = {{"plots/q_1.png", "Joint 1 tracking"}, {dir_ / "plots" / "force.png", ""}};
  content.data_files = {"joints.csv"};
  const std::string html = WriteAndRead(content);
  EXPECT_TRUE(Contains(html, "<title>Peg in hole, trial 3</title>"));
  EXPECT_TRUE(Contains(html, "<th>success</th><td>true</td>"));
  EXPECT_TRUE(Contains(html, "<th>duration_s</th><td>12.5</td>"));
  EXPECT_TRUE(Contains(html, "<img src=\"plots/q_1.png\""));
  EXPECT_TRUE(Contains(html, "<img src=\"plots/force.png\""));  // absolute path made relative
  EXPECT_TRUE(Contains(html, "<figcaption>Joint 1 tracking</figcaption>"));
  EXPECT_TRUE(Contains(html, "<video controls preload=\"metadata\" src=\"video.mp4\""));
  EXPECT_TRUE(Contains(html, "<a href=\"joints.csv\">joints.csv</a>"));
  // Self-contained: no external resources.
  EXPECT_FALSE(Contains(html, "http://"));
  EXPECT_FALSE(Contains(html, "https://"));
  EXPECT_FALSE(Contains(html, "<script"));
  EXPECT_FALSE(Contains(html, "<link"));
}

TEST_F(HtmlReportTest, EscapesMarkupInTitleKeysAndValues) {
  ReportContent content;
  content.title = "a <b> & 'c'";
  content.summary_json = R"({"note": "x < y", "<key>": "\"q\""})";
  const std::string html = WriteAndRead(content);
  EXPECT_TRUE(Contains(html, "<h1>a &lt;b&gt; &amp; &#39;c&#39;</h1>"));
  EXPECT_TRUE(Contains(html, "<td>x &lt; y</td>"));
  EXPECT_TRUE(Contains(html, "<th>&lt;key&gt;</th><td>&quot;q&quot;</td>"));
  EXPECT_FALSE(Contains(html, "x < y"));
}

TEST_F(HtmlReportTest, FlattensNestedSummaryInFileOrder) {
  ReportContent content;
  content.summary_json = R"({"z_first": 1, "error": {"max_m": 0.0012345678, "rms_m": 2e-4},
                             "phases": ["approach", "insert"]})";
  const std::string html = WriteAndRead(content);
  EXPECT_TRUE(Contains(html, "<th>error.max_m</th><td>0.00123457</td>"));
  EXPECT_TRUE(Contains(html, "<th>phases</th><td>[&quot;approach&quot;,&quot;insert&quot;]</td>"));
  EXPECT_LT(html.find("z_first"), html.find("error.max_m"));
}

TEST_F(HtmlReportTest, ReadsSummaryJsonFromDirectoryWhenNoneGiven) {
  std::ofstream(dir_ / "summary.json") << R"({"mission": "reach"})";
  ReportContent content;
  content.title = "Reach";
  const std::string html = WriteAndRead(content);
  EXPECT_TRUE(Contains(html, "<th>mission</th><td>reach</td>"));
  EXPECT_TRUE(Contains(html, "src=\"video.mp4\""));  // found in the directory too
}

TEST_F(HtmlReportTest, MarksMissingFilesInsteadOfLinkingThem) {
  ReportContent content;
  content.figures = {{"plots/absent.png", "never drawn"}};
  content.data_files = {"absent.csv"};
  const std::string html = WriteAndRead(content);
  EXPECT_TRUE(Contains(html, "missing: plots/absent.png"));
  EXPECT_TRUE(Contains(html, "missing: absent.csv"));
  EXPECT_FALSE(Contains(html, "<img src=\"plots/absent.png\""));
}

TEST_F(HtmlReportTest, EncodesSpecialCharactersInPaths) {
  std::ofstream(dir_ / "run 1 & 2.csv") << "t\n";
  ReportContent content;
  content.data_files = {"run 1 & 2.csv"};
  const std::string html = WriteAndRead(content);
  EXPECT_TRUE(Contains(html, "<a href=\"run%201%20%26%202.csv\">run 1 &amp; 2.csv</a>"));
}

TEST_F(HtmlReportTest, RejectsSummaryThatIsNotAJsonObject) {
  ReportContent content;
  content.summary_json = "[1, 2]";
  try {
    WriteHtmlReport(dir_, content);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "must be a JSON object, got array"));
  }
  content.summary_json = "{\"a\": ";
  EXPECT_THROW(WriteHtmlReport(dir_, content), std::invalid_argument);
}

}  // namespace
}  // namespace marionette
