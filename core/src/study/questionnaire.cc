#include "marionette/core/study/questionnaire.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "marionette/core/text/csv_fields.h"

namespace marionette::study {
namespace {


[[noreturn]] void Fail(const std::string& source, int line, const std::string& what) {
  throw std::invalid_argument(source + ":" + std::to_string(line) + ": " + what);
}

bool ParseNumber(const std::string& s, double* v) {
  if (s.empty()) return false;
  std::istringstream in(s);
  in >> *v;
  return in && (in >> std::ws).eof() && std::isfinite(*v);
}

bool IsInteger(double v) { return v == std::floor(v); }

// A condition label: letters, digits, '_' (no '-', which separates a comparison).
bool ValidLabel(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

int TlxIndex(std::string name) {  // case-insensitive ("Mental" = "mental")
  for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto& d = TlxDimensions();
  const auto it = std::find(d.begin(), d.end(), name);
  return it == d.end() ? -1 : static_cast<int>(it - d.begin());
}

}  // namespace

Stat Summarise(const std::vector<double>& x) {
  Stat s;
  s.n = static_cast<int>(x.size());
  if (x.empty()) return s;
  for (double v : x) s.mean += v;
  s.mean /= s.n;
  if (s.n > 1) {
    double ss = 0.0;
    for (double v : x) ss += (v - s.mean) * (v - s.mean);
    s.std = std::sqrt(ss / (s.n - 1));
  }
  return s;
}

const std::vector<std::string>& TlxDimensions() {
  static const std::vector<std::string> d = {"mental", "physical", "temporal", "performance", "effort", "frustration"};
  return d;
}

double SusScore(const std::vector<double>& a) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += i % 2 == 0 ? a[i] - 1.0 : 5.0 - a[i];
  return 2.5 * sum;
}

std::vector<AnswerRow> ParseAnswersCsv(const std::string& text, const std::string& source) {
  std::vector<AnswerRow> rows;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    line = std::string(TrimBlanks(line));
    if (line.empty()) continue;
    const std::vector<std::string> f = SplitCsvFields(line);
    if (!header) {
      if (f != std::vector<std::string>{"participant", "condition", "instrument", "item", "value"})
        Fail(source, number, "expected the header 'participant,condition,instrument,item,value', got '" + line + "'");
      header = true;
      continue;
    }
    if (f.size() != 5) Fail(source, number, "expected 5 comma-separated fields, got " + std::to_string(f.size()));
    AnswerRow r{f[0], f[1], f[2], f[3], 0.0, number};
    if (r.participant.empty()) Fail(source, number, "participant: expected a non-empty id");
    if (!ParseNumber(f[4], &r.value)) Fail(source, number, "value '" + f[4] + "': expected a number");
    const double v = r.value;
    if (r.instrument == "tlx") {
      if (!ValidLabel(r.condition)) Fail(source, number, "condition '" + r.condition + "': expected a condition such as A, B or C");
      if (TlxIndex(r.item) < 0)
        Fail(source, number, "item '" + r.item + "': expected mental, physical, temporal, performance, effort or frustration");
      if (v < 0 || v > 100) Fail(source, number, "value " + f[4] + ": expected a TLX rating in 0..100");
    } else if (r.instrument == "tlx_pair") {
      if (!r.condition.empty() && !ValidLabel(r.condition))
        Fail(source, number, "condition '" + r.condition + "': expected empty (all conditions) or a condition");
      const auto gt = r.item.find('>');
      if (gt == std::string::npos || TlxIndex(r.item.substr(0, gt)) < 0 || TlxIndex(r.item.substr(gt + 1)) < 0 ||
          TlxIndex(r.item.substr(0, gt)) == TlxIndex(r.item.substr(gt + 1)))
        Fail(source, number, "item '" + r.item + "': expected two different TLX dimensions as 'a>b' (e.g. mental>effort)");
      if (v != 0 && v != 1) Fail(source, number, "value " + f[4] + ": expected 1 (the first chosen) or 0");
    } else if (r.instrument == "sus") {
      if (!ValidLabel(r.condition)) Fail(source, number, "condition '" + r.condition + "': expected a condition such as A, B or C");
      double item = 0;
      if (!ParseNumber(r.item, &item) || !IsInteger(item) || item < 1 || item > 10)
        Fail(source, number, "item '" + r.item + "': expected a SUS item 1..10");
      if (!IsInteger(v) || v < 1 || v > 5) Fail(source, number, "value " + f[4] + ": expected a SUS answer 1..5");
    } else if (r.instrument == "pair") {
      const auto dash = r.condition.find('-');
      if (dash == std::string::npos || !ValidLabel(r.condition.substr(0, dash)) || !ValidLabel(r.condition.substr(dash + 1)) ||
          r.condition.substr(0, dash) == r.condition.substr(dash + 1))
        Fail(source, number, "condition '" + r.condition + "': expected a comparison such as A-B");
      double item = 0;
      if (!ParseNumber(r.item, &item) || !IsInteger(item) || item < 1 || item > 1000)
        Fail(source, number, "item '" + r.item + "': expected a question number 1, 2, ...");
      if (!IsInteger(v) || v < -3 || v > 3) Fail(source, number, "value " + f[4] + ": expected -3..3 on the 7-point scale");
    } else {
      Fail(source, number, "instrument '" + r.instrument + "': expected tlx, tlx_pair, sus or pair");
    }
    rows.push_back(std::move(r));
  }
  if (!header) Fail(source, 1, "expected the header 'participant,condition,instrument,item,value' (the file is empty)");
  return rows;
}

std::map<std::string, ConditionScores> ScoreAnswers(const std::vector<AnswerRow>& rows, const ScoringOptions& options,
                                                    const std::string& source) {
  using Key = std::pair<std::string, std::string>;  // participant, condition
  std::map<Key, std::map<std::string, const AnswerRow*>> tlx, sus;
  std::map<Key, std::map<std::pair<int, int>, const AnswerRow*>> weights;  // unordered pair -> row
  // participant -> comparison "X-Y" (X < Y) -> question -> (row, value on the X-Y scale)
  std::map<std::string, std::map<std::string, std::map<int, std::pair<const AnswerRow*, double>>>> pairs;
  std::set<std::string> conditions;
  auto duplicate = [&](const AnswerRow& r, const AnswerRow* first) {
    Fail(source, r.line, r.instrument + " " + r.item + " for participant " + r.participant +
                             (r.condition.empty() ? "" : ", condition " + r.condition) + " was already given on line " +
                             std::to_string(first->line));
  };
  for (const AnswerRow& r : rows) {
    if (r.instrument == "tlx" || r.instrument == "sus") {
      auto& m = (r.instrument == "tlx" ? tlx : sus)[{r.participant, r.condition}];
      const std::string item = r.instrument == "sus" ? std::to_string(static_cast<int>(std::stod(r.item)))
                                                     : TlxDimensions()[TlxIndex(r.item)];
      if (m.count(item)) duplicate(r, m[item]);
      m[item] = &r;
      conditions.insert(r.condition);
    } else if (r.instrument == "tlx_pair") {
      const auto gt = r.item.find('>');
      int a = TlxIndex(r.item.substr(0, gt)), b = TlxIndex(r.item.substr(gt + 1));
      auto& m = weights[{r.participant, r.condition}];
      const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
      if (m.count(key)) duplicate(r, m[key]);
      m[key] = &r;
    } else {
      const int q = static_cast<int>(std::stod(r.item));
      if (q > options.num_pair_questions)
        Fail(source, r.line, "item " + r.item + ": expected a question 1.." + std::to_string(options.num_pair_questions));
      // One comparison whichever way it is written: B-A is A-B with the scale flipped.
      const auto dash = r.condition.find('-');
      const std::string x = r.condition.substr(0, dash), y = r.condition.substr(dash + 1);
      const bool flipped = y < x;
      auto& m = pairs[r.participant][flipped ? y + "-" + x : r.condition];
      if (m.count(q)) duplicate(r, m[q].first);
      m[q] = {&r, flipped ? -r.value : r.value};
      conditions.insert(x);
      conditions.insert(y);
    }
  }
  // TLX weights per participant and scope: all 15 comparisons, each dimension counted when chosen.
  std::map<Key, std::vector<double>> weight_of;
  for (const auto& [key, m] : weights) {
    if (m.size() != 15)
      throw std::invalid_argument(source + ": participant " + key.first +
                                  (key.second.empty() ? "" : ", condition " + key.second) + ": tlx_pair has " +
                                  std::to_string(m.size()) + " of the 15 comparisons of the six TLX dimensions");
    std::vector<double> w(6, 0.0);
    for (const auto& [pair, row] : m) {
      const auto gt = row->item.find('>');
      const int first = TlxIndex(row->item.substr(0, gt)), second = TlxIndex(row->item.substr(gt + 1));
      w[row->value == 1 ? first : second] += 1.0;
      (void)pair;
    }
    weight_of[key] = w;
  }
  std::map<std::string, ConditionScores> out;
  for (const std::string& c : conditions) out[c];
  std::map<std::string, std::vector<double>> tlx_values, sus_values;
  for (const auto& [key, m] : tlx) {
    if (m.size() != 6)
      throw std::invalid_argument(source + ": participant " + key.first + ", condition " + key.second + ": tlx has " +
                                  std::to_string(m.size()) + " of the 6 dimensions");
    auto w = weight_of.find(key);
    if (w == weight_of.end()) w = weight_of.find({key.first, ""});
    double score = 0.0;
    for (int d = 0; d < 6; ++d) {
      const double rating = m.at(TlxDimensions()[d])->value;
      score += w != weight_of.end() ? w->second[d] * rating / 15.0 : rating / 6.0;
    }
    if (w != weight_of.end()) ++out[key.second].tlx_weighted;
    tlx_values[key.second].push_back(score);
  }
  for (const auto& [key, m] : sus) {
    if (m.size() != 10)
      throw std::invalid_argument(source + ": participant " + key.first + ", condition " + key.second + ": sus has " +
                                  std::to_string(m.size()) + " of the 10 items");
    std::vector<double> a;
    for (int i = 1; i <= 10; ++i) a.push_back(m.at(std::to_string(i))->value);
    sus_values[key.second].push_back(SusScore(a));
  }
  for (auto& [c, s] : out) {
    if (tlx_values.count(c)) s.tlx = Summarise(tlx_values[c]);
    if (sus_values.count(c)) s.sus = Summarise(sus_values[c]);
  }
  // One-vs-one questions: each participant gives each condition 0..3 per comparison it is in.
  if (!pairs.empty()) {
    for (auto& [c, s] : out)
      for (int q = 1; q <= options.num_pair_questions; ++q) s.pair_score[q] = 0.0;
    for (const auto& [participant, comparisons] : pairs) {
      for (const auto& [comparison, answers] : comparisons) {
        const auto dash = comparison.find('-');
        const std::string first = comparison.substr(0, dash), second = comparison.substr(dash + 1);
        for (const auto& [q, answer] : answers) {
          const double value = answer.second;
          if (value == 0) continue;
          const bool towards_first = value < 0;
          const bool positive = options.positive_questions.count(q) > 0;
          const std::string& gets = (towards_first == positive) ? first : second;
          out[gets].pair_score[q] += std::abs(value);
        }
      }
      (void)participant;
    }
    const double n = static_cast<double>(pairs.size());
    for (auto& [c, s] : out)
      for (auto& [q, v] : s.pair_score) v /= n;
  }
  return out;
}

}  // namespace marionette::study
