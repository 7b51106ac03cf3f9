// Mission "laser-pick-place" [T 7.5.3]: locomanipulation pick-and-place guided by a laser
// pointer, with the complete tree of the thesis (data/trees/laser/pick_place.xml: Gaze, user
// requests gating Gripper Grasp / Gripper Open / Tracking; Tracking = Base Yaw, Base Planar,
// Squat and Right Arm with the thesis' parameters).
//
// A person on the far side points at a block on a small table; the robot turns, drives and
// brings its gripper above the block; the person asks for a grasp (the tree moves the arm
// forward and down, closes the gripper, lifts). The person walks over to a low stand with an
// open container beside the table (laser off meanwhile: the robot holds), points into the
// container and asks to track again: the robot turns towards it, squats (the container is lower
// than the arm's range) and brings the block above it; the person asks to open.
// The person watches the dot: when something (mostly the robot's own arm on its way) has been in
// the beam for a second, they step aside and go on aiming at the same point; when the robot
// stands still short of the goal (its camera may not see the dot behind the gripper), they nudge
// the dot aside and back.
// The seed draws the table, block, stand and container placements.
// Success (from the simulator): the block was lifted off the table in the gripper, and at the
// end it rests inside the container (centre inside the inner walls, below the rim, still, not
// touching the gripper).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <string>

#include "laser_missions.h"
#include "marionette/missions/laser_rig.h"

namespace marionette {
namespace {

constexpr double kTableTop = 0.72;       // table top surface (world z)
constexpr double kStandTop = 0.45;       // stand top surface
constexpr double kBlockHalf[3] = {0.02, 0.02, 0.05};
constexpr double kInnerHalf = 0.15;      // container inner half size
constexpr double kRimHeight = 0.07;      // container rim above its base
// Where the block ends up in the gripper relative to the laser spot the arm tracks (the tree's
// RightArmTracking final_goal_distance plus the grasp geometry), base axes: the person aims
// this far beyond the container's centre so that the block lands in the middle.
constexpr double kBlockBehindSpot = 0.093;
// RightArmTracking's and SquatTracking's final_goal_distance in pick_place.xml (base axes): the
// person judges "the gripper is above where I point" by them, and the plots draw the references.
const Eigen::Vector3d kArmOffset(-0.06, -0.03, 0.15);
constexpr double kSquatOffsetZ = 0.05;
constexpr double kHandHeight = 1.45;
// The person notices that the dot is not where they aim after this long, then steps this far
// sideways in this time; they give up stepping after kMaxStepsAside steps.
constexpr double kNoticeDotOff_s = 1.0;
constexpr double kStepAside_m = 0.4;
constexpr double kStepAside_s = 1.0;
constexpr int kMaxStepsAside = 6;
// The person nudges the dot when the robot has stood still this long short of the goal: this far
// aside and back at this speed, at most kMaxNudges times per phase.
constexpr double kNudgeAfter_s = 2.5;
constexpr double kNudge_m = 0.06;
constexpr double kNudgeSpeed_m_s = 0.15;
constexpr int kMaxNudges = 8;

class LaserPickPlace final : public Mission {
 public:
  std::string name() const override { return "laser-pick-place"; }
  std::string description() const override {
    return "Laser-guided locomanipulation pick-and-place: base yaw/planar, squat and right arm tracking, grasp and "
           "release on request (full top-level tree)";
  }

  nlohmann::json Run(const MissionOptions& options) override {
    LaserRigParams params;
    params.tree = options.data_dir / "trees/laser/pick_place.xml";  // --tree overrides it
    params.pointer.hand_W = Eigen::Vector3d(3.0, -0.3, kHandHeight);
    params.pointer.sweep_speed_m_s = 0.4;
    params.perception.tracker.crop_box_R = Eigen::AlignedBox3d(Eigen::Vector3d(-3, -4, 0.2), Eigen::Vector3d(6, 4, 2.0));
    LaserRig rig(options, options.data_dir / "worlds/laser_pick_place.xml", params,
                 {"goal_x", "goal_y", "goal_z", "block_x", "block_y", "block_z", "squat_goal"});
    SimulatedRobot& robot = rig.robot();
    mjModel* m = robot.sim().model();
    mjData* d = robot.sim().data();

    // Scene from the seed: the table ahead, the block on its near half, the stand with the
    // container to the table's left (the tree keeps the spot on the robot's right, so the
    // container must come into view on turning left).
    std::mt19937_64 rng(options.seed * 0x9E3779B97F4A7C15ULL + 77);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Eigen::Vector2d table(2.0 + 0.2 * u(rng), 0.3 * u(rng));
    const Eigen::Vector2d block0 = table + Eigen::Vector2d(-0.09 + 0.03 * u(rng), 0.08 * u(rng));
    const Eigen::Vector2d stand = table + Eigen::Vector2d(0.05 + 0.1 * u(rng), 0.70 + 0.08 * u(rng));
    const Eigen::Vector2d container = stand + Eigen::Vector2d(0.03 * u(rng), 0.03 * u(rng));
    robot.sim().PlaceBody("table", table.x(), table.y(), 0.0);
    robot.sim().PlaceBody("stand", stand.x(), stand.y(), 0.0);
    robot.sim().PlaceBody("container", container.x(), container.y(), kStandTop);
    const int block_qpos = m->jnt_qposadr[robot.sim().JointId("object")];
    m->qpos0[block_qpos] = block0.x();
    m->qpos0[block_qpos + 1] = block0.y();
    m->qpos0[block_qpos + 2] = kTableTop + kBlockHalf[2] + 0.001;
    mj_resetData(m, d);
    d->qpos[m->jnt_qposadr[robot.sim().JointId("dagana_jaw")]] = 1.0;  // the gripper starts open
    robot.sim().Forward();
    // Left arm down by the side, right arm ready in front-right with the gripper horizontal (tip
    // at about 0.6, -0.55, 0.95 in the base frame: above table height, so that tracking never
    // drives it under the table top, and beside the head camera's view), head looking at the
    // table.
    robot.SetJointPositions(robot.Posture("home", {
        {"j_arm1_1", 0.2}, {"j_arm1_2", 0.25}, {"j_arm1_3", 0.0}, {"j_arm1_4", -0.3}, {"j_arm1_5", 0.0},
        {"j_arm1_6", 0.0}, {"j_arm2_1", 1.389}, {"j_arm2_2", -0.144}, {"j_arm2_3", -0.993}, {"j_arm2_4", -1.906},
        {"j_arm2_5", -0.082}, {"j_arm2_6", -0.686}, {"j_arm2_7", 0.504}, {"head_pitch", -0.35}}));
    rig.Start();

    const int block = robot.sim().BodyId("object");
    const int person = robot.sim().BodyId("person");
    auto block_pos = [&] { return Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * block)); };
    const std::string tip_site = robot.config().end_effectors.at("right").site;
    auto heading = [&] { return robot.state().base_pose.z(); };
    auto base = [&] { return Eigen::Vector2d(robot.state().base_pose.x(), robot.state().base_pose.y()); };
    // The gripper (dagana_base and the jaw below it) really touches the block (not proximity).
    const int gripper = robot.sim().BodyId("dagana_base");
    auto block_touches_gripper = [&] { return robot.TouchingContactsWith(block, gripper) > 0; };
    // The person stands at `p` (floor), holding the pointer in the right hand.
    Eigen::Vector2d person_at = Eigen::Vector2d::Zero();
    auto stand_person = [&](const Eigen::Vector2d& p) {
      person_at = p;
      m->body_pos[3 * person] = p.x();
      m->body_pos[3 * person + 1] = p.y();
      rig.pointer().SetHand(Eigen::Vector3d(p.x() - 0.22, p.y() + 0.1, kHandHeight));
    };
    // The person watches the dot. When it has not been where they aim for a second (something
    // is in the beam: mostly the robot's own arm on its way, and the robot, which then lost the
    // spot, holds still) they walk a step sideways, to the side of the beam away from the robot,
    // and go on aiming at the same point, so the dot comes back where it was meant to be.
    int steps_aside = 0;
    double dot_off_since = -1.0;
    Eigen::Vector2d step_from = Eigen::Vector2d::Zero(), step_to = Eigen::Vector2d::Zero();
    double step_start = -1.0;  // < 0: not walking
    auto watch_dot = [&] {
      const double t = rig.time();
      if (step_start >= 0.0) {
        const double f = std::min(1.0, (t - step_start) / kStepAside_s);
        stand_person(step_from + f * (step_to - step_from));
        if (f >= 1.0) step_start = -1.0;
        return;
      }
      const Eigen::Vector3d aim = rig.pointer().AimPoint(t);
      const std::optional<Eigen::Vector3d> dot = rig.LaserDot();
      const bool off = rig.pointer().laser_on() && t > rig.pointer().sweep_end_s() && (!dot || (*dot - aim).norm() > 0.05);
      if (!off) {
        dot_off_since = -1.0;
        return;
      }
      if (dot_off_since < 0.0) dot_off_since = t;
      if (t - dot_off_since < kNoticeDotOff_s || steps_aside >= kMaxStepsAside) return;
      const Eigen::Vector2d beam = (aim.head<2>() - person_at).normalized();
      Eigen::Vector2d side(beam.y(), -beam.x());
      if (side.dot(base() - person_at) > 0.0) side = -side;
      step_from = person_at;
      step_to = person_at + kStepAside_m * side;
      step_start = t;
      dot_off_since = -1.0;
      ++steps_aside;
    };

    std::vector<double> extra(7, std::nan(""));
    double max_block_lift = 0.0;
    // The right arm's reference for a spot: the spot plus RightArmTracking's offset (base axes).
    auto arm_reference = [&](const Eigen::Vector3d& spot_W) {
      const Eigen::Vector2d o = Eigen::Rotation2Dd(heading()) * kArmOffset.head<2>();
      return Eigen::Vector3d(spot_W.x() + o.x(), spot_W.y() + o.y(), spot_W.z() + kArmOffset.z());
    };
    rig.SetCycleHook([&] {
      const SpotEstimate& s = rig.spot();
      if (s.valid) {
        const Eigen::Vector3d r = arm_reference(s.p_R);
        for (int k = 0; k < 3; ++k) extra[k] = r[k];
        extra[6] = s.p_R.z() + kSquatOffsetZ;
      } else {
        extra[0] = extra[1] = extra[2] = extra[6] = std::nan("");
      }
      const Eigen::Vector3d b = block_pos();
      for (int k = 0; k < 3; ++k) extra[3 + k] = b[k];
      if (block_touches_gripper()) max_block_lift = std::max(max_block_lift, b.z() - (kTableTop + kBlockHalf[2]));
    });
    // The operator watches the gripper: it has stopped once it moved less than 3 mm in 0.7 s.
    Eigen::Vector3d last_tip = rig.SitePosition(tip_site);
    Eigen::Vector2d last_base = base();
    double still_since = rig.time();
    auto robot_still = [&] {
      const Eigen::Vector3d p = rig.SitePosition(tip_site);
      if ((p - last_tip).norm() > 0.003 || (base() - last_base).norm() > 0.003) {
        last_tip = p;
        last_base = base();
        still_since = rig.time();
      }
      return rig.time() - still_since > 0.7;
    };
    // The person also watches the robot: when it has stood still for a while short of what they
    // asked (the camera may not see the dot: the gripper or the block hides it), they nudge the
    // dot a few centimetres aside and back, as one does to wake a pointer-following robot; the
    // side alternates, and they give up nudging after kMaxNudges in one phase.
    int nudges = 0;
    auto wait_still = [&](double timeout, const std::function<bool()>& also) {
      still_since = rig.time();
      int nudges_here = 0;
      return rig.RunUntil(timeout, [&] {
        watch_dot();
        const bool still = robot_still();
        if (still && also()) return true;
        const double t = rig.time();
        if (still && t - still_since > kNudgeAfter_s && t > rig.pointer().sweep_end_s() && rig.pointer().laser_on() &&
            step_start < 0.0 && nudges_here < kMaxNudges) {
          const Eigen::Vector3d aim = rig.pointer().AimPoint(t);
          Eigen::Vector2d across = aim.head<2>() - base();
          across = Eigen::Vector2d(-across.y(), across.x()).normalized() * ((nudges_here % 2) ? -kNudge_m : kNudge_m);
          rig.pointer().FollowPath(t, {aim + Eigen::Vector3d(across.x(), across.y(), 0.0), aim}, kNudgeSpeed_m_s);
          still_since = rig.pointer().sweep_end_s();  // judge the robot again once the dot is back
          ++nudges_here;
          ++nudges;
        }
        return false;
      }, &extra);
    };
    // The gripper is above the point the person pointed at (the tracking offset).
    auto gripper_above = [&](const Eigen::Vector3d& spot_W, double tolerance) {
      return (rig.SitePosition(tip_site) - arm_reference(spot_W)).norm() < tolerance;
    };

    nlohmann::json phases = nlohmann::json::array();
    auto phase = [&](const std::string& what, bool ok) {
      phases.push_back({{"phase", what}, {"time_s", rig.time()}, {"ok", ok}});
      return ok;
    };
    bool ok = true;

    // 1. The person, standing front-right of the table, points at the block's face towards the
    // robot and asks the robot to come.
    const Eigen::Vector3d block_face(block0.x() - kBlockHalf[0], block0.y(), kTableTop + kBlockHalf[2]);
    const Eigen::Vector2d pick_stand = block0 + Eigen::Vector2d(-0.6, -1.0);
    stand_person(pick_stand);
    // The laser comes on at the table's near edge; the person asks to track and sweeps the spot
    // onto the block.
    rig.pointer().SetLaserOn(true);
    rig.pointer().SetAim(Eigen::Vector3d(table.x() - 0.12, block0.y() - 0.12, kTableTop));
    rig.RunUntil(1.0, {}, &extra);
    rig.SetUserRequest("track");
    rig.RunUntil(1.5, {}, &extra);
    rig.SaveCameraImage(options.out_dir / "head_camera_start.png");
    rig.pointer().AimAt(rig.time(), block_face);
    rig.MarkSpotMoved();
    ok = phase("approach the block", wait_still(90.0, [&] { return gripper_above(block_face, 0.02); })) && ok;
    rig.SaveCameraImage(options.out_dir / "head_camera_block.png");

    // 2. Grasp: the tree runs Gripper Grasp and resets the request when it succeeded.
    if (ok) {
      rig.SetUserRequest("grasp");
      ok = phase("grasp", rig.RunUntil(30.0, [&] { return rig.UserRequest() == "none"; }, &extra)) && ok;
      rig.RunUntil(0.5, {}, &extra);
      ok = phase("block lifted in the gripper", block_touches_gripper() && block_pos().z() > kTableTop + kBlockHalf[2] + 0.03) && ok;
    }

    // 3. The person switches the laser off, asks to track again (nothing to track yet: the robot
    // must hold) and walks round the table to the far side of the container, to its left as seen
    // from the robot: the right arm will come in from the other side, out of the beam.
    double held_max_speed = std::numeric_limits<double>::quiet_NaN();  // NaN: not reached
    if (ok) {
      held_max_speed = 0.0;
      rig.pointer().SetLaserOn(false);
      rig.RunUntil(1.0, {}, &extra);
      rig.SetUserRequest("track");
      const Eigen::Vector2d to_container = (container - base()).normalized();
      const Eigen::Vector2d left(-to_container.y(), to_container.x());
      const std::vector<Eigen::Vector2d> walk = {person_at, table + Eigen::Vector2d(0.6, -0.6),
                                                 container + 0.7 * to_container + 0.45 * left};
      Eigen::Vector3d before = rig.SitePosition(tip_site);
      const double walk_start = rig.time();
      rig.RunUntil(3.5, [&] {
        const double f = std::min(1.0, (rig.time() - walk_start) / 3.0) * 2.0;
        const int leg = std::min(1, static_cast<int>(f));
        stand_person(walk[leg] + (f - leg) * (walk[leg + 1] - walk[leg]));
        const Eigen::Vector3d p = rig.SitePosition(tip_site);
        held_max_speed = std::max(held_max_speed, (p - before).norm() / robot.dt());
        before = p;
        return false;
      }, &extra);
      phase("held while the laser was off", held_max_speed < 0.01);
    }

    // 4. Into the container: the person points at its floor, the robot turns, squats and brings
    // the block above it; the person then corrects the aim so that the block comes over the
    // middle (the block hangs behind the gripper tip), and asks to open.
    const Eigen::Vector3d container_floor(container.x(), container.y(), kStandTop + 0.01);
    if (ok) {
      rig.pointer().SetAim(container_floor);
      rig.pointer().SetLaserOn(true);
      ok = phase("carry to the container", wait_still(90.0, [&] { return gripper_above(container_floor, 0.03); })) && ok;
    }
    if (ok) {
      const Eigen::Vector2d beyond = container + Eigen::Rotation2Dd(heading()) * Eigen::Vector2d(kBlockBehindSpot, 0.0);
      const Eigen::Vector3d aim(beyond.x(), beyond.y(), container_floor.z());
      rig.pointer().AimAt(rig.time(), aim);
      rig.MarkSpotMoved();
      ok = phase("over the container", wait_still(30.0, [&] { return rig.time() > rig.pointer().sweep_end_s() && gripper_above(aim, 0.02); })) && ok;
      rig.SaveCameraImage(options.out_dir / "head_camera_container.png");
      rig.SetUserRequest("open");
      ok = phase("release", rig.RunUntil(10.0, [&] { return rig.UserRequest() == "none"; }, &extra)) && ok;
      rig.RunUntil(2.0, {}, &extra);
    }
    rig.SetUserRequest("stop");
    rig.RunUntil(0.5, {}, &extra);
    rig.SaveCameraImage(options.out_dir / "head_camera_end.png");

    // Where the block is, from the simulator, in the container's frame.
    const Eigen::Vector3d b = block_pos();
    const int container_body = robot.sim().BodyId("container");
    const Eigen::Vector3d c = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * container_body);
    const Eigen::Vector3d in_container = b - c;
    double block_speed = 0.0;
    {
      mjtNum v[6];
      mj_objectVelocity(m, d, mjOBJ_BODY, block, v, 0);
      block_speed = Eigen::Vector3d(v[3], v[4], v[5]).norm();
    }
    const bool inside = std::abs(in_container.x()) < kInnerHalf - 0.01 && std::abs(in_container.y()) < kInnerHalf - 0.01 &&
                        in_container.z() > 0.0 && in_container.z() < kRimHeight + kBlockHalf[2];
    const bool resting = block_speed < 0.02 && !block_touches_gripper();
    MissionChecks checks;
    std::string unfinished;
    for (const auto& p : phases)
      if (!p["ok"].get<bool>()) unfinished += (unfinished.empty() ? "" : ", ") + p["phase"].get<std::string>();
    checks.Add("operator_finished", ok, ok ? "every phase completed" : "phase not completed: " + unfinished);
    checks.AddAtLeast("block_lifted", max_block_lift, 0.03, "m");
    checks.AddAtMost("held_while_laser_off", held_max_speed, 0.01, "m/s of the tip");
    checks.Add("block_in_container", inside,
               "block at (" + FormatMeasure(in_container.x()) + ", " + FormatMeasure(in_container.y()) + ", " +
                   FormatMeasure(in_container.z()) + ") m in the container frame");
    checks.Add("block_resting", resting,
               "speed " + FormatMeasure(block_speed) + " m/s < 0.02, gripper contact " +
                   (block_touches_gripper() ? "yes" : "no"));
    nlohmann::json summary = rig.recorder().Summary(*this, checks);
    summary["table"] = {table.x(), table.y()};
    summary["block_start"] = {block0.x(), block0.y()};
    summary["container"] = {container.x(), container.y()};
    summary["phases"] = phases;
    summary["person_steps_aside"] = steps_aside;
    summary["person_nudges"] = nudges;
    summary["max_block_lift_m"] = max_block_lift;
    summary["block_final"] = {b.x(), b.y(), b.z()};
    summary["block_in_container_frame"] = {in_container.x(), in_container.y(), in_container.z()};
    summary["block_inside_container"] = inside;
    summary["block_resting"] = resting;
    summary["block_final_speed_m_s"] = block_speed;
    summary["lost_spot_max_tip_speed_m_s"] = std::isfinite(held_max_speed) ? held_max_speed : -1.0;
    rig.AddLaserSummary(&summary);

    std::vector<std::pair<std::string, PlotSpec>> plots;
    PlotSpec arm =
        TimePlot("Right end-effector (solid) and its reference, spot + offset (dashed); right-arm actions shaded",
                 "[m]");
    arm.series = {{"right_ee_x", "ee x", false, "#d62728"}, {"right_ee_y", "ee y", false, "#2ca02c"},
                  {"right_ee_z", "ee z", false, "#1f77b4"}, {"goal_x", "ref x", true, "#d62728"},
                  {"goal_y", "ref y", true, "#2ca02c"},     {"goal_z", "ref z", true, "#1f77b4"}};
    arm.intervals = rig.Shading({"RightArmTracking", "ArmForward", "CloseGripper", "ArmBackward", "OpenGripper"});
    plots.emplace_back("right_arm.png", arm);
    PlotSpec planar = TimePlot("Pelvis position (solid); Base Planar Tracking shaded", "[m]");
    planar.series = {{"pelvis_x", "pelvis x", false, "#d62728"}, {"pelvis_y", "pelvis y", false, "#2ca02c"}};
    planar.intervals = rig.Shading({"BasePlanarTracking"});
    plots.emplace_back("base_planar.png", planar);
    PlotSpec yaw = TimePlot("Base yaw rate reference; Base Yaw Tracking shaded", "[rad/s]");
    yaw.series = {{"base_wz", "wz"}};
    yaw.intervals = rig.Shading({"BaseYawTracking"});
    plots.emplace_back("base_yaw.png", yaw);
    PlotSpec squat =
        TimePlot("Pelvis height (solid) and squat reference, spot + 0.05 m (dashed); Squat Tracking shaded", "[m]");
    squat.series = {{"pelvis_z_w", "pelvis z"}, {"squat_goal", "reference", true}};
    squat.intervals = rig.Shading({"SquatTracking"});
    plots.emplace_back("squat.png", squat);
    PlotSpec object = TimePlot("Block position (simulator)", "[m]");
    object.series = {{"block_x", "x"}, {"block_y", "y"}, {"block_z", "z"}};
    plots.emplace_back("block.png", object);
    return rig.recorder().Finish(summary, plots);
  }
};

}  // namespace

std::unique_ptr<Mission> MakeLaserPickPlaceMission() { return std::make_unique<LaserPickPlace>(); }

}  // namespace marionette
