#include "marionette/core/study/questionnaire.h"
#include "marionette/core/text/csv_fields.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace marionette::study {
namespace {

// 15 comparisons where `favourite` wins every one it is in and, among the others, the earlier
// dimension wins: weights favourite 5, then 4, 3, 2, 1, 0 in order.
std::string Weights(const std::string& participant, const std::string& condition, const std::string& favourite) {
  std::vector<std::string> order = {favourite};
  for (const std::string& d : TlxDimensions())
    if (d != favourite) order.push_back(d);
  std::ostringstream out;
  for (int a = 0; a < 6; ++a)
    for (int b = a + 1; b < 6; ++b)  // write half of them as "later>earlier" with 0
      if ((a + b) % 2) out << participant << "," << condition << ",tlx_pair," << order[a] << ">" << order[b] << ",1\n";
      else out << participant << "," << condition << ",tlx_pair," << order[b] << ">" << order[a] << ",0\n";
  return out.str();
}

std::string Tlx(const std::string& p, const std::string& c, const std::vector<int>& r) {
  std::ostringstream out;
  for (int d = 0; d < 6; ++d) out << p << "," << c << ",tlx," << TlxDimensions()[d] << "," << r[d] << "\n";
  return out.str();
}

std::string Sus(const std::string& p, const std::string& c, int odd, int even) {
  std::ostringstream out;
  for (int i = 1; i <= 10; ++i) out << p << "," << c << ",sus," << i << "," << (i % 2 ? odd : even) << "\n";
  return out.str();
}

const char* kHeader = "participant,condition,instrument,item,value\n";

TEST(Questionnaire, ScoresTlxSusAndPairsAsTheThesis) {
  std::string csv = kHeader;
  csv += Weights("p1", "", "mental");  // p1: one set for all conditions
  csv += Tlx("p1", "A", {60, 10, 20, 30, 40, 50});
  csv += Tlx("p1", "B", {30, 30, 30, 30, 30, 30});
  csv += Weights("p2", "A", "physical");  // p2: per-condition weights for A only; B raw
  csv += Tlx("p2", "A", {0, 90, 0, 0, 0, 0});
  csv += Tlx("p2", "B", {12, 24, 36, 48, 60, 72});
  csv += Sus("p1", "A", 5, 1) + Sus("p2", "A", 3, 3) + Sus("p1", "B", 4, 2);
  // Comparisons: p1 prefers A over B strongly on question 1 (positive) and says A is more
  // tiring on question 2 (negative: B gets the points); p2 answers B-C neutrally and C on q1.
  csv += "p1,A-B,pair,1,-3\np1,A-B,pair,2,-2\np1,A-C,pair,1,1\np2,B-C,pair,1,2\np2,B-C,pair,3,0\n";
  const auto scores = ScoreAnswers(ParseAnswersCsv(csv, "answers.csv"), ScoringOptions{}, "answers.csv");
  ASSERT_EQ(scores.size(), 3u);
  // p1 A: weights mental 5, physical 4, temporal 3, performance 2, effort 1, frustration 0.
  const double p1a = (5 * 60 + 4 * 10 + 3 * 20 + 2 * 30 + 1 * 40 + 0 * 50) / 15.0;
  const double p2a = 5 * 90 / 15.0;  // physical weight 5
  const ConditionScores& a = scores.at("A");
  ASSERT_TRUE(a.tlx.has_value());
  EXPECT_NEAR(a.tlx->mean, (p1a + p2a) / 2, 1e-12);
  EXPECT_NEAR(a.tlx->std, std::abs(p1a - p2a) / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(a.tlx->n, 2);
  EXPECT_EQ(a.tlx_weighted, 2);
  const ConditionScores& b = scores.at("B");
  EXPECT_NEAR(b.tlx->mean, (30.0 + (12 + 24 + 36 + 48 + 60 + 72) / 6.0) / 2, 1e-12);  // p1 weighted flat = 30; p2 raw
  EXPECT_EQ(b.tlx_weighted, 1);
  EXPECT_NEAR(a.sus->mean, (100.0 + 50.0) / 2, 1e-12);
  EXPECT_NEAR(b.sus->mean, 75.0, 1e-12);
  EXPECT_DOUBLE_EQ(b.sus->std, 0.0);
  EXPECT_FALSE(scores.at("C").tlx.has_value());
  // Pair scores, averaged over the two participants who answered comparisons.
  EXPECT_DOUBLE_EQ(a.pair_score.at(1), 3.0 / 2);  // p1 A-B q1 -3 -> A 3; p1 A-C q1 +1 -> C
  EXPECT_DOUBLE_EQ(scores.at("C").pair_score.at(1), (1.0 + 2.0) / 2);
  EXPECT_DOUBLE_EQ(b.pair_score.at(2), 2.0 / 2);  // negative question: the other one gets it
  EXPECT_DOUBLE_EQ(a.pair_score.at(2), 0.0);
  EXPECT_DOUBLE_EQ(b.pair_score.at(3), 0.0);  // neutral
  EXPECT_EQ(a.pair_score.size(), 12u);
}

TEST(Questionnaire, DimensionNamesAreCaseInsensitive) {
  std::string csv = kHeader;
  csv += "p1,A,tlx,Mental,60\np1,A,tlx,PHYSICAL,0\np1,A,tlx,temporal,0\np1,A,tlx,performance,0\n"
         "p1,A,tlx,effort,0\np1,A,tlx,Frustration,0\n";
  const auto scores = ScoreAnswers(ParseAnswersCsv(csv, "a.csv"), ScoringOptions{}, "a.csv");
  EXPECT_DOUBLE_EQ(scores.at("A").tlx->mean, 10.0);  // raw TLX: 60 / 6
}

TEST(Questionnaire, SusScoreIsTheStandardOne) {
  EXPECT_DOUBLE_EQ(SusScore({5, 1, 5, 1, 5, 1, 5, 1, 5, 1}), 100.0);
  EXPECT_DOUBLE_EQ(SusScore({1, 5, 1, 5, 1, 5, 1, 5, 1, 5}), 0.0);
  EXPECT_DOUBLE_EQ(SusScore({4, 2, 4, 2, 3, 3, 4, 2, 4, 1}), 72.5);
}

void ExpectError(const std::string& csv, const std::string& fragment) {
  try {
    ScoreAnswers(ParseAnswersCsv(csv, "f.csv"), ScoringOptions{}, "f.csv");
    ADD_FAILURE() << "accepted:\n" << csv;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Questionnaire, MalformedRowsNameTheLineAndWhatWasExpected) {
  ExpectError("participant,cond,instrument,item,value\n", "f.csv:1: expected the header");
  ExpectError("", "f.csv:1: expected the header");
  ExpectError(std::string(kHeader) + "p1,A,tlx,mental,101\n", "f.csv:2: value 101: expected a TLX rating in 0..100");
  ExpectError(std::string(kHeader) + "p1,A,tlx,boredom,10\n", "f.csv:2: item 'boredom'");
  ExpectError(std::string(kHeader) + "p1,A,sus,11,3\n", "f.csv:2: item '11': expected a SUS item 1..10");
  ExpectError(std::string(kHeader) + "p1,A,sus,1,6\n", "f.csv:2: value 6: expected a SUS answer 1..5");
  ExpectError(std::string(kHeader) + "p1,A,pair,1,2\n", "f.csv:2: condition 'A': expected a comparison such as A-B");
  ExpectError(std::string(kHeader) + "p1,A-B,pair,1,4\n", "f.csv:2: value 4: expected -3..3");
  ExpectError(std::string(kHeader) + "p1,A-B,pair,13,1\n", "f.csv:2: item 13: expected a question 1..12");
  ExpectError(std::string(kHeader) + "p1,A,tlx,mental,x\n", "f.csv:2: value 'x': expected a number");
  ExpectError(std::string(kHeader) + "p1,A,tlx,mental\n", "f.csv:2: expected 5 comma-separated fields, got 4");
  ExpectError(std::string(kHeader) + "p1,A,nasa,mental,1\n", "f.csv:2: instrument 'nasa'");
  ExpectError(std::string(kHeader) + "\np1,,tlx_pair,mental>mental,1\n", "f.csv:3: item 'mental>mental'");
  ExpectError(std::string(kHeader) + "p1,A,sus,1,3\np1,A,sus,1,4\n", "f.csv:3: sus 1 for participant p1, condition A was already given on line 2");
  ExpectError(std::string(kHeader) + "p1,A,tlx,mental,1\n", "participant p1, condition A: tlx has 1 of the 6");
  ExpectError(std::string(kHeader) + "p1,,tlx_pair,mental>effort,1\n" + Tlx("p1", "A", {1, 2, 3, 4, 5, 6}),
              "participant p1: tlx_pair has 1 of the 15 comparisons");
}

TEST(Questionnaire, AComparisonWrittenBothWaysIsOneComparison) {
  const std::string csv = std::string(kHeader) + "p1,B-A,pair,1,3\np2,A-B,pair,1,-2\n";
  const auto scores = ScoreAnswers(ParseAnswersCsv(csv, "a.csv"), ScoringOptions{}, "a.csv");
  EXPECT_DOUBLE_EQ(scores.at("A").pair_score.at(1), (3.0 + 2.0) / 2);  // B-A +3 is towards A
  EXPECT_DOUBLE_EQ(scores.at("B").pair_score.at(1), 0.0);
  ExpectError(std::string(kHeader) + "p1,A-B,pair,1,-3\np1,B-A,pair,1,3\n", "f.csv:3: pair 1 for participant p1, condition B-A was already given on line 2");
}

// The line splitter the hand-written formats share (core/text/csv_fields.h).
TEST(CsvFields, FieldsAreTrimmedAndATrailingCommaIsAnEmptyField) {
  EXPECT_EQ(TrimBlanks(" \t a b \r"), "a b");
  EXPECT_EQ(SplitCsvFields(" a , b,c "), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(SplitCsvFields("a,,b,"), (std::vector<std::string>{"a", "", "b", ""}));
  EXPECT_TRUE(SplitCsvFields("").empty());
}

}  // namespace
}  // namespace marionette::study
