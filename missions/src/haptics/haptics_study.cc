#include "marionette/missions/haptics_study.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "marionette/core/study/questionnaire.h"
#include "marionette/missions/mission.h"
#include "marionette/report/plot.h"

namespace marionette {
namespace {

constexpr std::array<const char*, 3> kConditions = {"A", "B", "C"};

std::string Fixed(double v, int digits) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

using study::Stat;
using study::Summarise;

// {"mean", "std"}; nulls without samples.
nlohmann::json StatJson(const Stat& s) {
  if (s.n == 0) return {{"mean", nullptr}, {"std", nullptr}};
  return {{"mean", s.mean}, {"std", s.std}};
}

std::string MeanStd(const Stat& s) { return s.n == 0 ? "—" : Fixed(s.mean, 1) + " ± " + Fixed(s.std, 1); }

}  // namespace

nlohmann::json RunHapticsStudy(const HapticsStudyOptions& o) {
  if (o.trials < 1 || o.trials > 200) throw std::invalid_argument("haptics study: --trials must be 1..200");
  std::filesystem::create_directories(o.out_dir);
  Mission& mission = FindMission("haptic-bottle");
  nlohmann::json table = nlohmann::json::array();
  std::map<std::string, std::vector<double>> time_by_trial;  // in trial order; -1: the button never pressed
  std::map<std::string, int> failures, successes, presses, messages;
  std::ofstream csv(o.out_dir / "trials.csv");
  csv << "trial,seed,condition,completion_time_s,failures,success,button_presses,voice_commands,haptic_messages_sent\n";
  for (int t = 0; t < o.trials; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::string condition = kConditions[(t + k) % 3];  // ABC, BCA, CAB, ...
      MissionOptions run;
      run.data_dir = o.data_dir;
      run.seed = o.first_seed + static_cast<std::uint64_t>(t);
      char name[32];
      std::snprintf(name, sizeof(name), "trial-%02d", t + 1);
      run.out_dir = o.out_dir / condition / name;
      run.flags = {{"--condition", condition}};
      const nlohmann::json s = mission.Run(run);
      const bool ok = s.value("success", false);
      const double time = s.value("completion_time_s", -1.0);
      const int fails = s.value("failures", 0);
      successes[condition] += ok;
      failures[condition] += fails;
      presses[condition] += s.value("button_presses", 0);
      messages[condition] += s.value("haptic_messages_sent", 0);
      time_by_trial[condition].push_back(time);
      table.push_back({{"trial", t + 1}, {"seed", run.seed}, {"condition", condition}, {"completion_time_s", time},
                       {"failures", fails}, {"success", ok},
                       {"failed_checks", s.value("failed_checks", nlohmann::json::array())},
                       {"button_presses", s.value("button_presses", 0)}, {"voice_commands", s.value("voice_commands", 0)},
                       {"haptic_messages_sent", s.value("haptic_messages_sent", 0)}});
      csv << t + 1 << "," << run.seed << "," << condition << "," << time << "," << fails << "," << (ok ? 1 : 0) << ","
          << s.value("button_presses", 0) << "," << s.value("voice_commands", 0) << ","
          << s.value("haptic_messages_sent", 0) << "\n";
    }
  }
  csv.close();
  nlohmann::json conditions;
  std::ostringstream md;
  md << "| Condition | Completion time [s], all | Last two trials | Task failures | Successes |\n"
     << "|---|---|---|---|---|\n";
  for (const char* c : kConditions) {
    // Over the trials that pressed the button: all, and the last two trials'.
    const std::vector<double>& by_trial = time_by_trial[c];
    std::vector<double> all, last;
    for (std::size_t t = 0; t < by_trial.size(); ++t) {
      if (by_trial[t] < 0) continue;
      all.push_back(by_trial[t]);
      if (t + 2 >= by_trial.size()) last.push_back(by_trial[t]);
    }
    const Stat a = Summarise(all), l = Summarise(last);
    conditions[c] = {{"trials", o.trials},
                     {"successes", successes[c]},
                     {"failures", failures[c]},
                     {"completed_trials", all.size()},
                     {"completion_time_s", StatJson(a)},
                     {"last_two_completion_time_s", StatJson(l)},
                     {"button_presses", presses[c]},
                     {"haptic_messages_sent", messages[c]}};
    md << "| **" << c << "** | " << MeanStd(a) << " | " << MeanStd(l) << " | " << failures[c] << " | " << successes[c]
       << "/" << o.trials << " |\n";
  }
  md << "\nCompletion time: from the first activation to the emergency button's press, over the trials that "
        "pressed it (mean ± sample std); task failures: robot or bottle collisions and bottle falls.\n";
  std::ofstream(o.out_dir / "table.md") << md.str();
  nlohmann::json summary = {{"mission", "haptic-bottle"},
                            {"trials", o.trials},
                            {"first_seed", o.first_seed},
                            {"conditions", conditions},
                            {"table", table}};
  std::ofstream(o.out_dir / "summary.json") << summary.dump(2) << "\n";
  // The thesis's completion-time figure: every trial's time, one line per condition.
  {
    std::ofstream wide(o.out_dir / "times.csv");
    wide << "trial,A,B,C\n";
    for (int t = 0; t < o.trials; ++t) {
      wide << t + 1;
      for (const char* c : kConditions) {
        const double v = time_by_trial[c][t];
        wide << ",";
        if (v >= 0) wide << v;
        else wide << "NaN";
      }
      wide << "\n";
    }
  }
  PlotSpec plot;
  plot.title = "haptic-bottle completion time per trial (seed " + std::to_string(o.first_seed) + " + trial - 1)";
  plot.x_label = "trial";
  plot.y_label = "completion time [s]";
  plot.x_column = "trial";
  plot.series = {{"A", "A: voice, second person", false, "#d62728", 2.0, true},
                 {"B", "B: ring buttons", false, "#1f77b4", 2.0, true},
                 {"C", "C: buttons + haptics", false, "#2ca02c", 2.0, true}};
  WritePlotPng(o.out_dir / "times.csv", plot, o.out_dir / "completion_times.png");
  return summary;
}

}  // namespace marionette
