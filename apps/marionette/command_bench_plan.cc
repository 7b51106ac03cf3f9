// `marionette bench plan`: collision-free planning for the assistive arm, the project's
// configuration and plain OMPL + FCL side by side on the same goals (JSON).

#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "data_dir.h"
#include "marionette/missions/plan_benchmark.h"
#include "marionette/planning/arm_planner.h"

namespace marionette::cli {

int RunBenchPlanCommand(const std::vector<std::string>& argv) {
  const Args args = Parse(argv, {"--data", "--goals", "--unreachable", "--seed", "--planner"}, {});
  if (args.help) {
    std::string planners;
    for (const std::string& name : planning::ArmPlanner::PlannerNames()) planners += " " + name;
    std::cout << "usage: marionette bench plan [--goals N] [--unreachable N] [--seed S] [--planner NAME] [--data DIR]\n\n"
                 "Plans to N random reachable tool-down goals (default 100) in the assistive scene with the octomap\n"
                 "from the workspace camera's depth, one after the other: the project's configuration and plain\n"
                 "OMPL + FCL (simplifySolution) on the same goals. Times run from the goal pose to a timed, shortcut\n"
                 "path. Also plans to --unreachable goals (default 20; beyond reach, inside the user's box), which\n"
                 "must all be refused. Planners (--planner, default RRTConnect):"
              << planners << "\n";
    return 0;
  }
  PlanBenchmarkOptions o;
  o.data_dir = ResolveDataDir(args.Get("--data"));
  o.goals = static_cast<int>(args.GetInt("--goals", 100));
  o.unreachable_goals = static_cast<int>(args.GetInt("--unreachable", 20));
  o.seed = args.GetSeed("--seed", 1);
  o.planner = args.Get("--planner", "RRTConnect");
  std::cout << RunPlanBenchmark(o).dump(2) << "\n";
  return 0;
}

}  // namespace marionette::cli
