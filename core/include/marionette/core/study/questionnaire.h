#pragma once
// User-study questionnaire scoring as in the thesis's haptics study [T 5.4]: NASA-TLX (weighted
// by the 15 pairwise comparisons), SUS, and the 7-point one-vs-one comparison questions scored
// 0..6 per condition. Input is the long-format answers table (one answer per row):
//
//   participant,condition,instrument,item,value
//
//   tlx       condition, item mental|physical|temporal|performance|effort|frustration, value 0-100
//   tlx_pair  item "a>b" (two TLX dimensions), value 1 if a was chosen as the larger source of
//             workload, 0 if b; condition empty = the weights apply to all that participant's
//             conditions (the thesis asked once, at the end), or a condition's own weights
//   sus       condition, item 1..10, value 1..5
//   pair      condition "X-Y" (a comparison), item 1..N (N = ScoringOptions::num_pair_questions),
//             value -3..3: negative = towards X, 0 = neutral (no score)
//
// Parsing and scoring throw std::invalid_argument with "SOURCE:LINE: what was expected" for a
// malformed row and "SOURCE: participant P, condition C: ..." for an incomplete answer set.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace marionette::study {

struct AnswerRow {
  std::string participant, condition, instrument, item;
  double value = 0.0;
  int line = 0;  // 1-based line in the source (the header is line 1)
};

// The six NASA-TLX dimensions, in the usual order.
const std::vector<std::string>& TlxDimensions();

std::vector<AnswerRow> ParseAnswersCsv(const std::string& text, const std::string& source);

struct ScoringOptions {
  int num_pair_questions = 12;
  // Questions where the chosen condition is the better one; the others are negative (the
  // condition not chosen gets the points). Thesis: 1, 3, 5, 7, 9, 11, 12.
  std::set<int> positive_questions = {1, 3, 5, 7, 9, 11, 12};
};

struct Stat {
  double mean = 0.0;
  double std = 0.0;  // sample standard deviation (n - 1); 0 for one participant
  int n = 0;
};
// Mean and sample standard deviation of `x` (all zero when empty).
Stat Summarise(const std::vector<double>& x);

struct ConditionScores {
  std::optional<Stat> tlx;  // weighted workload 0-100 (raw TLX, the plain mean, without weights)
  std::optional<Stat> sus;  // 0-100
  std::map<int, double> pair_score;  // question -> mean over participants of 0..6; empty: no pairs
  int tlx_weighted = 0;              // participants whose TLX used pairwise weights
};

std::map<std::string, ConditionScores> ScoreAnswers(const std::vector<AnswerRow>& rows, const ScoringOptions& options,
                                                    const std::string& source);

// SUS score 0-100 from the ten answers (1-5): 2.5 (sum over odd items of (v - 1) + sum over even
// items of (5 - v)).
double SusScore(const std::vector<double>& answers);

}  // namespace marionette::study
