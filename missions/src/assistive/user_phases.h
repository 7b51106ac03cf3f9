#pragma once
// UserPhases: an assistive mission as the thesis describes the experiment — a list of named steps
// the simulated user takes, run in order until one does not complete. The log (name, start,
// end, completed) goes to the summary as "phases"; the check "user_finished" names the step
// that did not complete.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "marionette/missions/mission_checks.h"

namespace marionette {

struct UserPhase {
  std::string name;
  std::function<bool()> run;  // true: the user is done with this step
};

class UserPhases {
 public:
  // Runs the phases in order; `time` reads the simulation clock. True when all completed.
  bool Run(const std::vector<UserPhase>& phases, const std::function<double()>& time) {
    for (const UserPhase& p : phases) {
      Record r{p.name, time(), 0.0, false};
      r.completed = p.run();
      r.end_s = time();
      log_.push_back(r);
      if (!r.completed) return false;
    }
    return true;
  }
  void AddCheck(MissionChecks* checks, std::size_t expected) const {
    std::string failed;
    for (const Record& r : log_)
      if (!r.completed) failed = r.name;
    const bool ok = failed.empty() && log_.size() == expected;
    checks->Add("user_finished", ok, ok ? "all " + std::to_string(expected) + " steps" : "stopped at '" + failed + "'");
  }
  nlohmann::json ToJson() const {
    nlohmann::json out = nlohmann::json::array();
    for (const Record& r : log_) out.push_back({{"name", r.name}, {"start_s", r.start_s}, {"end_s", r.end_s}, {"completed", r.completed}});
    return out;
  }

 private:
  struct Record {
    std::string name;
    double start_s = 0.0, end_s = 0.0;
    bool completed = false;
  };
  std::vector<Record> log_;
};

}  // namespace marionette
