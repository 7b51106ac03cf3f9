// Mission "laser-waypoints" [T 7.5.1]: a person points a laser at four waypoints on a
// whiteboard; the robot's head follows the spot and its left end-effector tracks it 0.1 m short
// along x (tree data/trees/laser/waypoints.xml). Between the second and third waypoint the
// laser goes off for a while: the robot must hold, then resume when the spot is back.
// Success (from the simulator): at each waypoint the end-effector stops within 2 cm of the
// offset target; it held still while the spot was lost; no NaN, no limit exceeded.
#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "laser_missions.h"
#include "marionette/laser_sim/laser_pointer.h"
#include "marionette/missions/laser_rig.h"

namespace marionette {
namespace {

constexpr double kBoardX = 0.80;            // board face
const Eigen::Vector3d kOffset(-0.1, 0, 0);  // final_goal_distance of LeftArmTracking (base axes)
constexpr double kTolerance = 0.02;         // success: tip within 2 cm of the offset target
constexpr int kWaypoints = 4;
const Eigen::Vector3d kStart(kBoardX, 0.2, 1.12);  // where the person first points
constexpr double kBallClearance = 0.085;           // hand ball radius 0.071 + margin

class LaserWaypoints final : public Mission {
 public:
  std::string name() const override { return "laser-waypoints"; }
  std::string description() const override {
    return "Laser-guided left end-effector through 4 whiteboard waypoints (offset -0.1 m x), spot detector in the loop (summary: perception)";
  }

  nlohmann::json Run(const MissionOptions& options) override {
    LaserRigParams params;
    params.tree = options.data_dir / "trees/laser/waypoints.xml";
    params.pointer.hand_W = Eigen::Vector3d(0.50, 1.185, 1.34);
    params.pointer.sweep_speed_m_s = 0.25;
    LaserRig rig(options, options.data_dir / "worlds/laser_waypoints.xml", params,
                 {"goal_x", "goal_y", "goal_z", "target_x", "target_y", "target_z"});
    SimulatedRobot& robot = rig.robot();
    Eigen::VectorXd home = robot.config().Posture("home");
    robot.SetJointPositions(home);
    rig.Start();

    // Waypoints drawn from the seed on the board, at least 8 cm apart.
    std::mt19937_64 rng(options.seed * 2654435761ULL + 11);
    std::uniform_real_distribution<double> uy(0.10, 0.30), uz(1.00, 1.25);
    std::vector<Eigen::Vector3d> pool;
    while (static_cast<int>(pool.size()) < kWaypoints) {
      const Eigen::Vector3d p(kBoardX, uy(rng), uz(rng));
      bool ok = (p - kStart).norm() >= 0.08;
      for (const Eigen::Vector3d& w : pool) ok = ok && (w - p).norm() >= 0.08;
      if (ok) pool.push_back(p);
    }
    // The person points at them in an order the robot can follow, as one would: next the one the
    // robot can see now (its arm does not hide it from the head camera, it lies inside the
    // camera's view), whose beam the arm does not block on the way, in drawing order otherwise.
    const mjModel* m = robot.sim().model();
    const mjData* d = robot.sim().data();
    const int camera_site = robot.sim().SiteId("head_camera_site");
    const Eigen::Vector3d hand = params.pointer.hand_W;
    auto pointable = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& hand_from) {
      const Eigen::Vector3d camera = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * camera_site);
      const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * camera_site);
      const Eigen::Vector3d in_camera = R.transpose() * (p - camera);  // MuJoCo camera: looks along -z
      const bool in_view = in_camera.z() < 0 && std::abs(in_camera.y() / -in_camera.z()) < std::tan(0.25) &&
                           std::abs(in_camera.x() / -in_camera.z()) < std::tan(0.5);
      if (!in_view || !VisibleFrom(m, d, camera, p, 0.01)) return false;
      // The beam on its way: the hand moves from where it is towards the new target.
      for (int k = 0; k <= 10; ++k) {
        const Eigen::Vector3d ee = hand_from + (p + kOffset - hand_from) * (k / 10.0);
        const Eigen::Vector3d beam = p - hand;
        const double s = std::clamp((ee - hand).dot(beam) / beam.squaredNorm(), 0.0, 0.97);
        if ((hand + s * beam - ee).norm() < kBallClearance) return false;
      }
      return true;
    };
    std::vector<Eigen::Vector3d> waypoints;
    int via_points = 0;

    Eigen::Vector3d target = pool.front() + kOffset;
    std::vector<double> extra(6, std::nan(""));
    auto update_extra = [&] {
      const SpotEstimate& s = rig.spot();
      for (int k = 0; k < 3; ++k) extra[k] = s.valid ? s.p_R[k] + kOffset[k] : std::nan("");
      for (int k = 0; k < 3; ++k) extra[3 + k] = target[k];
    };
    const std::string ee_site = robot.config().end_effectors.at("left").site;
    // The operator watches the hand: it has stopped once it moved less than 3 mm in 0.5 s.
    Eigen::Vector3d last_ee = rig.SitePosition(ee_site);
    double still_since = rig.time();
    auto hand_still = [&] {
      const Eigen::Vector3d p = rig.SitePosition(ee_site);
      if ((p - last_ee).norm() > 0.003) {
        last_ee = p;
        still_since = rig.time();
      }
      return rig.time() - still_since > 0.5;
    };
    rig.SetCycleHook(update_extra);

    // The person switches the pointer on at the board's centre, where the head camera looks.
    rig.pointer().SetLaserOn(true);
    rig.pointer().SetAim(kStart);
    rig.RunUntil(1.5, {}, &extra);
    rig.SaveCameraImage(options.out_dir / "head_camera_start.png");

    nlohmann::json per_waypoint = nlohmann::json::array();
    bool all_reached = true;
    double held_max_speed = 0.0;
    bool resumed = false;
    for (int i = 0; i < kWaypoints; ++i) {
      auto first_pointable = [&](const std::vector<Eigen::Vector3d>& points) {
        for (std::size_t k = 0; k < points.size(); ++k)
          if (pointable(points[k], rig.SitePosition(ee_site))) return static_cast<int>(k);
        return -1;
      };
      int next = first_pointable(pool);
      if (next < 0) {
        // None can be pointed at from here (the arm is in the way): lead the arm elsewhere on
        // the board first, the nearest place that can be pointed at, then try again.
        std::vector<Eigen::Vector3d> vias;
        for (double y = 0.10; y <= 0.301; y += 0.05)
          for (double z = 1.0; z <= 1.251; z += 0.05)
            if ((Eigen::Vector3d(kBoardX, y, z) - (target - kOffset)).norm() > 0.1) vias.emplace_back(kBoardX, y, z);
        std::sort(vias.begin(), vias.end(), [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
          return (a - (target - kOffset)).norm() < (b - (target - kOffset)).norm();
        });
        const int via = first_pointable(vias);
        if (via >= 0) {
          target = vias[via] + kOffset;
          rig.pointer().AimAt(rig.time(), vias[via]);
          still_since = rig.time();
          rig.RunUntil(15.0, [&] { return rig.time() > rig.pointer().sweep_end_s() + 1.0 && hand_still(); }, &extra);
          ++via_points;
        }
        next = std::max(0, first_pointable(pool));
      }
      waypoints.push_back(pool[next]);
      pool.erase(pool.begin() + static_cast<long>(next));
      target = waypoints[i] + kOffset;
      const double start = rig.time();
      rig.pointer().AimAt(start, waypoints[i]);
      rig.MarkSpotMoved();
      double wait_from = rig.pointer().sweep_end_s();
      if (i == 2) {
        // The laser goes off while the hand is on its way: once the spot is lost (tracker
        // timeout; longer when the hand itself hides the spot) the robot must hold, and resume
        // when the spot is back.
        rig.RunUntil(rig.pointer().sweep_end_s() + 0.3 - rig.time(), {}, &extra);
        rig.pointer().SetLaserOn(false);
        rig.RunUntil(2.0, {}, &extra);
        Eigen::Vector3d before = rig.SitePosition(ee_site);
        rig.RunUntil(1.0, [&] {
          const Eigen::Vector3d p = rig.SitePosition(ee_site);
          held_max_speed = std::max(held_max_speed, (p - before).norm() / robot.dt());
          before = p;
          return false;
        }, &extra);
        rig.pointer().SetLaserOn(true);
        rig.MarkSpotMoved();
        wait_from = rig.time();
      }
      still_since = rig.time();
      last_ee = rig.SitePosition(ee_site);
      rig.RunUntil(25.0, [&] { return rig.time() > wait_from + 1.0 && hand_still(); }, &extra);
      const Eigen::Vector3d tip = rig.SitePosition(ee_site);
      const double error = (tip - target).norm();
      if (i == 2) resumed = error < 0.05;
      rig.SaveCameraImage(options.out_dir / ("head_camera_waypoint_" + std::to_string(i + 1) + ".png"));
      all_reached = all_reached && error <= kTolerance;
      per_waypoint.push_back({{"waypoint", {waypoints[i].x(), waypoints[i].y(), waypoints[i].z()}},
                              {"target", {target.x(), target.y(), target.z()}},
                              {"tip", {tip.x(), tip.y(), tip.z()}},
                              {"error_m", error},
                              {"time_s", rig.time() - start}});
    }
    rig.RunUntil(0.5, {}, &extra);

    const bool held = held_max_speed < 0.01;  // m/s of the tip while the spot was lost
    const bool success = all_reached && held && resumed;
    nlohmann::json summary = rig.recorder().CommonSummary(name(), success);
    summary["description"] = description();
    summary["seed"] = options.seed;
    summary["waypoints"] = per_waypoint;
    summary["via_points"] = via_points;  // detours the person made to lead the arm out of the way
    summary["tolerance_m"] = kTolerance;
    summary["lost_spot_max_tip_speed_m_s"] = held_max_speed;
    summary["held_while_spot_lost"] = held;
    summary["resumed_after_spot_returned"] = resumed;
    rig.AddLaserSummary(&summary);

    const std::vector<ShadedInterval> arm = rig.Shading({"LeftArmTracking"});
    std::vector<std::pair<std::string, PlotSpec>> plots;
    PlotSpec position;
    position.title = "Left end-effector (solid) and laser spot with the -0.1 m x offset (dashed)";
    position.x_label = "time [s]";
    position.y_label = "position [m]";
    position.x_column = "t";
    position.series = {{"left_ee_x", "ee x", false, "#d62728"}, {"left_ee_y", "ee y", false, "#2ca02c"},
                       {"left_ee_z", "ee z", false, "#1f77b4"}, {"goal_x", "spot x - 0.1", true, "#d62728"},
                       {"goal_y", "spot y", true, "#2ca02c"},   {"goal_z", "spot z", true, "#1f77b4"}};
    position.intervals = arm;
    plots.emplace_back("left_arm_tracking.png", position);
    PlotSpec velocity;
    velocity.title = "Left arm velocity references (PID)";
    velocity.x_label = "time [s]";
    velocity.y_label = "[m/s]";
    velocity.x_column = "t";
    velocity.series = {{"left_arm_vx", "vx"}, {"left_arm_vy", "vy"}, {"left_arm_vz", "vz"}};
    velocity.intervals = arm;
    plots.emplace_back("left_arm_velocity.png", velocity);
    PlotSpec perception;
    perception.title = "Laser spot: where it is (dashed) and the robot's estimate (solid)";
    perception.x_label = "time [s]";
    perception.y_label = "[m]";
    perception.x_column = "t";
    perception.series = {{"spot_y", "estimate y"}, {"spot_z", "estimate z"}, {"hit_y", "true y", true},
                         {"hit_z", "true z", true}, {"laser_on", "laser on"}};
    plots.emplace_back("spot.png", perception);
    return rig.recorder().Finish(summary, plots);
  }
};

}  // namespace

std::unique_ptr<Mission> MakeLaserWaypointsMission() { return std::make_unique<LaserWaypoints>(); }

}  // namespace marionette
