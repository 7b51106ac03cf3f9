#include "marionette/missions/plan_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>

#include "marionette/core/planning/pose_ik.h"
#include "marionette/laser_sim/depth_noise.h"
#include "marionette/missions/assistive_planning.h"
#include "marionette/render/offscreen_renderer.h"

namespace marionette {
namespace {

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()))];
}

struct Run {
  std::vector<double> total_ms, ik_ms, plan_ms, simplify_ms, waypoints, path_rad, duration_s, checks;
  std::vector<char> was_direct;  // per goal
  int solved = 0, direct = 0, invalid_paths = 0;
  std::vector<std::string> failures;
};

nlohmann::json Summary(const Run& r, int goals) {
  return {{"success_rate", goals > 0 ? double(r.solved) / goals : 0.0},
          {"solved", r.solved},
          {"median_ms", Quantile(r.total_ms, 0.5)},
          {"p95_ms", Quantile(r.total_ms, 0.95)},
          {"max_ms", Quantile(r.total_ms, 1.0)},
          {"ik_ms_median", Quantile(r.ik_ms, 0.5)},
          {"plan_ms_median", Quantile(r.plan_ms, 0.5)},
          {"simplify_ms_median", Quantile(r.simplify_ms, 0.5)},
          {"straight_line_share", r.solved > 0 ? double(r.direct) / r.solved : 0.0},
          {"collision_checks_median", Quantile(r.checks, 0.5)},
          {"waypoints_median", Quantile(r.waypoints, 0.5)},
          {"path_length_rad_median", Quantile(r.path_rad, 0.5)},
          {"trajectory_s_median", Quantile(r.duration_s, 0.5)},
          {"paths_in_collision", r.invalid_paths},
          {"failures", r.failures}};
}

}  // namespace

nlohmann::json RunPlanBenchmark(const PlanBenchmarkOptions& options) {
  if (options.goals < 1 || options.unreachable_goals < 0 || options.depth_frames < 1)
    throw std::invalid_argument("bench plan: --goals >= 1, --unreachable >= 0 and depth frames >= 1 expected");
  const std::filesystem::path world = options.data_dir / "worlds/assist_block.xml";
  SimulatedRobot robot(world, options.data_dir / "robots/assistive_arm/robot.yaml");
  AssistiveConfig config = LoadAssistiveConfig(options.data_dir / "robots/assistive_arm/assistive.yaml");
  config.planner = options.planner;
  robot.SetJointPositions(robot.config().Posture("home"));
  robot.sim().Forward();

  AssistivePlanningOptions fast_options, plain_options;
  fast_options.seed = plain_options.seed = options.seed;
  plain_options.fast = false;
  AssistivePlanning fast(robot, config, fast_options), plain(robot, config, plain_options);

  // The octomap from the workspace camera: rendered depth with D435-like noise.
  OffscreenRendererOptions ro;
  ro.buffer_width = 1280;
  ro.buffer_height = 720;
  ro.multisamples = 0;
  OffscreenRenderer renderer(robot.sim().model(), ro);
  std::mt19937_64 noise_rng(options.seed * 31 + 7);
  Eigen::VectorXd q_measured;
  robot.MeasuredConfiguration(&q_measured);
  KinematicData measured(robot.model());
  ForwardKinematics(robot.model(), q_measured, &measured);
  std::vector<double> insert_ms;
  int points = 0;
  RgbdFrame frame;
  for (int f = 0; f < options.depth_frames; ++f) {
    renderer.RenderCamera(robot.sim().data(), config.camera, 1280, 720, true, &frame);
    ApplyDepthNoise({}, &noise_rng, &frame);
    const auto t0 = std::chrono::steady_clock::now();
    points = fast.Integrate(frame, measured);
    insert_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    plain.Integrate(frame, measured);
  }
  fast.scene().Refresh();
  plain.scene().Refresh();

  // Goals: tool-down poses over the table; reachable when the exhaustive IK finds a valid one.
  const KinematicModel& model = robot.model();
  PoseIkParams oracle_params;
  oracle_params.restarts = 400;
  oracle_params.seed = options.seed * 977 + 5;
  PoseIk oracle(model, fast.arm_q(), fast.tool().link, fast.tool().X_LP, oracle_params);
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> ux(-0.6, 0.6), uy(-0.35, 0.38), uz(0.80, 1.25), uyaw(-M_PI, M_PI);
  Eigen::VectorXd home = Eigen::VectorXd::Zero(model.num_q());
  robot.MeasuredConfiguration(&home);
  std::vector<RigidTransform> goals;
  int sampled = 0;
  while (static_cast<int>(goals.size()) < options.goals && sampled < 100 * options.goals) {
    ++sampled;
    const RigidTransform X = fast.GoalAbove(Eigen::Vector3d(ux(rng), uy(rng), uz(rng)), uyaw(rng), 0.0);
    Eigen::VectorXd q;
    if (oracle.Solve(home, X, [&](const Eigen::VectorXd& c) { return fast.scene().IsValid(c); }, &q) == PoseIkStatus::kSolved)
      goals.push_back(X);
  }
  // Unreachable: half beyond the arm's reach, half inside the user's restricted box.
  std::vector<RigidTransform> unreachable;
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), ubx(-0.3, 0.0), uby(-0.45, -0.36), ubz(0.8, 1.0);
  for (int k = 0; k < options.unreachable_goals; ++k) {
    Eigen::Vector3d p;
    if (k % 2 == 0) {
      const double a = angle(rng);
      p = Eigen::Vector3d(-0.35, 0.22, 0.95) + 1.35 * Eigen::Vector3d(std::cos(a), std::sin(a), 0.1);
    } else {
      p = Eigen::Vector3d(ubx(rng), uby(rng), ubz(rng));
    }
    unreachable.push_back(fast.GoalAbove(p, uyaw(rng), 0.0));
  }

  auto run = [&](AssistivePlanning& setup, Run* out) {
    Eigen::VectorXd q = home;
    for (std::size_t g = 0; g < goals.size(); ++g) {
      const auto t0 = std::chrono::steady_clock::now();
      const planning::PlanResult r = setup.planner().PlanToPose(q, goals[g]);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      out->total_ms.push_back(ms);
      out->was_direct.push_back(r.direct);
      if (!r.solved()) {
        out->failures.push_back("goal " + std::to_string(g) + ": " + planning::ToString(r.status) + ": " + r.message);
        continue;
      }
      ++out->solved;
      out->direct += r.direct;
      out->ik_ms.push_back(r.ik_ms);
      out->plan_ms.push_back(r.plan_ms);
      out->simplify_ms.push_back(r.simplify_ms);
      out->checks.push_back(static_cast<double>(r.collision_checks));
      out->waypoints.push_back(static_cast<double>(r.path.size()));
      double length = 0;
      for (std::size_t i = 1; i < r.path.size(); ++i) length += (r.path[i] - r.path[i - 1]).norm();
      out->path_rad.push_back(length);
      out->duration_s.push_back(r.trajectory.duration());
      // Dense re-check in the project's scene (both scenes give the same answers).
      if (!fast.planner().RemainderValid(r.trajectory, r.trajectory.start_s(), q)) ++out->invalid_paths;
      q = r.q_goal;
    }
  };
  Run project, baseline;
  run(fast, &project);
  run(plain, &baseline);
  // Per-check cost on the same random configurations.
  auto per_check = [&](AssistivePlanning& setup) {
    std::mt19937_64 r2(options.seed + 99);
    const Eigen::VectorXd lower = model.LowerLimits(), upper = model.UpperLimits();
    std::vector<Eigen::VectorXd> qs;
    for (int i = 0; i < 4000; ++i) {
      Eigen::VectorXd q = home;
      for (int j : setup.arm_q()) q[j] = std::uniform_real_distribution<double>(lower[j], upper[j])(r2);
      qs.push_back(q);
    }
    int valid = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (const Eigen::VectorXd& q : qs) valid += setup.scene().IsValid(q);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / qs.size();
    return std::make_pair(us, valid);
  };
  const auto [fast_us, fast_valid] = per_check(fast);
  const auto [plain_us, plain_valid] = per_check(plain);

  int refused = 0, moved = 0;
  std::map<std::string, int> refusals;
  nlohmann::json examples = nlohmann::json::object();
  for (std::size_t k = 0; k < unreachable.size(); ++k) {
    const planning::PlanResult r = fast.planner().PlanToPose(home, unreachable[k]);
    refused += !r.solved();
    moved += r.solved() || !r.trajectory.empty();
    const std::string kind = k % 2 == 0 ? "beyond_reach" : "in_user_box";
    ++refusals[kind + ":" + planning::ToString(r.status)];
    if (!examples.contains(kind)) examples[kind] = std::string(planning::ToString(r.status)) + ": " + r.message;
  }

  nlohmann::json out;
  out["scene"] = {{"world", world.filename().string()},
                  {"octomap_resolution_m", config.octomap_resolution_m},
                  {"octomap_cells_plain", plain.scene().octree_cells()},
                  {"octomap_cells_for_collision", fast.scene().octree_cells()},
                  {"depth_frames", options.depth_frames},
                  {"points_per_frame", points},
                  {"octomap_insert_ms_median", Quantile(insert_ms, 0.5)},
                  {"restricted_boxes", config.boxes.size()},
                  {"self_collision_pairs", fast.scene().enabled_self_pairs()}};
  out["planner"] = options.planner;
  out["goals"] = goals.size();
  out["goals_sampled"] = sampled;
  out["seed"] = options.seed;
  out["project"] = Summary(project, static_cast<int>(goals.size()));
  out["project"]["us_per_check_random"] = fast_us;
  out["baseline"] = Summary(baseline, static_cast<int>(goals.size()));
  out["baseline"]["us_per_check_random"] = plain_us;
  out["baseline"]["configuration"] = "OMPL RRTConnect, plain FCL (whole octree, every pair), simplifySolution unbounded";
  out["check_agreement"] = fast_valid == plain_valid;
  // The goals the straight line did not serve (the project had to sample), both configurations.
  std::vector<double> hard_project, hard_baseline;
  for (std::size_t g = 0; g < goals.size(); ++g)
    if (!project.was_direct[g]) {
      hard_project.push_back(project.total_ms[g]);
      hard_baseline.push_back(baseline.total_ms[g]);
    }
  out["goals_needing_the_planner"] = {{"goals", hard_project.size()},
                                      {"project_median_ms", Quantile(hard_project, 0.5)},
                                      {"project_p95_ms", Quantile(hard_project, 0.95)},
                                      {"baseline_median_ms", Quantile(hard_baseline, 0.5)},
                                      {"baseline_over_project_median", Quantile(hard_baseline, 0.5) / Quantile(hard_project, 0.5)}};
  const double pm = out["project"]["median_ms"], bm = out["baseline"]["median_ms"];
  out["baseline_over_project_median"] = bm / pm;
  out["baseline_over_project_p95"] = out["baseline"]["p95_ms"].get<double>() / out["project"]["p95_ms"].get<double>();
  out["baseline_over_project_per_check"] = plain_us / fast_us;
  out["unreachable"] = {{"goals", unreachable.size()}, {"refused", refused}, {"motions", moved}, {"by_status", refusals}, {"examples", examples}};
  out["target_median_ms"] = 20.0;
  out["moveit_reference_ms"] = "30-80 (MoveIt RRTConnect requests, typical)";
  return out;
}

}  // namespace marionette
