// tpo-teaching [T 4.3.3]: the operator guides the right end-effector with TPO to four marked
// locations and records its pose at each; the robot then replays them autonomously as one
// smooth (minimum-jerk) trajectory. Collision avoidance against the world is on: the locations
// are 15-25 cm above a table, and a gripper dragged along the table top would both stall the
// operator and wind up the joints it holds back. Success (simulator): four poses taught, during
// the replay the end-effector passes within 2 cm of every marked location, and no robot part
// ever touched the table.

#include <cmath>
#include <random>

#include "marionette/missions/tpo_rig.h"
#include "tpo_missions.h"

namespace marionette {
namespace {

constexpr int kTargets = 4;
constexpr double kReplayTolerance = 0.02;

class Teaching final : public Mission {
 public:
  std::string name() const override { return "tpo-teaching"; }
  std::string description() const override {
    return "TelePhysicalOperation teaching: guide the right end-effector to four marked locations, record each pose, "
           "then replay them autonomously; success = the replay passes within 2 cm of every location (simulator).";
  }

  nlohmann::json Run(const MissionOptions& options) override {
    TpoRig rig(options, options.data_dir / "worlds/tpo_teaching.xml", {"replay_target_dist"});
    SimulatedRobot& robot = rig.robot();
    Simulation& sim = robot.sim();
    std::mt19937_64 rng(options.seed);
    // Locations on a 4-cell grid in front of the right arm, jittered by the seed.
    std::uniform_real_distribution<double> jitter(-0.04, 0.04);
    const std::array<Eigen::Vector3d, kTargets> nominal = {
        Eigen::Vector3d(0.58, -0.18, 0.95), Eigen::Vector3d(0.58, -0.42, 0.95),
        Eigen::Vector3d(0.70, -0.42, 0.98), Eigen::Vector3d(0.70, -0.18, 0.98)};
    std::array<Eigen::Vector3d, kTargets> targets;
    for (int k = 0; k < kTargets; ++k) {
      targets[k] = nominal[k] + Eigen::Vector3d(jitter(rng), jitter(rng), 0.5 * jitter(rng));
      sim.PlaceBody("teach_target_" + std::to_string(k), targets[k].x(), targets[k].y(), targets[k].z());
    }
    sim.Forward();
    robot.SetJointPositions(robot.config().Posture("home"));
    robot.SetStaticObstacleAvoidance(true);  // the arm keeps off the table under the locations
    rig.Start();
    const int ee_site = sim.SiteId("right_ee");  // the right_ee control point's site
    const Eigen::Vector3d start = Eigen::Map<const Eigen::Vector3d>(sim.data()->site_xpos + 3 * ee_site);
    std::array<double, kTargets> replay_best;
    replay_best.fill(std::numeric_limits<double>::infinity());
    std::array<double, kTargets> taught_error;
    taught_error.fill(-1.0);
    bool replaying = false;
    std::vector<double> extra(1, 0.0);
    const int table = sim.BodyId("table");
    long table_contact_cycles = 0;
    rig.SetCycleHook([&] {
      if (robot.TouchingContactsWith(table) > 0) {
        ++table_contact_cycles;
        rig.recorder().CountForbiddenContact();
      }
    });
    auto track = [&]() {
      const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(sim.data()->site_xpos + 3 * ee_site);
      double nearest = std::numeric_limits<double>::infinity();
      for (int k = 0; k < kTargets; ++k) {
        const double d = (p - targets[k]).norm();
        nearest = std::min(nearest, d);
        if (replaying || rig.tpo().mode() == TpoMode::kReplay) replay_best[k] = std::min(replay_best[k], d);
      }
      extra = {nearest};
      return rig.tpo().mode() == TpoMode::kTeleoperation;
    };

    bool completed = true;
    if (rig.scripted()) {
      for (int k = 0; k < kTargets && completed; ++k) {
        OperatorPhase guide;
        guide.name = "guide to location " + std::to_string(k);
        if (k == 0) guide.start_events = {OperatorEvent{0, InputSide::kRight, OperatorEventType::kActivate}};
        guide.goals[1].kind = WristGoal::Kind::kPoint;
        guide.goals[1].target_W = targets[k];
        guide.goals[1].gain = 2.0;
        guide.goals[1].min_pull_m = 0.03;
        guide.tolerance = 0.006;
        guide.hold_s = 0.5;
        guide.done = track;
        guide.end_events = {OperatorEvent{0, InputSide::kRight, OperatorEventType::kRecordPose}};
        completed &= rig.RunPhase(guide, &extra);
        taught_error[k] = (Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(sim.data()->site_xpos + 3 * ee_site)) - targets[k]).norm();
      }
      if (completed) {
        // Move the hand away from the last location (towards where it started), then start
        // the replay; the replay begins wherever the hand is, so reaching the start exactly
        // does not matter.
        OperatorPhase away;
        away.name = "away from the last location";
        away.goals[1].kind = WristGoal::Kind::kPoint;
        away.goals[1].target_W = 0.5 * (start + targets[kTargets - 1]);
        away.goals[1].gain = 2.0;
        away.tolerance = 0.03;
        away.timeout_s = 15.0;
        away.done = track;
        rig.RunPhase(away, &extra);
        OperatorPhase replay;
        replay.name = "replay";
        replay.start_events = {OperatorEvent{0, InputSide::kRight, OperatorEventType::kDeactivate},
                               OperatorEvent{0, InputSide::kRight, OperatorEventType::kReplay}};
        replay.hold_s = 0.0;
        replay.timeout_s = 1.0;
        replay.done = [&] { return rig.tpo().mode() == TpoMode::kReplay; };
        completed &= rig.RunPhase(replay, &extra);
        // Replay until the controller hands back teleoperation.
        replaying = true;
        const double begin = sim.time();
        while (sim.time() - begin < 0.1 || rig.tpo().mode() == TpoMode::kReplay) {
          track();
          if (!rig.Cycle(extra) || sim.time() - begin > 60.0) break;
        }
        replaying = false;
      }
      rig.Idle(0.5);
    } else {
      rig.RunRecording(300.0, 1.0, [&] { track(); });
    }

    MissionChecks checks;
    rig.AddOperatorCheck(completed, &checks);
    checks.AddAtLeast("every_location_taught", static_cast<double>(rig.tpo().taught_poses().size()), kTargets, "poses");
    nlohmann::json locations = nlohmann::json::array();
    double worst_replay = 0.0;
    for (int k = 0; k < kTargets; ++k) {
      const bool ok = replay_best[k] <= kReplayTolerance;
      worst_replay = std::max(worst_replay, replay_best[k]);
      locations.push_back({{"position", {targets[k].x(), targets[k].y(), targets[k].z()}},
                           {"taught_error_m", taught_error[k]},
                           {"replay_min_distance_m", std::isfinite(replay_best[k]) ? replay_best[k] : -1.0},
                           {"passed", ok}});
    }
    checks.AddAtMost("replay_passed_every_location", worst_replay, kReplayTolerance, "m");
    checks.AddAtMost("table_never_touched", static_cast<double>(table_contact_cycles), 0.0, "cycles");
    nlohmann::json summary = rig.recorder().Summary(*this, checks);
    summary["locations"] = locations;
    summary["taught_poses"] = rig.tpo().taught_poses().size();
    summary["replay_duration_s"] = rig.tpo().replay_trajectory().duration();
    summary["replay_tolerance_m"] = kReplayTolerance;
    summary["table_contact_cycles"] = table_contact_cycles;
    rig.AddTpoSummary(&summary);
    rig.SaveOperatorRecording();
    auto plots = rig.StandardPlots();
    PlotSpec distance = TimePlot("Distance of the right end-effector to the nearest taught location", "[m]");
    distance.series = {{"replay_target_dist", "nearest location"}};
    plots.emplace_back("location_distance.png", distance);
    PlotSpec ee = TimePlot("Right end-effector position (teaching, then replay)", "[m]");
    ee.series = {{"right_ee_x", "x"}, {"right_ee_y", "y"}, {"right_ee_z", "z"}};
    plots.emplace_back("right_ee_position.png", ee);
    return rig.recorder().Finish(summary, plots);
  }
};

}  // namespace

std::unique_ptr<Mission> MakeTpoTeachingMission() { return std::make_unique<Teaching>(); }

}  // namespace marionette
