#include "marionette/missions/mission_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace marionette {

std::string FormatMeasure(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", value);
  return text;
}

void MissionChecks::Add(const std::string& name, bool passed, const std::string& measured) {
  for (MissionCheck& c : checks_) {
    if (c.name == name) {
      c.passed = passed;
      c.measured = measured;
      return;
    }
  }
  checks_.push_back({name, passed, measured});
}

void MissionChecks::AddAtMost(const std::string& name, double value, double limit, const std::string& unit) {
  const std::string u = unit.empty() ? "" : " " + unit;
  // NaN fails: a comparison with NaN is false.
  Add(name, value <= limit, FormatMeasure(value) + u + " <= " + FormatMeasure(limit) + u);
}

void MissionChecks::AddAtLeast(const std::string& name, double value, double limit, const std::string& unit) {
  const std::string u = unit.empty() ? "" : " " + unit;
  Add(name, value >= limit, FormatMeasure(value) + u + " >= " + FormatMeasure(limit) + u);
}

bool MissionChecks::Passed(const std::string& name) const {
  for (const MissionCheck& c : checks_)
    if (c.name == name) return c.passed;
  return false;
}

bool MissionChecks::all_passed() const {
  return !checks_.empty() && std::all_of(checks_.begin(), checks_.end(), [](const MissionCheck& c) { return c.passed; });
}

std::vector<std::string> MissionChecks::failed() const {
  std::vector<std::string> names;
  for (const MissionCheck& c : checks_)
    if (!c.passed) names.push_back(c.name);
  return names;
}

nlohmann::json MissionChecks::ToJson() const {
  nlohmann::json list = nlohmann::json::array();
  for (const MissionCheck& c : checks_) list.push_back({{"name", c.name}, {"passed", c.passed}, {"measured", c.measured}});
  return list;
}

}  // namespace marionette
