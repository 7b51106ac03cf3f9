#pragma once
// The assistive planning benchmark (`marionette bench plan`): N random reachable goals in the
// assistive scene (data/worlds/assist_block.xml: the table, the seated user, a block and a
// container) with the octomap built from the workspace camera's rendered, noisy depth, planned
// one after the other from where the last plan ended — by the project's configuration and, on
// the same goals in the same run, by plain OMPL RRTConnect over plain FCL checks with OMPL's
// unbounded simplifySolution. Each timing runs from the goal pose to a time-parameterised,
// shortcut path (inverse kinematics included). A goal is reachable when an exhaustive inverse
// kinematics (400 random starts) finds a collision-free, non-singular configuration for it.
// Unreachable goals (beyond the arm's reach, inside the user's box) must all be refused.
// Every solved path is re-checked densely in the scene. JSON out; see the README for the keys.

#include <cstdint>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace marionette {

struct PlanBenchmarkOptions {
  std::filesystem::path data_dir;
  int goals = 100;
  int unreachable_goals = 20;
  std::uint64_t seed = 1;
  std::string planner = "RRTConnect";  // for both configurations
  int depth_frames = 3;
};

nlohmann::json RunPlanBenchmark(const PlanBenchmarkOptions& options);

}  // namespace marionette
