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
constexpr double kLaserOff_s = 3.0;         // the laser is off this long during the third waypoint
constexpr double kHoldBrake_s = 0.2;        // the hand may brake this long once the spot is lost
constexpr double kHeldSpeed = 0.01;         // m/s: "held still"
constexpr int kWaypoints = 4;
const Eigen::Vector3d kStart(kBoardX, 0.2, 1.12);  // where the person first points
constexpr double kBallClearance = 0.085;           // hand ball radius 0.071 + margin

// Distance from `x` to the segment from `a` towards `b`, up to the fraction `until` of it.
double DistanceToSegment(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double until) {
  const Eigen::Vector3d ab = b - a;
  const double s = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, until);
  return (a + s * ab - x).norm();
}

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
    // A person flicks the pointer from one waypoint to the next (a quarter of a second): a slow
    // sweep would drag the spot behind the robot's own hand, where the head camera loses it.
    params.pointer.sweep_speed_m_s = 0.8;
    params.pointer.min_sweep_s = 0.25;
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
    const std::string ee_site = robot.config().end_effectors.at("left").site;
    // The beam on its way: the hand moves from where it is towards the new target.
    auto beam_clear = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& hand_from) {
      for (int k = 0; k <= 10; ++k) {
        const Eigen::Vector3d ee = hand_from + (p + kOffset - hand_from) * (k / 10.0);
        if (DistanceToSegment(ee, hand, p, 0.97) < kBallClearance) return false;  // the beam's last 3 % may touch
      }
      return true;
    };
    auto camera_position = [&] { return Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * camera_site)); };
    auto in_camera_frame = [&](const Eigen::Vector3d& p) {  // MuJoCo camera: looks along -z
      const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * camera_site);
      return Eigen::Vector3d(R.transpose() * (p - camera_position()));
    };
    auto pointable = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& hand_from) {
      const Eigen::Vector3d camera = camera_position();
      const Eigen::Vector3d in_camera = in_camera_frame(p);
      const bool in_view = in_camera.z() < 0 && std::abs(in_camera.y() / -in_camera.z()) < std::tan(0.25) &&
                           std::abs(in_camera.x() / -in_camera.z()) < std::tan(0.5);
      return in_view && VisibleFrom(m, d, camera, p, 0.01) && beam_clear(p, hand_from);
    };
    std::vector<Eigen::Vector3d> waypoints;
    int via_points = 0;
    // What the hand would hide were it resting at the offset target of board point `at`: its ball
    // and its forearm (as the forearm lies now, moved with the hand) seen from the head camera.
    const int elbow_body = robot.sim().BodyId("arm1_4");
    auto visible_with_hand_at = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& at) {
      const Eigen::Vector3d camera = camera_position();
      const Eigen::Vector3d in_camera = in_camera_frame(p);  // in view across (the head only pitches)
      if (!(in_camera.z() < 0 && std::abs(in_camera.x() / -in_camera.z()) < std::tan(0.5))) return false;
      // ... and up-down within the view of a head that the gaze has pointed at `at`.
      auto elevation = [&](const Eigen::Vector3d& q) {
        return std::atan2(q.z() - camera.z(), std::hypot(q.x() - camera.x(), q.y() - camera.y()));
      };
      if (std::abs(elevation(p) - elevation(at)) > 0.24) return false;
      const Eigen::Vector3d ball_now = rig.SitePosition(ee_site);
      const Eigen::Vector3d forearm = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * elbow_body) - ball_now;
      const Eigen::Vector3d ball = at + kOffset;
      for (int k = 0; k <= 10; ++k) {
        const Eigen::Vector3d c = ball + forearm * (k / 10.0);
        const double radius = k == 0 ? kBallClearance : 0.075;
        if (DistanceToSegment(c, camera, p, 1.0) < radius) return false;
      }
      return true;
    };
    // The shortest chain of board points (fewest hops, then shortest) from the spot now to some
    // waypoint left, each visible to the head camera with the hand resting at the one before: the
    // first hop checked in the simulator (pointable), the later ones predicted. Returns the
    // points before the waypoint; empty when there is none.
    auto plan_vias = [&](const Eigen::Vector3d& from) {
      std::vector<Eigen::Vector3d> nodes = {from};
      for (double y = 0.0; y <= 0.451; y += 0.05)
        for (double z = 0.90; z <= 1.301; z += 0.05) nodes.emplace_back(kBoardX, y, z);
      const std::size_t first_goal = nodes.size();
      nodes.insert(nodes.end(), pool.begin(), pool.end());
      const Eigen::Vector3d hand_now = rig.SitePosition(ee_site);
      std::vector<double> cost(nodes.size(), 1e9);
      std::vector<int> parent(nodes.size(), -1);
      std::vector<bool> done(nodes.size(), false);
      cost[0] = 0.0;
      for (;;) {
        int u = -1;
        for (std::size_t k = 0; k < nodes.size(); ++k)
          if (!done[k] && cost[k] < 1e9 && (u < 0 || cost[k] < cost[u])) u = static_cast<int>(k);
        if (u < 0) return std::vector<Eigen::Vector3d>{};
        if (static_cast<std::size_t>(u) >= first_goal) {
          std::vector<Eigen::Vector3d> chain;
          for (int k = parent[u]; k > 0; k = parent[k]) chain.insert(chain.begin(), nodes[k]);
          return chain;
        }
        done[u] = true;
        for (std::size_t k = 1; k < nodes.size(); ++k) {
          if (done[k] || (nodes[k] - nodes[u]).norm() < 0.05) continue;
          const double c = cost[u] + 1.0 + (nodes[k] - nodes[u]).norm();
          if (c >= cost[k]) continue;
          const bool ok = u == 0 ? pointable(nodes[k], hand_now)
                                 : visible_with_hand_at(nodes[k], nodes[u]) && beam_clear(nodes[k], nodes[u] + kOffset);
          if (!ok) continue;
          cost[k] = c;
          parent[k] = u;
        }
      }
    };

    Eigen::Vector3d target = pool.front() + kOffset;
    std::vector<double> extra(6, std::nan(""));
    auto update_extra = [&] {
      const SpotEstimate& s = rig.spot();
      for (int k = 0; k < 3; ++k) extra[k] = s.valid ? s.p_R[k] + kOffset[k] : std::nan("");
      for (int k = 0; k < 3; ++k) extra[3 + k] = target[k];
    };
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
    double worst_error = 0.0;
    double held_max_speed = 0.0;
    double lost_at = -1.0;       // s after the laser went off that the tracker reported the spot lost
    double held_duration = 0.0;  // s of holding judged (lost + braking until the laser is back)
    bool resumed = false;
    for (int i = 0; i < kWaypoints; ++i) {
      // The person picks the first waypoint (drawing order) the robot can see now; when the hand
      // hides them all, they lead it there through places it can see (PlanVias), re-planning
      // after each, as the prediction of what the hand will hide is only approximate.
      int next = -1;
      for (int attempt = 0; attempt < 4; ++attempt) {
        const Eigen::Vector3d hand_at = rig.SitePosition(ee_site);
        for (std::size_t k = 0; k < pool.size() && next < 0; ++k)
          if (pointable(pool[k], hand_at)) next = static_cast<int>(k);
        if (next >= 0) break;
        const std::vector<Eigen::Vector3d> vias = plan_vias(target - kOffset);
        if (vias.empty()) break;
        for (const Eigen::Vector3d& via : vias) {
          target = via + kOffset;
          rig.pointer().AimAt(rig.time(), via);
          rig.MarkSpotMoved();
          still_since = rig.time();
          rig.RunUntil(15.0, [&] { return rig.time() > rig.pointer().sweep_end_s() + 1.0 && hand_still(); }, &extra);
          ++via_points;
        }
      }
      next = std::max(next, 0);  // none found: the person points at the next anyway (the mission will tell)
      waypoints.push_back(pool[next]);
      pool.erase(pool.begin() + static_cast<long>(next));
      target = waypoints[i] + kOffset;
      const double start = rig.time();
      rig.pointer().AimAt(start, waypoints[i]);
      rig.MarkSpotMoved();
      double wait_from = rig.pointer().sweep_end_s();
      if (i == 2) {
        // The laser goes off while the hand is on its way (the spot seen still for 0.8 s: the
        // estimate has settled): once the spot is lost (tracker timeout; longer when the hand
        // itself hides the spot) the robot must hold, and resume when the spot is back.
        rig.RunUntil(rig.pointer().sweep_end_s() + 0.8 - rig.time(), {}, &extra);
        rig.pointer().SetLaserOn(false);
        const double off_at = rig.time();
        Eigen::Vector3d before = rig.SitePosition(ee_site);
        held_max_speed = 0.0;
        rig.RunUntil(kLaserOff_s, [&] {
          const Eigen::Vector3d p = rig.SitePosition(ee_site);
          const double speed = (p - before).norm() / robot.dt();
          before = p;
          if (!rig.spot().valid && lost_at < 0) lost_at = rig.time() - off_at;
          if (lost_at >= 0 && rig.time() - off_at >= lost_at + kHoldBrake_s) {
            held_max_speed = std::max(held_max_speed, speed);
            held_duration += robot.dt();
          }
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
      worst_error = std::max(worst_error, error);
      per_waypoint.push_back({{"waypoint", {waypoints[i].x(), waypoints[i].y(), waypoints[i].z()}},
                              {"target", {target.x(), target.y(), target.z()}},
                              {"tip", {tip.x(), tip.y(), tip.z()}},
                              {"error_m", error},
                              {"time_s", rig.time() - start}});
    }
    rig.RunUntil(0.5, {}, &extra);

    // Held: from the moment the tracker reported the spot lost (plus the braking time) until the
    // laser came back, the tip moved slower than 1 cm/s.
    const bool held = lost_at >= 0 && held_max_speed < kHeldSpeed;
    MissionChecks checks;
    checks.AddAtMost("every_waypoint_reached", worst_error, kTolerance, "m");
    checks.Add("held_while_spot_lost", held,
               lost_at < 0 ? "the spot was never reported lost while the laser was off"
                           : "tip " + FormatMeasure(held_max_speed) + " m/s < " + FormatMeasure(kHeldSpeed) + " m/s for " +
                                 FormatMeasure(held_duration) + " s (lost " + FormatMeasure(lost_at) + " s after off)");
    checks.Add("resumed_after_spot_returned", resumed, resumed ? "tracking again" : "did not come within 5 cm");
    nlohmann::json summary = rig.recorder().Summary(*this, checks);
    summary["waypoints"] = per_waypoint;
    summary["via_points"] = via_points;  // detours the person made to lead the arm out of the way
    summary["tolerance_m"] = kTolerance;
    summary["lost_spot_max_tip_speed_m_s"] = held_max_speed;
    summary["held_while_spot_lost"] = held;
    summary["spot_lost_after_laser_off_s"] = lost_at;
    summary["held_judged_s"] = held_duration;
    summary["resumed_after_spot_returned"] = resumed;
    rig.AddLaserSummary(&summary);

    const std::vector<ShadedInterval> arm = rig.Shading({"LeftArmTracking"});
    std::vector<std::pair<std::string, PlotSpec>> plots;
    PlotSpec position =
        TimePlot("Left end-effector (solid) and laser spot with the -0.1 m x offset (dashed)", "position [m]");
    position.series = {{"left_ee_x", "ee x", false, "#d62728"}, {"left_ee_y", "ee y", false, "#2ca02c"},
                       {"left_ee_z", "ee z", false, "#1f77b4"}, {"goal_x", "spot x - 0.1", true, "#d62728"},
                       {"goal_y", "spot y", true, "#2ca02c"},   {"goal_z", "spot z", true, "#1f77b4"}};
    position.intervals = arm;
    plots.emplace_back("left_arm_tracking.png", position);
    PlotSpec velocity = TimePlot("Left arm velocity references (PID)", "[m/s]");
    velocity.series = {{"left_arm_vx", "vx"}, {"left_arm_vy", "vy"}, {"left_arm_vz", "vz"}};
    velocity.intervals = arm;
    plots.emplace_back("left_arm_velocity.png", velocity);
    PlotSpec perception = TimePlot("Laser spot: where it is (dashed) and the robot's estimate (solid)", "[m]");
    perception.series = {{"spot_y", "estimate y"}, {"spot_z", "estimate z"}, {"hit_y", "true y", true},
                         {"hit_z", "true z", true}, {"laser_on", "laser on"}};
    plots.emplace_back("spot.png", perception);
    return rig.recorder().Finish(summary, plots);
  }
};

}  // namespace

std::unique_ptr<Mission> MakeLaserWaypointsMission() { return std::make_unique<LaserWaypoints>(); }

}  // namespace marionette
