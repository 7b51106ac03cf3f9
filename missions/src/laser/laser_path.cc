// Mission "laser-path" [T 7.5.2]: a person traces a path on the floor with a laser pointer,
// around the obstacles in the middle of the room, to a target marker; the robot follows the
// spot with Base Yaw and Base Planar tracking, keeping it 1 m ahead (tree
// data/trees/laser/path.xml). At the end the person points 1 m beyond the target, ahead of the
// robot, so that it stops on the marker.
// The seed draws the obstacles, which side of each the path passes, and the target.
// Success (from the simulator): the robot never touched an obstacle, and its pelvis stopped
// within 10 cm of the target.
#include <algorithm>
#include <cmath>
#include <string>
#include <random>

#include "laser_missions.h"
#include "marionette/missions/laser_rig.h"

namespace marionette {
namespace {

constexpr double kTolerance = 0.10;     // m, pelvis to target
constexpr double kLead = 1.0;           // the tree's final_goal_distance: spot 1 m ahead
constexpr double kPassDistance = 1.8;   // m from an obstacle's centre to the path: the robot, 1 m
                                        // behind the spot, cuts the corner towards obstacle 0 by ~0.9 m
constexpr double kSpotSpeed = 0.35;     // m/s, how fast the person moves the spot
constexpr double kMaxLead = 1.45;       // the person waits while the spot is this far ahead
constexpr double kMaxBearing = 0.45;    // ... or this far off the robot's heading (rad)
// The person walks along behind and beside the robot (so that the beam never crosses it), on
// the side away from the first obstacle (which would otherwise stand in the beam).
const Eigen::Vector2d kPersonFromBase(-1.0, 1.5);  // y is flipped to the path's side
constexpr double kHandHeight = 1.45;

class LaserPath final : public Mission {
 public:
  std::string name() const override { return "laser-path"; }
  std::string description() const override {
    return "Laser-guided locomotion: base yaw + planar tracking of a laser path around obstacles (1 m offset), spot detector in the loop (summary: perception)";
  }

  nlohmann::json Run(const MissionOptions& options) override {
    LaserRigParams params;
    params.tree = options.data_dir / "trees/laser/path.xml";
    params.pointer.hand_W = Eigen::Vector3d(-1.0, 1.5, kHandHeight);  // moves with the robot (walk below)
    // The floor is far from the camera: a spot is accepted within the room only.
    params.perception.tracker.crop_box_R = Eigen::AlignedBox3d(Eigen::Vector3d(-3, -4, -0.05), Eigen::Vector3d(9, 4, 2.5));
    LaserRig rig(options, options.data_dir / "worlds/laser_path.xml", params, {"ref_x", "ref_y", "theta", "theta_ref"});
    SimulatedRobot& robot = rig.robot();
    mjModel* m = robot.sim().model();

    // Scene from the seed: obstacle 0 ahead, the path passes it on one side; obstacle 1 further
    // on, passed on the other side; the target beyond.
    std::mt19937_64 rng(options.seed * 6364136223846793005ULL + 1442695040888963407ULL);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double side = (rng() & 1) ? 1.0 : -1.0;
    const Eigen::Vector2d obstacle0(2.4 + 0.2 * u(rng), 0.3 * u(rng));
    const Eigen::Vector2d via0 = obstacle0 + Eigen::Vector2d(0.0, side * kPassDistance);
    const Eigen::Vector2d target(5.6 + 0.3 * u(rng), -side * (0.3 + 0.4 * (0.5 + 0.5 * u(rng))));
    // Obstacle 1 sits beside the leg via0 -> target, on the side away from obstacle 0.
    const Eigen::Vector2d leg = target - via0;
    const Eigen::Vector2d left_of_leg = Eigen::Vector2d(-leg.y(), leg.x()).normalized();
    const Eigen::Vector2d obstacle1 = via0 + 0.5 * leg + side * kPassDistance * left_of_leg;
    robot.sim().PlaceBody("obstacle_0", obstacle0.x(), obstacle0.y(), 0.4);
    robot.sim().PlaceBody("obstacle_1", obstacle1.x(), obstacle1.y(), 0.4);
    robot.sim().PlaceBody("target", target.x(), target.y(), 0.001);

    // Arms down by the sides (out of the head camera's view of the floor), head looking at the
    // floor ahead.
    robot.SetJointPositions(robot.Posture("home", {
        {"j_arm1_1", 0.2}, {"j_arm1_2", 0.25}, {"j_arm1_3", 0.0}, {"j_arm1_4", -0.3}, {"j_arm1_5", 0.0},
        {"j_arm1_6", 0.0}, {"j_arm2_1", 0.2}, {"j_arm2_2", -0.25}, {"j_arm2_3", 0.0}, {"j_arm2_4", -0.3},
        {"j_arm2_5", 0.0}, {"j_arm2_6", 0.0}, {"head_pitch", -0.8}}));
    rig.Start();

    const std::vector<Eigen::Vector2d> path = {Eigen::Vector2d(kLead, 0.0), via0, target};
    auto base = [&] { return Eigen::Vector2d(robot.state().base_pose.x(), robot.state().base_pose.y()); };
    auto heading = [&] { return robot.state().base_pose.z(); };
    Eigen::Vector2d spot = path.front();
    auto floor_point = [](const Eigen::Vector2d& p) { return Eigen::Vector3d(p.x(), p.y(), 0.0); };
    std::vector<double> extra(4, std::nan(""));
    auto update_extra = [&] {
      const SpotEstimate& s = rig.spot();
      extra[0] = s.valid ? s.p_R.x() : std::nan("");
      extra[1] = s.valid ? s.p_R.y() : std::nan("");
      const Eigen::Vector2d b = base();
      extra[2] = std::atan2(b.y(), b.x());
      extra[3] = s.valid ? std::atan2(s.p_R.y(), s.p_R.x()) : std::nan("");
    };
    const int obstacle_bodies[2] = {robot.sim().BodyId("obstacle_0"), robot.sim().BodyId("obstacle_1")};
    long contact_cycles = 0;
    const int person = robot.sim().BodyId("person");
    auto walk = [&] {  // the person keeps their place relative to the robot
      const Eigen::Vector2d p = base() + Eigen::Rotation2Dd(heading()) * Eigen::Vector2d(kPersonFromBase.x(), side * kPersonFromBase.y());
      rig.pointer().SetHand(Eigen::Vector3d(p.x(), p.y(), kHandHeight));
      m->body_pos[3 * person] = p.x() - 0.1 * std::cos(heading());
      m->body_pos[3 * person + 1] = p.y() + 0.12;
    };
    rig.SetCycleHook([&] {
      walk();
      update_extra();
      if (robot.TouchingContactsWith(obstacle_bodies[0]) + robot.TouchingContactsWith(obstacle_bodies[1]) > 0) {
        ++contact_cycles;
        rig.recorder().CountForbiddenContact();
      }
    });

    rig.pointer().SetAim(floor_point(spot));
    rig.RunUntil(1.0, {}, &extra);
    rig.SaveCameraImage(options.out_dir / "head_camera_start.png");
    // The person drags the spot along the path, waiting for the robot when it lags behind.
    std::size_t leg_index = 1;
    bool path_done = false;
    const double path_deadline = rig.time() + 150.0;
    rig.MarkSpotMoved();
    while (!path_done && rig.time() < path_deadline) {
      const Eigen::Vector2d to_spot = spot - base();
      const double bearing = std::remainder(std::atan2(to_spot.y(), to_spot.x()) - heading(), 2 * M_PI);
      if (to_spot.norm() < kMaxLead && std::abs(bearing) < kMaxBearing) {
        double step = kSpotSpeed * robot.dt();
        while (step > 0 && leg_index < path.size()) {
          const Eigen::Vector2d d = path[leg_index] - spot;
          if (d.norm() <= step) {
            step -= d.norm();
            spot = path[leg_index++];
          } else {
            spot += d.normalized() * step;
            step = 0;
          }
        }
        path_done = leg_index >= path.size();
      }
      rig.pointer().SetAim(floor_point(spot));
      if (!rig.Cycle(extra)) break;
    }
    rig.SaveCameraImage(options.out_dir / "head_camera_path.png");
    // Final approach: the spot 1 m beyond the target, straight ahead of the robot, until the
    // robot has stopped (moved less than 3 mm in 1.5 s).
    bool stopped = false;
    double still_since = rig.time();
    Eigen::Vector2d last = base();
    const double deadline = rig.time() + 40.0;
    while (rig.time() < deadline) {
      spot = target + Eigen::Rotation2Dd(heading()) * Eigen::Vector2d(kLead, 0.0);
      rig.pointer().SetAim(floor_point(spot));
      if (!rig.Cycle(extra)) break;
      if ((base() - last).norm() > 0.003) {
        last = base();
        still_since = rig.time();
      }
      if (rig.time() - still_since > 1.5 && (base() - target).norm() < 0.5) {
        stopped = true;
        break;
      }
    }
    rig.SaveCameraImage(options.out_dir / "head_camera_end.png");

    const int pelvis = robot.sim().SiteId("pelvis_site");
    const Eigen::Vector2d pelvis_xy(robot.sim().data()->site_xpos[3 * pelvis], robot.sim().data()->site_xpos[3 * pelvis + 1]);
    const double error = (pelvis_xy - target).norm();
    MissionChecks checks;
    checks.Add("path_completed", path_done, path_done ? "the spot reached the path's end" : "deadline passed on the way");
    checks.Add("robot_stopped", stopped,
               stopped ? "still (< 3 mm in 1.5 s) near the target" : "still moving at the final deadline");
    checks.AddAtMost("pelvis_at_target", error, kTolerance, "m");
    checks.AddAtMost("no_obstacle_touched", static_cast<double>(contact_cycles), 0.0, "cycles");
    nlohmann::json summary = rig.recorder().Summary(*this, checks);
    summary["target"] = {target.x(), target.y()};
    summary["obstacles"] = {{obstacle0.x(), obstacle0.y()}, {obstacle1.x(), obstacle1.y()}};
    summary["path"] = nlohmann::json::array();
    for (const Eigen::Vector2d& p : path) summary["path"].push_back({p.x(), p.y()});
    summary["path_completed"] = path_done;
    summary["stopped_at_end"] = stopped;
    summary["final_pelvis"] = {pelvis_xy.x(), pelvis_xy.y()};
    summary["final_error_m"] = error;
    summary["tolerance_m"] = kTolerance;
    summary["obstacle_contact_cycles"] = contact_cycles;
    rig.AddLaserSummary(&summary);

    const std::vector<ShadedInterval> planar = rig.Shading({"BasePlanarTracking"});
    const std::vector<ShadedInterval> yaw = rig.Shading({"BaseYawTracking"});
    std::vector<std::pair<std::string, PlotSpec>> plots;
    PlotSpec position =
        TimePlot("Pelvis (solid) and laser spot (dashed), world frame; Base Planar Tracking shaded", "[m]");
    position.series = {{"pelvis_x", "pelvis x", false, "#d62728"}, {"pelvis_y", "pelvis y", false, "#2ca02c"},
                       {"ref_x", "spot x", true, "#d62728"},      {"ref_y", "spot y", true, "#2ca02c"}};
    position.intervals = planar;
    plots.emplace_back("base_planar.png", position);
    PlotSpec azimuth =
        TimePlot("Azimuth of the pelvis (theta) and of the spot (theta_ref); Base Yaw Tracking shaded", "[rad]");
    azimuth.series = {{"theta", "theta"}, {"theta_ref", "theta_ref", true}};
    azimuth.intervals = yaw;
    plots.emplace_back("base_yaw.png", azimuth);
    PlotSpec velocity = TimePlot("Base velocity references", "[m/s], [rad/s]");
    velocity.series = {{"base_vx", "vx"}, {"base_vy", "vy"}, {"base_wz", "wz"}};
    plots.emplace_back("base_velocity.png", velocity);
    return rig.recorder().Finish(summary, plots);
  }
};

}  // namespace

std::unique_ptr<Mission> MakeLaserPathMission() { return std::make_unique<LaserPath>(); }

}  // namespace marionette
