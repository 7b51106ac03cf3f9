#pragma once
// A seed sweep's bookkeeping: which seeds to run, one table row per run read from its
// summary.json, and the sweep summary (success rate, failures with their failed checks). The
// runs themselves are processes started by `marionette sweep` (apps/).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace marionette {

// "A-B" (inclusive), "A", or comma-separated items of those ("1-50,77"). Throws
// std::invalid_argument naming the bad item and the expected form; seeds are >= 0, ranges
// ascending, at most 100000 seeds in all.
std::vector<std::uint64_t> ParseSeedList(const std::string& text);

// One run of the sweep as its table row.
struct SweepRow {
  std::uint64_t seed = 0;
  bool success = false;
  int exit_code = 0;                    // of `marionette run`; -1 killed by the time limit
  std::vector<std::string> failed_checks;  // from summary.json, or "no_summary" / "timed_out"
  double sim_time_s = 0.0, wall_time_s = 0.0;
  double max_joint_velocity_ratio = 0.0;
  std::string max_joint_velocity_joint;
  double max_joint_limit_violation_rad = 0.0;
  long nan_commands = 0;
  long self_collision_cycles = 0;
  long forbidden_contact_cycles = 0;
  std::string out_dir;                  // kept for failures (empty once removed)
  std::string error;                    // the run's last stderr line when it did not write a summary
};

// The row of a finished run: `summary` is its summary.json (null when the run wrote none).
SweepRow SweepRowFromSummary(std::uint64_t seed, int exit_code, const nlohmann::json& summary);

// Writes the table as CSV (header: seed,success,failed_checks,exit_code,sim_time_s,wall_time_s,
// max_joint_velocity_ratio,max_joint_velocity_joint,max_joint_limit_violation_rad,nan_commands,
// self_collision_cycles,forbidden_contact_cycles,out_dir; failed checks joined by ';').
void WriteSweepTable(const std::filesystem::path& file, const std::vector<SweepRow>& rows);

// {"mission", "seeds", "runs", "successes", "success_rate", "failed_seeds", "failures":
// [{seed, failed_checks, exit_code, out_dir, error}], "failed_check_counts", "max_joint_velocity_ratio",
// "max_joint_limit_violation_rad", "nan_commands", "self_collision_cycles", "forbidden_contact_cycles",
// "sim_time_s", "wall_time_s" (of the sweep), "jobs", "table"}.
nlohmann::json SweepSummary(const std::string& mission, const std::string& seeds, const std::vector<SweepRow>& rows,
                            double wall_time_s, int jobs);

}  // namespace marionette
