// `marionette sweep MISSION --seeds A-B --out DIR`: one mission over many seeds, each run a
// `marionette run` child process (up to --jobs at once), collected into one table and summary.

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <map>
#include <thread>

#include "cli_args.h"
#include "commands.h"
#include "marionette/missions/mission.h"
#include "marionette/missions/mission_sweep.h"

extern char** environ;

namespace marionette::cli {
namespace {

constexpr const char* kUsage = R"(usage: marionette sweep MISSION --seeds A-B --out DIR [--jobs N] [--timeout S] [--keep-all] [--data DIR]
                        [-- RUN OPTIONS]

Runs MISSION once per seed (`marionette run MISSION --seed S --out DIR/seed-S`), --jobs at a
time (default: the number of cores), and writes
  DIR/sweep.csv     one row per seed: seed, success, failed_checks (';'-joined), exit_code,
                    sim_time_s, wall_time_s, max_joint_velocity_ratio, max_joint_velocity_joint,
                    max_joint_limit_violation_rad, nan_commands, self_collision_cycles,
                    forbidden_contact_cycles, out_dir
  DIR/summary.json  success_rate, failed_seeds, failures (seed, failed_checks, out_dir),
                    failed_check_counts, worst measured speed ratio and limit violation, ...
  DIR/seed-S/       the output folder (summary.json, plots, report.html, run.log) of every
                    failed run; successful runs' folders are removed unless --keep-all
Options:
  --seeds LIST  A-B, A, or a comma list of those ("1-50", "3,7,100-120")
  --jobs N      runs at once (default: number of cores)
  --timeout S   wall-clock seconds a run may take before it is stopped and counted as failed
                (failed check "timed_out"; default 1800)
  --keep-all    keep every run's folder
  --data DIR    robots/worlds directory, passed to each run
  -- OPTS       further `marionette run` options for every run, e.g. -- --detector hsv
The summary is also printed to stdout; progress goes to stderr.
Exit status: 0 when every run succeeded, 3 when some failed, 1 on errors.
)";

struct RunningChild {
  std::uint64_t seed;
  std::filesystem::path dir;
  std::chrono::steady_clock::time_point start;
  bool killed = false;
};

pid_t StartRun(const std::string& mission, std::uint64_t seed, const std::filesystem::path& dir,
               const std::vector<std::string>& extra) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> args = {"marionette", "run", mission, "--seed", std::to_string(seed), "--out", dir.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = (dir / "run.log").string();
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("sweep: cannot start a run for seed " + std::to_string(seed) + " (posix_spawn error " + std::to_string(rc) + ")");
  return pid;
}

std::string LastLine(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

}  // namespace

int RunSweepCommand(const std::vector<std::string>& argv_in) {
  std::vector<std::string> argv = argv_in, extra;
  const auto dashes = std::find(argv.begin(), argv.end(), "--");
  if (dashes != argv.end()) {
    extra.assign(dashes + 1, argv.end());
    argv.erase(dashes, argv.end());
  }
  const Args args = Parse(argv, {"--seeds", "--out", "--jobs", "--timeout", "--data"}, {"--keep-all"});
  if (args.help || args.positional.empty()) {
    std::cout << kUsage;
    return args.help ? 0 : 2;
  }
  if (args.positional.size() != 1) throw std::invalid_argument("sweep: expected one MISSION name");
  const std::string mission = FindMission(args.positional[0]).name();
  if (!args.Has("--seeds")) throw std::invalid_argument("sweep: --seeds A-B is required");
  if (!args.Has("--out")) throw std::invalid_argument("sweep: --out DIR is required");
  const std::string seed_text = args.Get("--seeds");
  const std::vector<std::uint64_t> seeds = ParseSeedList(seed_text);
  const long cores = std::max(1u, std::thread::hardware_concurrency());
  const long jobs = args.GetInt("--jobs", cores);
  if (jobs < 1 || jobs > 256) throw std::invalid_argument("--jobs " + args.Get("--jobs") + ": expected 1..256");
  const double timeout_s = args.GetDouble("--timeout", 1800.0);
  if (!(timeout_s > 0)) throw std::invalid_argument("--timeout " + args.Get("--timeout") + ": expected seconds > 0");
  for (const std::string& e : extra)
    if (e == "--seed" || e == "--out") throw std::invalid_argument("sweep: " + e + " is set per run; pass --seeds/--out to sweep");
  if (args.Has("--data")) {
    extra.push_back("--data");
    extra.push_back(args.Get("--data"));
  }
  const std::filesystem::path out = args.Get("--out");
  std::filesystem::create_directories(out);
  const bool keep_all = args.Has("--keep-all");

  const auto sweep_start = std::chrono::steady_clock::now();
  std::map<pid_t, RunningChild> running;
  std::map<std::uint64_t, SweepRow> rows;
  std::size_t next = 0;
  while (next < seeds.size() || !running.empty()) {
    while (next < seeds.size() && static_cast<long>(running.size()) < jobs) {
      const std::uint64_t seed = seeds[next++];
      const std::filesystem::path dir = out / ("seed-" + std::to_string(seed));
      std::filesystem::remove_all(dir);
      const pid_t pid = StartRun(mission, seed, dir, extra);
      running[pid] = {seed, dir, std::chrono::steady_clock::now()};
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid == 0) {
      for (auto& [child, run] : running) {
        const double age = std::chrono::duration<double>(std::chrono::steady_clock::now() - run.start).count();
        if (!run.killed && age > timeout_s) {
          kill(child, SIGKILL);
          run.killed = true;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    if (pid < 0) throw std::runtime_error("sweep: waitpid failed");
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const RunningChild run = it->second;
    running.erase(it);
    const int exit_code = run.killed ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    nlohmann::json summary;
    const std::filesystem::path summary_file = run.dir / "summary.json";
    if (!run.killed && std::filesystem::exists(summary_file)) {
      try {
        std::ifstream(summary_file) >> summary;
      } catch (const std::exception&) {
        summary = nullptr;
      }
    }
    SweepRow row = SweepRowFromSummary(run.seed, exit_code, summary);
    if (!summary.is_object()) row.error = LastLine(run.dir / "run.log");
    if (row.success && !keep_all) {
      std::filesystem::remove_all(run.dir);
    } else {
      row.out_dir = run.dir.string();
    }
    std::string failed;
    for (const std::string& c : row.failed_checks) failed += " " + c;
    std::cerr << mission << " seed " << run.seed << ": " << (row.success ? "SUCCESS" : "FAILURE" + failed)
              << (row.error.empty() ? "" : " (" + row.error + ")") << " [" << rows.size() + 1 << "/" << seeds.size()
              << "]\n";
    rows[run.seed] = std::move(row);
  }
  std::vector<SweepRow> table;
  for (auto& [seed, row] : rows) table.push_back(std::move(row));
  WriteSweepTable(out / "sweep.csv", table);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - sweep_start).count();
  const nlohmann::json summary = SweepSummary(mission, seed_text, table, wall, static_cast<int>(jobs));
  std::ofstream(out / "summary.json") << summary.dump(2) << "\n";
  std::cout << summary.dump(2) << "\n";
  return summary["successes"].get<int>() == static_cast<int>(table.size()) ? 0 : 3;
}

}  // namespace marionette::cli
