// tpo-locomotion-box [T 4.3.5]: with TelePhysicalOperation only, the operator squats the robot
// and drives it under a low passage, stands it up at a table, grasps a box with both arms,
// lifts it, backs off, yaws 90 degrees, drives to a second table and places the box there,
// opening both arms at once with Mirroring Motion. Success (simulator): the box rests inside
// the target rectangle on the place table, flat, and the robot never touched the passage.
//
// The simulated operator uses the right input for the base (locomotion, locomotion_yaw) and the
// pelvis (squat), and the end-effectors' Cartesian control points for the grasp, mostly with
// Mirroring (one rope moves both hands). It closes the loop on what it sees — base pose, pelvis
// height, hands, whether a hand touches the box, whether the box has landed — so seeded
// placements and a box that slid in the grasp are handled as a person would.

#include <cmath>
#include <functional>
#include <random>

#include "marionette/missions/tpo_rig.h"
#include "marionette/mujoco/contacts.h"
#include "marionette/mujoco/free_body.h"
#include "tpo_missions.h"

namespace marionette {
namespace {

constexpr double kSquatDepth = -0.25;   // m of pelvis_z under the passage
constexpr double kStandOff = 0.85;      // m, base x behind the box centre before the grasp
constexpr double kGraspHeight = 0.10;   // m above the box centre (the forearms stay above the table)
constexpr double kLift = 0.09;          // m of pelvis rise that lifts the box
constexpr double kBoxHalfHeight = 0.125; // m (box 0.25 m high)
constexpr double kBoxHalfWidth = 0.20;  // m, box half size along y (grasp faces at box.y +- this)
constexpr double kLeftHandHalf = 0.071; // m from the left end-effector point to the ball surface
constexpr double kRightHandHalf = 0.04; // m from the right end-effector point to the gripper's outer face
constexpr double kSpreadGap = 0.08;     // m between each hand and its box face before the squeeze
constexpr double kSqueezeDepth = 0.04;  // m the operator pulls the hands past the faces
constexpr double kBackOff = 0.22;      // m the robot backs off with the box before it turns
constexpr double kPlaceBeyondCentre = 0.04; // m past the target centre (robot facing +y)
constexpr double kRaise = 0.16;         // m both hands then raise it (forearms above the place table)

class LocomotionBox final : public Mission {
 public:
  std::string name() const override { return "tpo-locomotion-box"; }
  std::string description() const override {
    return "TelePhysicalOperation locomotion and bimanual pick-and-place: squat and drive under a low passage, grasp "
           "a box with both arms, yaw 90 degrees, place it on a second table with mirrored arms; success = box at "
           "rest inside the target rectangle and no contact with the passage (simulator).";
  }

  nlohmann::json Run(const MissionOptions& options) override {
    TpoRig rig(options, options.data_dir / "worlds/tpo_locomotion_box.xml",
               {"box_x", "box_y", "box_z", "passage_contacts", "pelvis_z"});
    SimulatedRobot& robot = rig.robot();
    Simulation& sim = robot.sim();
    mjModel* m = sim.model();
    std::mt19937_64 rng(options.seed);
    // Placements from the seed, inside the ranges the world documents.
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const int passage = sim.BodyId("passage"), box_table = sim.BodyId("box_table"), place = sim.BodyId("place_area");
    m->body_pos[3 * passage + 0] = uniform(2.3, 2.6);
    m->body_pos[3 * passage + 1] = uniform(-0.05, 0.05);
    m->body_pos[3 * box_table + 0] = uniform(4.3, 4.5);
    m->body_pos[3 * box_table + 1] = uniform(-0.1, 0.1);
    m->body_pos[3 * place + 0] = uniform(3.2, 3.5);
    m->body_pos[3 * place + 1] = uniform(1.3, 1.5);
    const int box_joint = sim.JointId("box_free");
    const int box_qpos = m->jnt_qposadr[box_joint];
    const Eigen::Vector3d box0(m->body_pos[3 * box_table] - uniform(0.15, 0.17),
                               m->body_pos[3 * box_table + 1] + uniform(-0.05, 0.05), 0.926);
    for (int i = 0; i < 3; ++i) m->qpos0[box_qpos + i] = box0[i];
    mj_resetData(m, sim.data());
    sim.Forward();
    robot.SetJointPositions(robot.config().Posture("home"));
    // Collision avoidance against the world (tables, passage): the forearms beside the box stay
    // off the table edge; the box itself is free and may be touched.
    robot.SetStaticObstacleAvoidance(true);
    rig.Start();

    const int box_body = sim.BodyId("box");
    const int passage_body = passage;
    const Eigen::Vector3d place_centre = Eigen::Map<const Eigen::Vector3d>(sim.data()->xpos + 3 * place);
    long passage_contact_cycles = 0;
    std::vector<double> extra(5, 0.0);
    const mjData* d = sim.data();
    auto box_pos = [&] { return Eigen::Vector3d(d->qpos[box_qpos], d->qpos[box_qpos + 1], d->qpos[box_qpos + 2]); };
    auto track = [&]() {
      const int touching = robot.TouchingContactsWith(passage_body);
      if (touching) {
        ++passage_contact_cycles;
        rig.recorder().CountForbiddenContact();
      }
      const Eigen::Vector3d b = box_pos();
      extra = {b.x(), b.y(), b.z(), static_cast<double>(touching), rig.PointOf("squat").z()};
      return true;
    };

    rig.SetCycleHook([&] { track(); });  // every cycle: passage contacts, the box columns
    bool completed = true;
    if (rig.scripted()) {
      const double pelvis0 = rig.PointOf("squat").z();
      auto run = [&](OperatorPhase phase) {
        if (!completed) return;
        if (!phase.done) phase.done = [] { return true; };
        completed &= rig.RunPhase(phase, &extra);
      };
      auto point_goal = [](const Eigen::Vector3d& target, const Eigen::Vector3d& mask) {
        WristGoal g{WristGoal::Kind::kPoint, target};
        g.mask = mask;
        g.min_pull_m = 0.03;
        return g;
      };
      auto squat_to = [&](const std::string& name, double pelvis_offset, bool first) {
        OperatorPhase p;
        p.name = name;
        p.start_events = {OperatorEvent{0, InputSide::kRight, OperatorEventType::kSetControlPoint, "squat"}};
        if (first) p.start_events.push_back(OperatorEvent{0, InputSide::kRight, OperatorEventType::kActivate});
        p.goals[1] = point_goal(Eigen::Vector3d(0, 0, pelvis0 + pelvis_offset), Eigen::Vector3d(0, 0, 1));
        p.tolerance = 0.01;
        p.stall_tolerance = 0.02;
        run(p);
      };
      auto drive_to = [&](const std::string& name, const Eigen::Vector2d& xy, double tolerance) {
        OperatorPhase p;
        p.name = name;
        p.start_events = {OperatorEvent{0, InputSide::kRight, OperatorEventType::kSetControlPoint, "locomotion"}};
        p.goals[1] = point_goal(Eigen::Vector3d(xy.x(), xy.y(), 0), Eigen::Vector3d(1, 1, 0));
        p.tolerance = tolerance;
        p.timeout_s = 60.0;
        run(p);
      };
      // 1. Squat, drive under the passage to the box table, stand up.
      squat_to("squat", kSquatDepth, true);
      drive_to("drive under the passage", Eigen::Vector2d(box0.x() - kStandOff - 0.2, box0.y()), 0.02);
      squat_to("stand up", 0.0, false);
      // Both hands at once with Mirroring: the left rope on the left end-effector, the right one
      // follows mirrored about the robot's sagittal plane. `offset_W` moves the left hand.
      auto mirrored_hands = [&](const std::string& name, const Eigen::Vector3d& offset_W, const Eigen::Vector3d& mask,
                                double tolerance, double stall_tol, std::function<bool()> until = {}) {
        OperatorPhase p;
        p.name = name;
        p.start_events = {OperatorEvent{0, InputSide::kLeft, OperatorEventType::kSetControlPoint, "left_ee_cartesian"},
                          OperatorEvent{0, InputSide::kLeft, OperatorEventType::kMirror, "", true},
                          OperatorEvent{0, InputSide::kLeft, OperatorEventType::kActivate}};
        p.goals[0] = point_goal(rig.PointOf("left_ee_cartesian") + offset_W, mask);
        p.tolerance = tolerance;
        p.stall_tolerance = stall_tol;
        if (until) {  // the goal only guides; the phase ends when the operator sees `until`
          p.required = {false, false};
          p.hold_s = 0.2;
          p.done = until;
        }
        p.end_events = {OperatorEvent{0, InputSide::kLeft, OperatorEventType::kDeactivate},
                        OperatorEvent{0, InputSide::kLeft, OperatorEventType::kMirror, "", false}};
        run(p);
      };
      // 2. Spread the arms beside the box (in front of it), drive in, squeeze.
      const Eigen::Vector3d grasp_z(0, 0, box0.z() + kGraspHeight);
      {
        OperatorPhase p;
        p.name = "spread the arms";
        p.start_events = {OperatorEvent{0, InputSide::kLeft, OperatorEventType::kSetControlPoint, "left_ee_cartesian"},
                          OperatorEvent{0, InputSide::kRight, OperatorEventType::kSetControlPoint, "right_ee_cartesian"},
                          OperatorEvent{0, InputSide::kLeft, OperatorEventType::kActivate}};
        const Eigen::Vector3d b = box_pos();
        const double gap = kSpreadGap;
        p.goals[0] = point_goal(Eigen::Vector3d(b.x() - 0.2, b.y() + kBoxHalfWidth + kLeftHandHalf + gap, grasp_z.z()),
                                Eigen::Vector3d::Ones());
        p.goals[1] = point_goal(Eigen::Vector3d(b.x() - 0.2, b.y() - kBoxHalfWidth - kRightHandHalf - gap, grasp_z.z()),
                                Eigen::Vector3d::Ones());
        p.tolerance = 0.02;
        p.stall_tolerance = 0.04;
        // The left rope goes slack while the right one drives (the arms keep their posture).
        p.end_events = {OperatorEvent{0, InputSide::kLeft, OperatorEventType::kDeactivate}};
        run(p);
      }
      drive_to("drive to the box", Eigen::Vector2d(box0.x() - kStandOff, box_pos().y()), 0.015);
      // Squeeze, watching the hands: close both at once (mirrored) until one touches the box,
      // then the other alone until it touches too, then both press a little more (mirrored)
      // until they stop. Touching is what the operator sees (from the simulator's contacts).
      {
        const int left_hand = m->site_bodyid[sim.SiteId(robot.config().end_effectors.at("left").site)];
        const int right_hand = m->site_bodyid[sim.SiteId(robot.config().end_effectors.at("right").site)];
        auto touching = [&](int hand) { return robot.TouchingContactsWith(box_body, hand) > 0; };
        auto inward = [&] {  // the left hand's goal: well past its box face
          return Eigen::Vector3d(0, box_pos().y() + kBoxHalfWidth - kSqueezeDepth, grasp_z.z());
        };
        OperatorPhase close;
        close.name = "close in (mirrored)";
        close.start_events = {
            OperatorEvent{0, InputSide::kLeft, OperatorEventType::kSetControlPoint, "left_ee_cartesian"},
            OperatorEvent{0, InputSide::kLeft, OperatorEventType::kMirror, "", true},
            OperatorEvent{0, InputSide::kLeft, OperatorEventType::kActivate}};
        close.goals[0] = point_goal(inward(), Eigen::Vector3d(0, 1, 1));
        close.required = {false, false};
        close.hold_s = 0.05;
        close.done = [&] { return touching(left_hand) || touching(right_hand); };
        close.end_events = {OperatorEvent{0, InputSide::kLeft, OperatorEventType::kDeactivate},
                            OperatorEvent{0, InputSide::kLeft, OperatorEventType::kMirror, "", false}};
        run(close);
        if (completed && !(touching(left_hand) && touching(right_hand))) {
          // The left (ball) hand closes alone: onto the box, or pushing the box along the table
          // against the right gripper, until both touch it.
          OperatorPhase other;
          other.name = "close the left hand";
          other.start_events = {
              OperatorEvent{0, InputSide::kLeft, OperatorEventType::kSetControlPoint, "left_ee_cartesian"},
              OperatorEvent{0, InputSide::kLeft, OperatorEventType::kActivate}};
          // Slowly: the box slides into the right gripper instead of hitting it.
          other.goals[0] = point_goal(inward() - Eigen::Vector3d(0, 0.05, 0), Eigen::Vector3d(0, 1, 1));
          other.goals[0].gain = 0.5;
          other.required = {false, false};
          other.hold_s = 0.3;
          other.done = [&] { return touching(left_hand) && touching(right_hand); };
          other.end_events = {OperatorEvent{0, InputSide::kLeft, OperatorEventType::kDeactivate}};
          run(other);
        }
        const Eigen::Vector3d left = rig.PointOf("left_ee_cartesian");
        mirrored_hands("squeeze (mirrored)", Eigen::Vector3d(0, -kSqueezeDepth, grasp_z.z() - left.z()),
                       Eigen::Vector3d(0, 1, 1), 0.005, kSqueezeDepth + 0.01);
      }
      // 3. Lift with the pelvis, raise both hands at once (Mirroring: the left rope moves both
      // end-effectors up) so the forearms clear the place table, back off, yaw, drive there.
      squat_to("lift", kLift, false);
      mirrored_hands("raise the box (mirrored)", Eigen::Vector3d(0, 0, kRaise), Eigen::Vector3d::Ones(), 0.015, 0.03);
      const Eigen::Vector3d base_now = rig.PointOf("locomotion");
      drive_to("back off", Eigen::Vector2d(base_now.x() - kBackOff, base_now.y()), 0.03);
      {
        OperatorPhase p;
        p.name = "turn left";
        p.start_events = {OperatorEvent{0, InputSide::kRight, OperatorEventType::kSetControlPoint, "locomotion_yaw"}};
        p.goals[1] = WristGoal{WristGoal::Kind::kYaw};
        p.goals[1].target_yaw = M_PI / 2;
        p.goals[1].min_pull_m = 0.03;
        // Turning slowly near the end: the box and the hands sweep close to the passage posts.
        p.goals[1].gain = 0.8;
        p.tolerance = 0.02;
        p.timeout_s = 40.0;
        run(p);
      }
      // The operator watches the box, not the base: the base goes where the carried box is
      // over the target rectangle (the box keeps its offset from the base while carried).
      const Eigen::Vector2d box_from_base = (box_pos() - rig.PointOf("locomotion")).head<2>();
      // Aim a little beyond the rectangle's centre, away from the table edge the box crosses.
      const Eigen::Vector2d aim = place_centre.head<2>() + Eigen::Vector2d(0, kPlaceBeyondCentre);
      drive_to("drive to the place table", aim - box_from_base, 0.015);
      // 4. Lower the box onto the table with both hands (mirrored) until it sits there, open both
      // arms with mirroring (robot facing +y: its left is world -x), back off.
      const double box_above_table = box_pos().z() - (place_centre.z() + kBoxHalfHeight);
      auto box_landed = [&] {  // the box sits on the place table
        return CountTouchingContacts(m, d, [&](int b1, int b2) {
                 return (b1 == box_body && b2 == place) || (b2 == box_body && b1 == place);
               }) > 0;
      };
      // Held between two hands the box may pitch about the grip axis and land on one edge; once
      // released it settles flat (its centre is well inside the table edge).
      mirrored_hands("put down (mirrored)", Eigen::Vector3d(0, 0, -box_above_table - 0.02), Eigen::Vector3d::Ones(),
                     0.015, 0.0, box_landed);
      mirrored_hands("open (mirrored)", Eigen::Vector3d(-0.10, 0, 0.02), Eigen::Vector3d::Ones(), 0.015, 0.05);
      const Eigen::Vector3d base_end = rig.PointOf("locomotion");
      drive_to("back off from the table", Eigen::Vector2d(base_end.x(), base_end.y() - 0.3), 0.03);
      rig.Idle(1.0);
    } else {
      rig.RunRecording(600.0, 2.0);
      rig.Idle(1.0);
    }

    // Judged from the simulator: where the box is and whether it is at rest on the place table.
    const Eigen::Vector3d b = box_pos();
    const Eigen::Vector3d offset = b - place_centre;
    const double box_speed = FreeBodySpeed(m, d, box_joint);
    const int robot_box_contacts = robot.TouchingContactsWith(box_body);
    // Marker 0.46 x 0.28 m; the box footprint (robot facing +y) 0.40 x 0.25 m: centre within the
    // slack, box flat on the table (its centre kBoxHalfHeight above the top) and still.
    const bool inside = std::abs(offset.x()) <= 0.23 && std::abs(offset.y()) <= 0.14;
    const bool on_table = std::abs(offset.z() - kBoxHalfHeight) < 0.01;
    const bool at_rest = box_speed < 0.01 && robot_box_contacts == 0;
    MissionChecks checks;
    rig.AddOperatorCheck(completed, &checks);
    checks.Add("box_inside_target", inside,
               "offset (" + FormatMeasure(offset.x()) + ", " + FormatMeasure(offset.y()) + ") m within (0.23, 0.14) m");
    checks.Add("box_flat_on_table", on_table,
               "centre " + FormatMeasure(offset.z()) + " m above the top, expected " + FormatMeasure(kBoxHalfHeight) +
                   " +- 0.01 m");
    checks.Add("box_at_rest_released", at_rest,
               "speed " + FormatMeasure(box_speed) + " < 0.01, robot contacts " + std::to_string(robot_box_contacts));
    checks.AddAtMost("passage_never_touched", static_cast<double>(passage_contact_cycles), 0.0, "cycles");
    nlohmann::json summary = rig.recorder().Summary(*this, checks);
    summary["box_final"] = {b.x(), b.y(), b.z()};
    summary["place_area_centre"] = {place_centre.x(), place_centre.y(), place_centre.z()};
    summary["box_offset_from_target_m"] = {offset.x(), offset.y()};
    summary["box_inside_target"] = inside;
    summary["box_on_table"] = on_table;
    summary["box_at_rest"] = at_rest;
    summary["passage_contact_cycles"] = passage_contact_cycles;
    rig.AddTpoSummary(&summary);
    rig.SaveOperatorRecording();
    auto plots = rig.StandardPlots();
    PlotSpec box_plot = TimePlot("Box position and pelvis height", "[m]");
    box_plot.series = {{"box_x", "box x"}, {"box_y", "box y"}, {"box_z", "box z"}, {"pelvis_z", "pelvis height"}};
    plots.emplace_back("box.png", box_plot);
    return rig.recorder().Finish(summary, plots);
  }
};

}  // namespace

std::unique_ptr<Mission> MakeTpoLocomotionBoxMission() { return std::make_unique<LocomotionBox>(); }

}  // namespace marionette
