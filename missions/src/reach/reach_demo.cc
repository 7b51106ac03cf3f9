// reach-demo mission.
//
// Scene (from the seed): table anywhere in x ∈ [1.6, 2.2] m, y ∈ [-0.5, 0.5] m, yaw ∈
// [-0.35, 0.35] rad in front of the robot; four targets on the robot-facing half of the top,
// at least 12 cm apart. Controller, per 1 ms cycle, through the prioritized IK:
//   0 (safety)    inequality: the base may not approach the table edge closer than 0.6 m
//   1 (Cartesian) right gripper tip position towards the current waypoint (above, touch, above)
//                 and tool axis pointing down (2 rotational rows)
//   2             base yaw facing the table
//   posture       arms/torso/squat back to the "home" posture in the remaining null space
// The base moves as part of the IK solution. Success: each target was touched — the simulated
// tip site came within 1 cm of the target site — read from MuJoCo, not from the controller —
// and no robot part other than the gripper ever touched the table.

#include "reach_demo.h"

#include <cmath>
#include <random>

#include "marionette/missions/mission_recorder.h"
#include "marionette/missions/simulated_robot.h"
#include "marionette/mujoco/contacts.h"

namespace marionette {
namespace {

constexpr int kTargets = 4;
constexpr double kTouchTolerance = 0.01;     // m, success criterion
constexpr double kBaseStandoff = 0.60;       // m, base origin to the table's near edge
constexpr double kTableHalfDepth = 0.40;     // m (table top is 0.8 x 1.2 m)
constexpr double kApproachHeight = 0.08;     // m above a target
constexpr double kMaxSimTime = 120.0;        // s

struct Scene {
  Eigen::Vector3d table_position;
  double table_yaw = 0.0;
  std::array<Eigen::Vector3d, kTargets> targets;
};

Scene DrawScene(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(1.6, 2.2), uy(-0.5, 0.5), uyaw(-0.35, 0.35);
  Scene s;
  s.table_position = Eigen::Vector3d(ux(rng), uy(rng), 0.75);
  s.table_yaw = uyaw(rng);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(s.table_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::uniform_real_distribution<double> lx(-0.33, -0.12), ly(-0.45, 0.45);
  std::vector<Eigen::Vector2d> local;
  while (static_cast<int>(local.size()) < kTargets) {
    const Eigen::Vector2d p(lx(rng), ly(rng));
    bool far_enough = true;
    for (const auto& other : local) far_enough &= (p - other).norm() >= 0.12;
    if (far_enough) local.push_back(p);
  }
  // Visit them from the robot's left to right so the arm sweeps once.
  std::sort(local.begin(), local.end(), [](const auto& a, const auto& b) { return a.y() > b.y(); });
  for (int i = 0; i < kTargets; ++i)
    s.targets[i] = s.table_position + R * Eigen::Vector3d(local[i].x(), local[i].y(), 0.0);
  return s;
}

void PlaceScene(const Scene& scene, Simulation* sim) {
  mjModel* m = sim->model();
  const int table = sim->BodyId("table");
  for (int k = 0; k < 3; ++k) m->body_pos[3 * table + k] = scene.table_position[k];
  m->body_quat[4 * table + 0] = std::cos(scene.table_yaw / 2);
  m->body_quat[4 * table + 1] = 0.0;
  m->body_quat[4 * table + 2] = 0.0;
  m->body_quat[4 * table + 3] = std::sin(scene.table_yaw / 2);
  for (int i = 0; i < kTargets; ++i) {
    const int b = sim->BodyId("target_" + std::to_string(i));
    for (int k = 0; k < 3; ++k) m->body_pos[3 * b + k] = scene.targets[i][k];
  }
  sim->Forward();
}

Eigen::Vector3d SitePosition(const Simulation& sim, int site) {
  return Eigen::Map<const Eigen::Vector3d>(sim.data()->site_xpos + 3 * site);
}

// Touching contacts between the table and robot geoms other than the gripper's (touching the
// table top with the tip is the task; any other robot contact with the table is a collision).
// Bodies are looked up once; Count() runs every control cycle.
class TableCollisions {
 public:
  explicit TableCollisions(const Simulation& sim)
      : sim_(sim), table_(sim.BodyId("table")), robot_root_(sim.BodyId("base_link")),
        jaw_base_(sim.BodyId("dagana_base")), jaw_top_(sim.BodyId("dagana_top_jaw")) {}
  int Count() const {
    const mjModel* m = sim_.model();
    return CountTouchingContacts(m, sim_.data(), [&](int b1, int b2) {
      const int other = b1 == table_ ? b2 : (b2 == table_ ? b1 : -1);
      return other >= 0 && m->body_rootid[other] == robot_root_ && other != jaw_base_ && other != jaw_top_;
    });
  }

 private:
  const Simulation& sim_;
  int table_, robot_root_, jaw_base_, jaw_top_;
};

Eigen::Vector3d LimitNorm(const Eigen::Vector3d& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm ? Eigen::Vector3d(v * (max_norm / n)) : v;
}

class ReachDemo final : public Mission {
 public:
  std::string name() const override { return "reach-demo"; }
  std::string description() const override {
    return "CENTAURO-like robot drives to a table and touches four marked points with the right gripper tip "
           "through the whole-body IK (base included); success = each point touched within 1 cm.";
  }

  nlohmann::json Run(const MissionOptions& options) override {
    if (!options.operator_input.empty())
      throw std::invalid_argument("reach-demo has no operator: --operator " + options.operator_input +
                                  " applies to the TPO missions");
    SimulatedRobot robot(options.world.empty() ? options.data_dir / "worlds/reach_demo.xml" : options.world,
                         options.data_dir / "robots/centauro_like/robot.yaml");
    Simulation& sim = robot.sim();
    const Scene scene = DrawScene(options.seed);
    PlaceScene(scene, &sim);
    robot.SetJointPositions(robot.config().Posture("home"));

    const KinematicModel& model = robot.model();
    const LinkFrame tip = robot.SiteFrame(robot.config().end_effectors.at("right").site);
    const int tip_site = sim.SiteId(robot.config().end_effectors.at("right").site);
    std::array<int, kTargets> target_sites;
    for (int i = 0; i < kTargets; ++i) target_sites[i] = sim.SiteId("target_" + std::to_string(i) + "_site");
    const int base_link = model.LinkIndex(robot.config().root_body);
    const Eigen::VectorXd home = robot.config().Posture("home");
    const std::vector<int>& io_q = robot.controller().params().io_joint_q;
    const Eigen::Vector3d table_normal(std::cos(scene.table_yaw), std::sin(scene.table_yaw), 0.0);
    const Eigen::Vector3d near_edge = scene.table_position - kTableHalfDepth * table_normal;

    // Waypoints: above, touch, above for each target.
    struct Waypoint { Eigen::Vector3d p; int target; bool touch; };
    std::vector<Waypoint> waypoints;
    for (int i = 0; i < kTargets; ++i) {
      const Eigen::Vector3d above = scene.targets[i] + Eigen::Vector3d(0, 0, kApproachHeight);
      waypoints.push_back({above, i, false});
      waypoints.push_back({scene.targets[i], i, true});
      waypoints.push_back({above, i, false});
    }

    MissionRecorder recorder(&robot, options,
                             {"tip_x", "tip_y", "tip_z", "goal_x", "goal_y", "goal_z", "tip_error", "tip_speed",
                              "base_edge_distance", "waypoint", "ik_saturated"});
    std::array<double, kTargets> best_distance;
    best_distance.fill(std::numeric_limits<double>::infinity());
    std::array<double, kTargets> touch_time{};
    std::size_t current = 0;
    double settle_start = -1.0;
    double min_edge_distance = std::numeric_limits<double>::infinity();
    long saturated_cycles = 0;
    Eigen::VectorXd posture_qdot = Eigen::VectorXd::Zero(model.num_q());
    Eigen::VectorXd posture_weights = Eigen::VectorXd::Zero(model.num_q());
    for (int qi : io_q) posture_weights[qi] = 1.0;
    std::vector<double> extra(11, 0.0);
    Eigen::Vector3d previous_tip = SitePosition(sim, tip_site);
    const TableCollisions table_collisions(sim);
    long collision_cycles = 0;

    while (current < waypoints.size() && sim.time() < kMaxSimTime) {
      robot.BeginCycle();
      WholeBodyController& wb = robot.controller();
      const Waypoint& goal = waypoints[current];
      const RigidTransform X_tip = robot.FramePoseNow(tip);
      const Eigen::Vector3d error = goal.p - X_tip.translation;

      // 1: tip position and tool axis down.
      CartesianTask reach;
      reach.priority = 1;
      reach.link = tip.link;
      reach.p_LP = tip.X_LP.translation;
      const double speed = goal.touch ? 0.06 : 0.30;
      reach.velocity.head<3>() = LimitNorm(2.0 * error, speed);
      const Eigen::Vector3d tool_axis = X_tip.rotation.col(2);
      reach.velocity.tail<3>() = LimitNorm(2.0 * tool_axis.cross(-Eigen::Vector3d::UnitZ()), 0.8);
      reach.weights << 1, 1, 1, 1, 1, 0;
      wb.ik().AddTask(reach);

      // 0: keep the base out of the table: approach speed along the normal <= k (d - d_min).
      const Eigen::Vector3d p_base = wb.data().X_RL[base_link].translation;
      const double edge_distance = table_normal.dot(near_edge - p_base);
      min_edge_distance = std::min(min_edge_distance, edge_distance);
      CartesianTask keep_out;
      keep_out.priority = 0;
      keep_out.link = base_link;
      keep_out.upper_bound_only = true;
      keep_out.R_RT.col(0) = table_normal;
      keep_out.R_RT.col(1) = Eigen::Vector3d::UnitZ().cross(table_normal);
      keep_out.R_RT.col(2) = Eigen::Vector3d::UnitZ();
      keep_out.velocity.setZero();
      keep_out.velocity[0] = 1.0 * (edge_distance - kBaseStandoff);
      keep_out.weights << 1, 0, 0, 0, 0, 0;
      wb.ik().AddTask(keep_out);

      // 2: base yaw facing the table.
      CartesianTask face;
      face.priority = 2;
      face.link = base_link;
      const double yaw = robot.state().base_pose.z();
      face.velocity.setZero();
      face.velocity[5] = 1.0 * std::remainder(scene.table_yaw - yaw, 2 * M_PI);
      face.weights << 0, 0, 0, 0, 0, 1;
      wb.ik().AddTask(face);

      // Posture: back to home.
      for (std::size_t i = 0; i < io_q.size(); ++i)
        posture_qdot[io_q[i]] = 1.0 * (home[static_cast<Eigen::Index>(i)] - wb.q()[io_q[i]]);
      wb.ik().SetPosture(posture_qdot, posture_weights);

      robot.command().gripper_opening = 0.0;  // closed jaws make a pointed tip
      const IkResult ik = robot.EndCycle();
      if (ik.status != IkStatus::kOk) ++saturated_cycles;

      // Judge from the simulator.
      if (table_collisions.Count() > 0) {
        ++collision_cycles;
        recorder.CountForbiddenContact();
      }
      const Eigen::Vector3d p_tip = SitePosition(sim, tip_site);
      if (goal.touch) {
        const double d = (p_tip - SitePosition(sim, target_sites[goal.target])).norm();
        if (d < best_distance[goal.target]) {
          best_distance[goal.target] = d;
          touch_time[goal.target] = sim.time();
        }
      }
      // Waypoint reached when the tip has settled near it (0.3 s for touches).
      const double reach_tolerance = goal.touch ? 0.003 : 0.02;
      if (error.norm() < reach_tolerance) {
        if (settle_start < 0) settle_start = sim.time();
        if (!goal.touch || sim.time() - settle_start > 0.3) {
          ++current;
          settle_start = -1.0;
        }
      } else {
        settle_start = -1.0;
      }
      if (recorder.RowDue()) {
        const double tip_speed = (p_tip - previous_tip).norm() / robot.dt();
        extra = {p_tip.x(), p_tip.y(), p_tip.z(), goal.p.x(), goal.p.y(), goal.p.z(), error.norm(), tip_speed,
                 edge_distance, static_cast<double>(current), static_cast<double>(ik.saturated_joints)};
      }
      previous_tip = p_tip;
      if (!recorder.AfterCycle(extra)) break;  // viewer closed
    }

    MissionChecks checks;
    checks.AddAtLeast("every_waypoint_reached", static_cast<double>(current), static_cast<double>(waypoints.size()),
                      "waypoints");
    nlohmann::json targets = nlohmann::json::array();
    double worst = 0.0;
    for (int i = 0; i < kTargets; ++i) {
      const bool touched = best_distance[i] <= kTouchTolerance;
      worst = std::max(worst, best_distance[i]);
      targets.push_back({{"position", {scene.targets[i].x(), scene.targets[i].y(), scene.targets[i].z()}},
                         {"min_distance_m", std::isfinite(best_distance[i]) ? best_distance[i] : -1.0},
                         {"touched", touched},
                         {"time_s", touch_time[i]}});
    }
    checks.AddAtMost("every_point_touched", worst, kTouchTolerance, "m");
    checks.AddAtMost("table_touched_only_by_gripper", static_cast<double>(collision_cycles), 0.0, "cycles");
    nlohmann::json summary = recorder.Summary(*this, checks);
    summary["targets"] = targets;
    summary["targets_touched"] = std::count_if(targets.begin(), targets.end(), [](const auto& t) { return t["touched"].template get<bool>(); });
    summary["touch_tolerance_m"] = kTouchTolerance;
    summary["min_base_edge_distance_m"] = min_edge_distance;
    summary["base_standoff_m"] = kBaseStandoff;
    summary["ik_saturated_cycles"] = saturated_cycles;
    summary["robot_table_collision_cycles"] = collision_cycles;
    summary["waypoints_reached"] = current;
    summary["waypoints"] = waypoints.size();
    summary["table"] = {{"x", scene.table_position.x()}, {"y", scene.table_position.y()}, {"yaw", scene.table_yaw}};

    PlotSpec tip_plot = TimePlot("Right gripper tip: position (solid) and waypoint (dashed)", "position [m]");
    tip_plot.series = {{"tip_x", "tip x"}, {"tip_y", "tip y"}, {"tip_z", "tip z"},
                       {"goal_x", "goal x", true}, {"goal_y", "goal y", true}, {"goal_z", "goal z", true}};
    PlotSpec error_plot = TimePlot("Tip error to waypoint and base distance to the table edge", "[m]");
    error_plot.series = {{"tip_error", "tip error"}, {"base_edge_distance", "base to edge"}};
    PlotSpec base_plot = TimePlot("Mobile base pose (odometry)", "[m], [rad]");
    base_plot.series = {{"base_x", "x"}, {"base_y", "y"}, {"base_yaw", "yaw"}};
    PlotSpec joints_plot = TimePlot("Right arm joint positions", "[rad]");
    for (int k = 1; k <= 7; ++k) joints_plot.series.push_back({"q_j_arm2_" + std::to_string(k), "j_arm2_" + std::to_string(k)});
    return recorder.Finish(summary, {{"tip_position.png", tip_plot},
                                     {"tip_error.png", error_plot},
                                     {"base_pose.png", base_plot},
                                     {"right_arm_joints.png", joints_plot}});
  }
};

}  // namespace

std::unique_ptr<Mission> MakeReachDemoMission() { return std::make_unique<ReachDemo>(); }

}  // namespace marionette
