#pragma once
// MissionChecks: the named success checks of one mission run, each read from the simulator.
//
// A mission states what it promises as checks ("every_location_passed", "no_brick_touched", …);
// the recorder adds the checks every mission owes (joint positions and speeds within their
// limits as the simulator measured them, no NaN command, no self-collision). `success` is true
// exactly when every check passed, and summary.json lists them all under "checks" and the
// names of the failed ones under "failed_checks", so a failure explains itself: "the operator
// gave up" (a phase check) reads differently from "the robot touched" (a contact check).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace marionette {

struct MissionCheck {
  std::string name;      // snake_case, stable: sweeps and tests refer to it
  bool passed = false;
  std::string measured;  // what was measured against what, e.g. "0.8 cm <= 2 cm"
};

class MissionChecks {
 public:
  // Adds (or replaces, by name) a check.
  void Add(const std::string& name, bool passed, const std::string& measured = {});
  // Adds a check of `value <= limit` with the figures in `measured` (unit appended).
  void AddAtMost(const std::string& name, double value, double limit, const std::string& unit = {});
  // Adds a check of `value >= limit`.
  void AddAtLeast(const std::string& name, double value, double limit, const std::string& unit = {});

  const std::vector<MissionCheck>& checks() const { return checks_; }
  bool Passed(const std::string& name) const;  // false when absent
  bool all_passed() const;                     // false when there are no checks at all
  std::vector<std::string> failed() const;
  // [{"name", "passed", "measured"}, ...] in the order added.
  nlohmann::json ToJson() const;

 private:
  std::vector<MissionCheck> checks_;
};

// A number for `measured` texts: 4 significant digits, no trailing zeros.
std::string FormatMeasure(double value);

}  // namespace marionette
