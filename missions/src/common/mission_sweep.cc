#include "marionette/missions/mission_sweep.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <map>
#include <stdexcept>

namespace marionette {
namespace {

constexpr std::size_t kMaxSeeds = 100000;

std::uint64_t ParseSeed(const std::string& item, const std::string& text) {
  const std::string what = "--seeds " + text + ": '" + item + "' is not a seed (expected A-B, A, or a comma list of those, seeds >= 0)";
  if (item.empty() || item.find_first_not_of("0123456789") != std::string::npos || item.size() > 19)
    throw std::invalid_argument(what);
  errno = 0;
  const unsigned long long value = std::strtoull(item.c_str(), nullptr, 10);
  if (errno != 0) throw std::invalid_argument(what);
  return value;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

std::vector<std::uint64_t> ParseSeedList(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, comma - begin);
    const std::size_t dash = item.find('-');
    std::uint64_t first = 0, last = 0;
    if (dash == std::string::npos) {
      first = last = ParseSeed(item, text);
    } else {
      first = ParseSeed(item.substr(0, dash), text);
      last = ParseSeed(item.substr(dash + 1), text);
      if (last < first)
        throw std::invalid_argument("--seeds " + text + ": range '" + item + "' runs backwards (expected A-B with A <= B)");
    }
    if (last - first >= kMaxSeeds || seeds.size() + (last - first + 1) > kMaxSeeds)
      throw std::invalid_argument("--seeds " + text + ": more than " + std::to_string(kMaxSeeds) + " seeds");
    for (std::uint64_t s = first;; ++s) {
      seeds.push_back(s);
      if (s == last) break;
    }
    begin = comma + 1;
  }
  return seeds;
}

SweepRow SweepRowFromSummary(std::uint64_t seed, int exit_code, const nlohmann::json& summary) {
  SweepRow row;
  row.seed = seed;
  row.exit_code = exit_code;
  if (!summary.is_object()) {
    row.failed_checks = {exit_code == -1 ? "timed_out" : "no_summary"};
    return row;
  }
  row.success = summary.value("success", false) && exit_code == 0;
  if (summary.contains("failed_checks") && summary["failed_checks"].is_array())
    for (const auto& c : summary["failed_checks"]) row.failed_checks.push_back(c.get<std::string>());
  if (!row.success && row.failed_checks.empty()) row.failed_checks = {exit_code == -1 ? "timed_out" : "unexplained"};
  row.sim_time_s = summary.value("sim_time_s", 0.0);
  row.wall_time_s = summary.value("wall_time_s", 0.0);
  row.max_joint_velocity_ratio = summary.value("max_joint_velocity_ratio", 0.0);
  row.max_joint_velocity_joint = summary.value("max_joint_velocity_joint", std::string());
  row.max_joint_limit_violation_rad = summary.value("max_joint_limit_violation_rad", 0.0);
  row.nan_commands = summary.value("nan_commands", 0L);
  row.self_collision_cycles = summary.value("self_collision_cycles", 0L);
  row.forbidden_contact_cycles = summary.value("forbidden_contact_cycles", 0L);
  return row;
}

void WriteSweepTable(const std::filesystem::path& file, const std::vector<SweepRow>& rows) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write the sweep table");
  out << "seed,success,failed_checks,exit_code,sim_time_s,wall_time_s,max_joint_velocity_ratio,"
         "max_joint_velocity_joint,max_joint_limit_violation_rad,nan_commands,self_collision_cycles,"
         "forbidden_contact_cycles,out_dir\n";
  for (const SweepRow& r : rows) {
    std::string failed;
    for (const std::string& c : r.failed_checks) failed += (failed.empty() ? "" : ";") + c;
    out << r.seed << "," << (r.success ? "true" : "false") << "," << CsvField(failed) << "," << r.exit_code << ","
        << r.sim_time_s << "," << r.wall_time_s << "," << r.max_joint_velocity_ratio << ","
        << CsvField(r.max_joint_velocity_joint) << "," << r.max_joint_limit_violation_rad << "," << r.nan_commands
        << "," << r.self_collision_cycles << "," << r.forbidden_contact_cycles << "," << CsvField(r.out_dir) << "\n";
  }
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

nlohmann::json SweepSummary(const std::string& mission, const std::string& seeds, const std::vector<SweepRow>& rows,
                            double wall_time_s, int jobs) {
  int successes = 0;
  double max_ratio = 0.0, max_violation = 0.0, sim_time = 0.0;
  long nan = 0, self = 0, forbidden = 0;
  std::string worst_joint;
  nlohmann::json failed_seeds = nlohmann::json::array(), failures = nlohmann::json::array();
  std::map<std::string, int> counts;
  for (const SweepRow& r : rows) {
    if (r.success) ++successes;
    if (r.max_joint_velocity_ratio > max_ratio) {
      max_ratio = r.max_joint_velocity_ratio;
      worst_joint = r.max_joint_velocity_joint;
    }
    max_violation = std::max(max_violation, r.max_joint_limit_violation_rad);
    nan += r.nan_commands;
    self += r.self_collision_cycles;
    forbidden += r.forbidden_contact_cycles;
    sim_time += r.sim_time_s;
    if (r.success) continue;
    failed_seeds.push_back(r.seed);
    failures.push_back({{"seed", r.seed}, {"failed_checks", r.failed_checks}, {"exit_code", r.exit_code},
                        {"out_dir", r.out_dir}, {"error", r.error}});
    for (const std::string& c : r.failed_checks) ++counts[c];
  }
  nlohmann::json check_counts = nlohmann::json::object();
  for (const auto& [name, n] : counts) check_counts[name] = n;
  return {{"mission", mission},
          {"seeds", seeds},
          {"runs", rows.size()},
          {"successes", successes},
          {"success_rate", rows.empty() ? 0.0 : static_cast<double>(successes) / static_cast<double>(rows.size())},
          {"failed_seeds", failed_seeds},
          {"failures", failures},
          {"failed_check_counts", check_counts},
          {"max_joint_velocity_ratio", max_ratio},
          {"max_joint_velocity_joint", worst_joint},
          {"max_joint_limit_violation_rad", max_violation},
          {"nan_commands", nan},
          {"self_collision_cycles", self},
          {"forbidden_contact_cycles", forbidden},
          {"sim_time_s", sim_time},
          {"wall_time_s", wall_time_s},
          {"jobs", jobs},
          {"table", "sweep.csv"}};
}

}  // namespace marionette
