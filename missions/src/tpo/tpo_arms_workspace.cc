// tpo-arms-workspace [T 4.3.2]: the operator explores both arms' workspace with two virtual
// forces on the two end-effectors, then moves both with one arm using Mirroring Motion.
//
// Scene (from the seed): three targets per arm in front of the robot; then one mirrored pair
// (y <-> -y). Phases: (1..3) left and right inputs drive the left and right end-effectors to
// target k at the same time; (4) the left input is deactivated, mirroring is switched on and
// the right input alone brings the right end-effector to its target while the left one
// follows mirrored. Success (simulator): every end-effector came within 3 cm of each of its
// targets, the right one within 3 cm of its mirrored-phase target, and the left one moved
// the right one's way mirrored (y -> -y): same direction (cos >= 0.8), 0.3x..3x the length.

#include <algorithm>
#include <cmath>
#include <random>

#include "marionette/missions/tpo_rig.h"
#include "tpo_missions.h"

namespace marionette {
namespace {

constexpr double kTolerance = 0.03;

class ArmsWorkspace final : public Mission {
 public:
  std::string name() const override { return "tpo-arms-workspace"; }
  std::string description() const override {
    return "TelePhysicalOperation: two virtual forces on the two end-effectors reach three targets each, then "
           "Mirroring Motion moves both arms with one input; success = every target reached within 3 cm and the "
           "mirrored arm following the mirrored motion, judged in the simulator.";
  }

  nlohmann::json Run(const MissionOptions& options) override {
    TpoRig rig(options, options.data_dir / "worlds/tpo_arms_workspace.xml",
               {"left_target_dist", "right_target_dist"});
    SimulatedRobot& robot = rig.robot();
    Simulation& sim = robot.sim();
    std::mt19937_64 rng(options.seed);
    // Targets for the end-effector sites, in the robot's workspace (verified reachable box).
    std::uniform_real_distribution<double> ux(0.50, 0.70), uy(0.20, 0.42), uz(0.95, 1.22);
    std::array<std::array<Eigen::Vector3d, 3>, 2> targets;
    for (int k = 0; k < 3; ++k) {
      targets[0][k] = Eigen::Vector3d(ux(rng), uy(rng), uz(rng));
      targets[1][k] = Eigen::Vector3d(ux(rng), -uy(rng), uz(rng));
    }
    Eigen::Vector3d mirror_right(ux(rng), -uy(rng), uz(rng));
    // The last two-force targets are a mirrored pair, so the mirrored phase starts symmetric.
    targets[0][2] = Eigen::Vector3d(targets[1][2].x(), -targets[1][2].y(), targets[1][2].z());
    // The mirrored move: lift (and push or pull) both hands together, as when placing a box.
    std::uniform_real_distribution<double> lift(0.10, 0.16), push(-0.08, 0.08);
    mirror_right = targets[1][2] + Eigen::Vector3d(push(rng), 0.0, lift(rng));
    for (int k = 0; k < 3; ++k) {
      for (int side = 0; side < 2; ++side) {
        const Eigen::Vector3d& p = targets[side][k];
        sim.PlaceBody(std::string(side == 0 ? "left" : "right") + "_target_" + std::to_string(k), p.x(), p.y(), p.z());
      }
    }
    sim.Forward();
    robot.SetJointPositions(robot.config().Posture("home"));
    rig.Start();

    std::array<std::array<double, 3>, 2> best;
    for (auto& b : best) b.fill(std::numeric_limits<double>::infinity());
    double best_mirror = std::numeric_limits<double>::infinity();   // right EE to its target
    double mirror_tracking = 0.0;  // |Δp_left − M Δp_right| at the end of the mirrored phase
    double mirror_cosine = -1.0, mirror_ratio = 0.0;  // direction and size of Δp_left vs M Δp_right
    bool mirror_started = false;
    Eigen::Vector3d mirror_start_left, mirror_start_right;
    std::vector<double> extra(2, 0.0);
    int phase_target = 0;
    bool mirrored_phase = false;
    // Track the best distances every cycle (simulator).
    auto track = [&]() {
      // Where the two end-effector control points really are (simulator).
      const Eigen::Vector3d l = rig.PointOf("left_ee"), r = rig.PointOf("right_ee");
      if (!mirrored_phase) {
        const double dl = (l - targets[0][phase_target]).norm(), dr = (r - targets[1][phase_target]).norm();
        best[0][phase_target] = std::min(best[0][phase_target], dl);
        best[1][phase_target] = std::min(best[1][phase_target], dr);
        extra = {dl, dr};
      } else {
        if (!mirror_started) {
          mirror_started = true;
          mirror_start_left = l;
          mirror_start_right = r;
        }
        // The left end-effector must repeat the right one's motion mirrored (y -> -y).
        const Eigen::Vector3d dr = r - mirror_start_right;
        const Eigen::Vector3d mirrored(dr.x(), -dr.y(), dr.z());
        const Eigen::Vector3d dl = l - mirror_start_left;
        const double tracking = (dl - mirrored).norm();
        mirror_tracking = tracking;
        if (mirrored.norm() > 1e-6 && dl.norm() > 1e-6) {
          mirror_cosine = dl.dot(mirrored) / (dl.norm() * mirrored.norm());
          mirror_ratio = dl.norm() / mirrored.norm();
        }
        best_mirror = std::min(best_mirror, (r - mirror_right).norm());
        extra = {tracking, (r - mirror_right).norm()};
      }
      return true;  // a tracker only: the operator's own perception decides
    };

    bool completed = true;
    if (rig.scripted()) {
      const auto activate = [](InputSide s) { return OperatorEvent{0, s, OperatorEventType::kActivate}; };
      for (int k = 0; k < 3 && completed; ++k) {
        phase_target = k;
        OperatorPhase phase;
        phase.name = "two forces, target " + std::to_string(k);
        if (k == 0) phase.start_events = {activate(InputSide::kLeft), activate(InputSide::kRight)};
        for (int side = 0; side < 2; ++side) {
          phase.goals[side].kind = WristGoal::Kind::kPoint;
          phase.goals[side].target_W = targets[side][k];
          phase.goals[side].gain = 1.2;
          phase.goals[side].min_pull_m = 0.03;
        }
        phase.tolerance = 0.012;
        phase.done = track;
        completed &= rig.RunPhase(phase, &extra);
      }
      if (completed) {
        mirrored_phase = true;
        OperatorPhase mirror;
        mirror.name = "mirroring with the right input";
        mirror.start_events = {OperatorEvent{0, InputSide::kLeft, OperatorEventType::kDeactivate},
                               OperatorEvent{0, InputSide::kRight, OperatorEventType::kMirror, "", true}};
        mirror.goals[1].kind = WristGoal::Kind::kPoint;
        mirror.goals[1].target_W = mirror_right;
        mirror.goals[1].gain = 1.2;
        mirror.goals[1].min_pull_m = 0.03;
        mirror.tolerance = 0.012;
        mirror.done = track;
        completed &= rig.RunPhase(mirror, &extra);
      }
      rig.Idle(1.0);
    } else {
      rig.RunRecording(300.0);
    }

    MissionChecks checks;
    rig.AddOperatorCheck(completed, &checks);
    nlohmann::json reached = nlohmann::json::array();
    double worst = 0.0;
    for (int k = 0; k < 3; ++k) {
      const bool ok = best[0][k] <= kTolerance && best[1][k] <= kTolerance;
      worst = std::max({worst, best[0][k], best[1][k]});
      reached.push_back({{"left_min_distance_m", best[0][k]}, {"right_min_distance_m", best[1][k]}, {"reached", ok}});
    }
    checks.AddAtMost("every_target_reached", worst, kTolerance, "m");
    // The mirrored arm starts from a different null-space posture than an exact mirror image
    // and carries a different hand (ball centre vs. gripper centre 0.12 m beyond the flange, so
    // the same force moves it less), so its path is judged by direction and size: same
    // direction (cos >= 0.8) and 0.3x..3x the length of the right arm's displacement mirrored.
    const bool mirror_followed = mirror_started && mirror_cosine >= 0.8 && mirror_ratio >= 0.3 && mirror_ratio <= 3.0;
    checks.AddAtMost("mirror_target_reached", best_mirror, kTolerance, "m");
    checks.Add("mirror_followed", mirror_followed,
               "cos " + FormatMeasure(mirror_cosine) + " >= 0.8, length ratio " + FormatMeasure(mirror_ratio) +
                   " in 0.3..3");
    nlohmann::json summary = rig.recorder().Summary(*this, checks);
    summary["targets"] = reached;
    summary["mirror_right_min_distance_m"] = std::isfinite(best_mirror) ? best_mirror : -1.0;
    summary["mirror_tracking_error_m"] = mirror_started ? mirror_tracking : -1.0;
    summary["mirror_direction_cosine"] = mirror_cosine;
    summary["mirror_length_ratio"] = mirror_ratio;
    summary["mirror_followed"] = mirror_followed;
    summary["tolerance_m"] = kTolerance;
    rig.AddTpoSummary(&summary);
    rig.SaveOperatorRecording();
    auto plots = rig.StandardPlots();
    PlotSpec distance =
        TimePlot("Distance to the current targets (mirrored phase: left = mirror tracking error)", "[m]");
    distance.series = {{"left_target_dist", "left"}, {"right_target_dist", "right"}};
    plots.emplace_back("target_distance.png", distance);
    return rig.recorder().Finish(summary, plots);
  }
};

}  // namespace

std::unique_ptr<Mission> MakeTpoArmsWorkspaceMission() { return std::make_unique<ArmsWorkspace>(); }

}  // namespace marionette
