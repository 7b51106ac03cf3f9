// `marionette study score`: questionnaire scoring of a user study (wiring only).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "cli_args.h"
#include "commands.h"
#include "marionette/core/study/questionnaire.h"
#include "marionette/report/plot.h"

namespace marionette::cli {
namespace {

constexpr const char* kUsage = R"(usage: marionette study score --answers FILE.csv --out DIR [--questions 12]
                              [--positive 1,3,5,7,9,11,12]

Scores a user study's questionnaires as the thesis does (§5.4). FILE.csv is long format, one
answer per row, header participant,condition,instrument,item,value:
  tlx       condition A|B|C, item mental|physical|temporal|performance|effort|frustration, 0-100
  tlx_pair  item a>b (two TLX dimensions), 1 if a was the larger source of workload else 0;
            condition empty = the weights apply to all of that participant's conditions
  sus       condition, item 1..10, value 1..5
  pair      condition A-B|A-C|B-C, item 1..12, value -3..3 (negative = towards the first)
Positive questions (--positive) give |value| to the chosen condition, the others to the other
one; each condition's score per question is 0..6, averaged over participants. Weighted
workload = sum(w_i r_i) / 15 (the plain mean of the six ratings for a participant without
weights).
Writes DIR/scores.json {"conditions":{"A":{"tlx":{"mean","std"},"sus":{...},"pair_score":{"1":..}}}}
(std: sample standard deviation) and DIR/pair_scores.png (spider plot); prints a table.
)";

}  // namespace

int RunStudyCommand(const std::vector<std::string>& argv) {
  if (argv.empty() || argv[0] != "score") {
    std::cout << kUsage;
    return argv.empty() || argv[0] == "--help" || argv[0] == "-h" ? (argv.empty() ? 2 : 0) : 2;
  }
  const Args args = Parse({argv.begin() + 1, argv.end()}, {"--answers", "--out", "--questions", "--positive"}, {});
  if (args.help || !args.Has("--answers") || !args.Has("--out")) {
    std::cout << kUsage;
    return args.help ? 0 : 2;
  }
  const std::filesystem::path answers = args.Get("--answers"), out = args.Get("--out");
  study::ScoringOptions options;
  const long questions = args.GetInt("--questions", options.num_pair_questions);
  if (questions < 1 || questions > 50) throw std::invalid_argument("--questions: expected 1..50");
  options.num_pair_questions = static_cast<int>(questions);
  if (args.Has("--positive")) {
    options.positive_questions.clear();
    for (double q : ParseNumberList("--positive", args.Get("--positive"))) {
      if (!(q >= 1 && q <= questions) || q != std::floor(q))
        throw std::invalid_argument("--positive: question " + std::to_string(q) + " is not in 1.." + std::to_string(questions));
      options.positive_questions.insert(static_cast<int>(q));
    }
  }
  std::ifstream in(answers);
  if (!in) throw std::runtime_error(answers.string() + ": cannot read the answers file");
  std::stringstream text;
  text << in.rdbuf();
  const auto scores = study::ScoreAnswers(study::ParseAnswersCsv(text.str(), answers.string()), options, answers.string());

  nlohmann::json json = {{"conditions", nlohmann::json::object()}};
  std::vector<SpiderSeries> spider;
  std::vector<std::string> axes;
  for (int q = 1; q <= options.num_pair_questions; ++q) axes.push_back("Q" + std::to_string(q));
  std::cout << std::left << std::setw(10) << "condition" << std::setw(22) << "NASA-TLX (mean+-std)" << std::setw(20)
            << "SUS (mean+-std)" << "pair score (sum over questions)\n";
  for (const auto& [name, s] : scores) {
    nlohmann::json c = nlohmann::json::object();
    auto stat = [](const study::Stat& st) { return nlohmann::json{{"mean", st.mean}, {"std", st.std}, {"n", st.n}}; };
    if (s.tlx) c["tlx"] = stat(*s.tlx);
    if (s.sus) c["sus"] = stat(*s.sus);
    double total = 0.0;
    if (!s.pair_score.empty()) {
      nlohmann::json p = nlohmann::json::object();
      SpiderSeries series{name, {}};
      for (const auto& [q, v] : s.pair_score) {
        p[std::to_string(q)] = v;
        series.values.push_back(v);
        total += v;
      }
      c["pair_score"] = p;
      spider.push_back(series);
    }
    json["conditions"][name] = c;
    auto cell = [](const std::optional<study::Stat>& st) {
      std::ostringstream o;
      if (st) o << std::fixed << std::setprecision(1) << st->mean << " +- " << st->std << " (n " << st->n << ")";
      else o << "-";
      return o.str();
    };
    std::cout << std::setw(10) << name << std::setw(22) << cell(s.tlx) << std::setw(20) << cell(s.sus);
    if (s.pair_score.empty()) std::cout << "-\n";
    else std::cout << std::fixed << std::setprecision(2) << total << "\n";
  }
  std::filesystem::create_directories(out);
  std::ofstream(out / "scores.json") << json.dump(2) << "\n";
  if (!spider.empty())
    WriteSpiderPlotPng("One-vs-one comparison scores per question (0..6, mean over participants)", axes, spider, 6.0,
                       out / "pair_scores.png");
  std::cout << "wrote " << (out / "scores.json").string() << (spider.empty() ? "" : " and pair_scores.png") << "\n";
  return 0;
}

}  // namespace marionette::cli
