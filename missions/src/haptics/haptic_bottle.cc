// haptic-bottle [T 5.3]: the haptic-enabled TPO study's mission. The robot stands at a table:
// the operator picks the bottle with the right gripper, drives the robot round a low crate to a
// drawer unit and puts the bottle into the box on it, drives on to a second drawer unit and
// presses the emergency button with the left end-effector. The right rope always pulls the right
// end-effector; the left rope switches between the left end-effector and the base. The four extra
// inputs (right force, left force, gripper, left control point) go through the condition's
// channel (OperatorCommands): A a second person on voice commands, B the ring buttons, C the
// buttons with haptic feedback — the boards are the firmware's own logic behind UDP on the
// loopback, driven by the controller's --haptics link, and the operator presses their buttons
// and feels their motors and belts.
//
// Judged from the simulator: failures are each robot contact with the crate, the table, a drawer
// unit or the box, and the bottle falling (touching the floor or tipping over); the stopwatch
// runs from the first activation to the button press (cap travel >= 7 mm). Success: every phase
// done, the bottle upright and at rest inside the box, the button pressed, no failure.

#include <cmath>
#include <memory>
#include <random>

#include "haptics/haptics_missions.h"
#include "marionette/haptics/board_server.h"
#include "marionette/missions/operator_commands.h"
#include "marionette/missions/tpo_rig.h"
#include "marionette/mujoco/contacts.h"
#include "marionette/mujoco/free_body.h"

namespace marionette {
namespace {

constexpr double kPressedTravel = 0.007;   // m of cap travel that counts as pressed
constexpr double kBottleRadius = 0.022;    // m
constexpr double kBottleHalfHeight = 0.11; // m
constexpr double kGraspAbove = 0.06;       // m, the grasp above the bottle's centre (the gripper clears the box's rim)
// The bottle's centre sits this far ahead of the right end-effector point (site right_ee, at
// the jaws' root) when it is well inside the open jaws.
constexpr double kBottleAhead = 0.035;
// ... and this far to its left (+y with the jaws opening sideways): the fixed jaw's face is
// 2.5 cm to the point's right, and the operator brings it 3 mm from the bottle (a tall bottle
// pushed by the closing jaw across a wider gap tips over).
constexpr double kBottleLeft = -0.025 + 0.003 + kBottleRadius;
constexpr double kPreGraspBack = 0.10;     // m behind the bottle before moving in
constexpr double kLift = 0.10;             // m
constexpr double kBackOffX = -0.35;        // base x behind the crate's near face
constexpr double kBoxInnerHalf = 0.12;     // m
constexpr double kBoxFloorTop = 0.005;     // m above the drawer top
constexpr double kBallRadius = 0.071;      // m, the left hand
constexpr double kButtonLeft = 0.25;       // m, base y to the button's right
constexpr double kButtonReach = 0.56;      // m, base x behind the button (the wheels 5 cm off the drawer unit)
constexpr double kCollisionGap_s = 0.5;    // contact-free this long: the next touch is a new failure

// The right arm ready to grasp: the gripper horizontal, jaws opening sideways (the right
// end-effector point at (0.75, -0.30, 0.95) in the base frame), joints j_arm2_1..7.
constexpr std::array<double, 7> kReadyRightArm = {0.720, -0.493, -0.543, -2.417, 0.341, 0.534, 0.520};

class HapticBottle final : public Mission {
 public:
  std::string name() const override { return "haptic-bottle"; }
  std::string description() const override {
    return "Haptic-enabled TPO study mission: pick the bottle with the right gripper, drive round the crate, put it in "
           "the box, press the emergency button with the left end-effector; --condition A (voice, second person), B "
           "(ring buttons), C (buttons + haptic feedback); success = bottle in the box, button pressed, no failure.";
  }
  std::vector<MissionFlag> flags() const override {
    return {{"--condition", true, "A|B|C  A voice commands to a second person, B ring buttons, C buttons + haptics (default C)"}};
  }

  nlohmann::json Run(const MissionOptions& options) override {
    const HapticCondition condition =
        ParseHapticCondition(options.flags.count("--condition") ? options.flags.at("--condition") : "C");
    const bool simulated = options.operator_input.empty();
    if (simulated && !options.haptics.empty())
      throw std::invalid_argument("haptic-bottle: --haptics is for a recorded or live operator (--operator); the simulated "
                                  "operator wears the mission's own simulated boards (--condition B or C)");
    if (!simulated && condition == HapticCondition::kA && !options.haptics.empty())
      throw std::invalid_argument("haptic-bottle: --condition A has no wearable; leave out --haptics (or use B or C)");
    TpoRig rig(options, options.data_dir / "worlds/haptic_bottle.xml",
               {"bottle_x", "bottle_y", "bottle_z", "gripper_opening", "button_travel", "failures", "felt_right_finger",
                "felt_left_finger", "buttons_pressed"});
    SimulatedRobot& robot = rig.robot();
    Simulation& sim = robot.sim();
    mjModel* m = sim.model();
    std::mt19937_64 rng(options.seed);
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    // Placements from the seed, inside the ranges the world documents.
    const int table = sim.BodyId("bottle_table"), obstacle = sim.BodyId("obstacle"), box_drawer = sim.BodyId("box_drawer"),
              button_drawer = sim.BodyId("button_drawer");
    auto place = [&](int body, double x_lo, double x_hi, double y_lo, double y_hi) {
      m->body_pos[3 * body + 0] = uniform(x_lo, x_hi);
      m->body_pos[3 * body + 1] = uniform(y_lo, y_hi);
    };
    place(table, 1.04, 1.08, -0.27, -0.23);
    place(obstacle, 0.50, 0.60, 0.90, 1.00);
    place(box_drawer, 0.93, 0.97, 1.55, 1.65);
    place(button_drawer, 0.82, 0.88, 2.80, 2.90);
    const int bottle_joint = sim.JointId("bottle_free");
    const int bottle_qpos = m->jnt_qposadr[bottle_joint];
    m->qpos0[bottle_qpos + 0] = uniform(0.90, 0.94);
    m->qpos0[bottle_qpos + 1] = uniform(-0.33, -0.27);
    m->qpos0[bottle_qpos + 2] = m->body_pos[3 * table + 2] + kBottleHalfHeight;
    mj_resetData(m, sim.data());
    // Jaws open (qpos, not qpos0: a hinge's qpos0 is its zero angle).
    sim.data()->qpos[m->jnt_qposadr[sim.JointId(robot.config().gripper_joint)]] = robot.config().gripper_open;
    sim.Forward();
    Eigen::VectorXd q0 = robot.config().Posture("home");
    for (int k = 0; k < 7; ++k) q0[robot.config().JointIndex("j_arm2_" + std::to_string(k + 1))] = kReadyRightArm[k];
    robot.SetJointPositions(q0);
    robot.SetStaticObstacleAvoidance(true, {"button"});  // the hand presses the button's cap
    rig.SetInitialControlPoint(InputSide::kLeft, "left_ee");  // postural: the ball hand's orientation is free
    rig.SetInitialControlPoint(InputSide::kRight, "right_gripper_cartesian");
    // B, C: the operator's two boards (the firmware's logic) on a loopback port.
    std::unique_ptr<BoardServer> boards;
    if (simulated && condition != HapticCondition::kA) {
      boards = std::make_unique<BoardServer>("127.0.0.1", 0, std::array<bool, 2>{true, true});
      rig.SetSimulatedHaptics("udp:127.0.0.1:" + std::to_string(boards->port()), condition == HapticCondition::kC);
    }
    if (!simulated) rig.SetHapticsFeedback(condition == HapticCondition::kC);  // real boards: B = buttons only
    rig.SetGripperOpening(1.0);  // held open until the operator's first gripper command
    rig.Start();

    const mjData* d = sim.data();
    const TpoController& tpo = rig.tpo();
    const int bottle_body = sim.BodyId("bottle"), box_body = sim.BodyId("box"), button_body = sim.BodyId("button");
    const int press_qpos = m->jnt_qposadr[sim.JointId("button_press")];
    const int cap_geom = sim.GeomId("button_cap_geom");
    const Eigen::Vector3d cap_top = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * cap_geom) +
                                    Eigen::Vector3d(0, 0, m->geom_size[3 * cap_geom + 1]);
    const Eigen::Vector3d box_centre = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * box_body);
    auto bottle_pos = [&] { return Eigen::Vector3d(d->qpos[bottle_qpos], d->qpos[bottle_qpos + 1], d->qpos[bottle_qpos + 2]); };
    auto bottle_upright = [&] { return d->xmat[9 * bottle_body + 8]; };  // cos of its tilt

    // What the simulator measures every cycle: failures, the stopwatch, the columns. A
    // collision is the robot touching any of `forbidden`, or the carried bottle touching the
    // crate or a drawer unit.
    const std::array<int, 6> forbidden = {obstacle, table, box_drawer, box_body, button_drawer, button_body};
    const std::array<int, 3> bottle_forbidden = {obstacle, box_drawer, button_drawer};
    std::array<double, 9> last_touch;
    last_touch.fill(-1e9);
    auto bottle_touches = [&](int body) {
      return CountTouchingContacts(m, d, [&](int b1, int b2) {
               return (b1 == bottle_body && b2 == body) || (b2 == bottle_body && b1 == body);
             }) > 0;
    };
    int collisions = 0, drops = 0;
    bool bottle_down = false;
    double first_active_s = -1.0, pressed_s = -1.0, max_travel = 0.0;
    nlohmann::json failure_log = nlohmann::json::array();
    std::vector<double> extra(9, 0.0);
    std::unique_ptr<OperatorCommands> ops;
    if (simulated) {
      std::mt19937_64 person(options.seed * 104729 + 7);
      ops = std::make_unique<OperatorCommands>(condition, CommandTiming::Draw(&person));
    }
    auto felt = [&](int arm, int belt) {
      if (!boards) return 0.0;
      return static_cast<double>(belt == 0 ? boards->board(arm).squeeze_forearm() : boards->board(arm).squeeze_finger());
    };
    auto perceive = [&] {
      CommandPerception p;
      for (int side = 0; side < 2; ++side) p.force_active[side] = tpo.inputs()[side].active;
      const int left_cp = tpo.inputs()[0].control_point;
      p.left_on_base = left_cp >= 0 && tpo.params().control_points[left_cp].name == "locomotion";
      p.gripper_opening = robot.state().gripper_opening;
      p.object_resting = bottle_touches(box_body) &&  // on the box's floor, not leaning on a wall
                         bottle_pos().z() - kBottleHalfHeight < box_centre.z() + kBoxFloorTop + 0.01;
      p.object_fallen = bottle_down;
      p.target_pressed = -d->qpos[press_qpos] >= kPressedTravel;
      if (boards)
        for (int arm = 0; arm < 2; ++arm) {
          p.vibrating[arm] = {boards->outputs(arm).forearm_motor, boards->outputs(arm).finger_motor};
          p.squeeze[arm] = {felt(arm, 0), felt(arm, 1)};
        }
      return p;
    };
    rig.SetCycleHook([&] {
      const double now = sim.time();
      if (boards) boards->Step(static_cast<std::uint32_t>(std::lround(now * 1000.0)), ops->pressed());
      auto collision = [&](std::size_t k, bool touching, const std::string& what) {
        if (!touching) return;
        if (now - last_touch[k] > kCollisionGap_s) {
          ++collisions;
          failure_log.push_back({{"t", now}, {"failure", what}});
        }
        last_touch[k] = now;
      };
      for (std::size_t k = 0; k < forbidden.size(); ++k) {
        const bool touching = robot.TouchingContactsWith(forbidden[k]) > 0;
        if (touching) rig.recorder().CountForbiddenContact();
        collision(k, touching, std::string("robot touched ") + mj_id2name(m, mjOBJ_BODY, forbidden[k]));
      }
      for (std::size_t k = 0; k < bottle_forbidden.size(); ++k)
        collision(forbidden.size() + k, bottle_touches(bottle_forbidden[k]),
                  std::string("bottle touched ") + mj_id2name(m, mjOBJ_BODY, bottle_forbidden[k]));
      const bool on_floor = bottle_touches(0);  // the floor is the world body's only geom
      if (!bottle_down && (on_floor || bottle_upright() < std::cos(M_PI / 4))) {
        bottle_down = true;
        ++drops;
        failure_log.push_back({{"t", now}, {"failure", on_floor ? "bottle on the floor" : "bottle fell over"}});
      }
      if (first_active_s < 0 && (tpo.inputs()[0].active || tpo.inputs()[1].active)) first_active_s = now;
      const double travel = -d->qpos[press_qpos];
      max_travel = std::max(max_travel, travel);
      if (pressed_s < 0 && travel >= kPressedTravel) pressed_s = now;
      const Eigen::Vector3d b = bottle_pos();
      const int pressed = ops ? ops->pressed()[0][0] + ops->pressed()[0][1] + ops->pressed()[1][0] + ops->pressed()[1][1] : 0;
      extra = {b.x(), b.y(), b.z(), robot.state().gripper_opening, travel, static_cast<double>(collisions + drops),
               felt(1, 1), felt(0, 1), static_cast<double>(pressed)};
      if (ops) ops->Observe(now, perceive());  // what the operator sees and feels, for later
    });

    bool completed = true;
    if (simulated) {
      // A's second person, at the control node's GUI.
      bool helper_gripper_closed = false;
      auto execute = [&](TpoCommand c) {
        OperatorEvent e;
        e.t = sim.time();
        switch (c) {
          case TpoCommand::kRightForce:
          case TpoCommand::kLeftForce: {
            e.side = c == TpoCommand::kRightForce ? InputSide::kRight : InputSide::kLeft;
            e.type = tpo.inputs()[Index(e.side)].active ? OperatorEventType::kDeactivate : OperatorEventType::kActivate;
            rig.QueueControlEvent(e);
            break;
          }
          case TpoCommand::kChange:
            e.side = InputSide::kLeft;
            e.type = OperatorEventType::kSetControlPoint;
            e.control_point = perceive().left_on_base ? "left_ee" : "locomotion";
            rig.QueueControlEvent(e);
            break;
          case TpoCommand::kGripper:
            helper_gripper_closed = !helper_gripper_closed;
            rig.SetGripperOpening(helper_gripper_closed ? 0.0 : 1.0);
            break;
        }
      };
      // A bottle seen falling ends the trial (the thesis's experimenter put it back in the
      // gripper; this operator does not re-grasp): the remaining phases are not played.
      auto run = [&](OperatorPhase phase) {
        if (!completed) return;
        completed &= rig.RunPhase(phase, &extra);
        completed &= !ops->Seen(sim.time()).object_fallen;
      };
      // A phase with the hands at rest, until the operator perceives `perceived`.
      auto wait_until = [&](const std::string& name, double timeout_s, std::function<bool()> perceived) {
        OperatorPhase p;
        p.name = name;
        p.hold_s = 0.0;
        p.timeout_s = timeout_s;
        p.done = std::move(perceived);
        run(p);
      };
      auto command = [&](TpoCommand c) {
        if (!completed) return;
        ops->Issue(c, sim.time());
        bool done = false;  // Step reports the end once
        wait_until(std::string("command: ") + CommandWord(c), 20.0, [&] {
          if (!done) done = ops->Step(sim.time(), perceive(), execute);
          return done;
        });
        completed &= !ops->gave_up();
      };
      auto point_goal = [](const Eigen::Vector3d& target, const Eigen::Vector3d& mask = Eigen::Vector3d::Ones()) {
        WristGoal g{WristGoal::Kind::kPoint, target};
        g.mask = mask;
        g.min_pull_m = 0.03;
        return g;
      };
      auto arm_to = [&](InputSide side, const std::string& name, const Eigen::Vector3d& target, double tolerance,
                        double stall, std::function<bool()> until = {}) {
        OperatorPhase p;
        p.name = name;
        p.goals[Index(side)] = point_goal(target);
        p.tolerance = tolerance;
        p.stall_tolerance = stall;
        if (until) {
          p.required = {false, false};
          p.hold_s = 0.1;
          p.done = std::move(until);
        }
        run(p);
      };
      auto drive_to = [&](const std::string& name, const Eigen::Vector2d& xy, double tolerance) {
        OperatorPhase p;
        p.name = name;
        p.goals[0] = point_goal(Eigen::Vector3d(xy.x(), xy.y(), 0), Eigen::Vector3d(1, 1, 0));
        p.tolerance = tolerance;
        p.timeout_s = 60.0;
        run(p);
      };
      auto gripper = [&] { return rig.PointOf("right_gripper_cartesian"); };

      // 1. Pick the bottle: behind it, in between the jaws, close, feel or see the grasp, lift.
      command(TpoCommand::kRightForce);
      const Eigen::Vector3d b0 = bottle_pos();
      const double grasp_z = b0.z() + kGraspAbove;
      arm_to(InputSide::kRight, "behind the bottle",
             Eigen::Vector3d(b0.x() - kBottleAhead - kPreGraspBack, b0.y() - kBottleLeft, grasp_z), 0.003, 0.0);
      {  // straight in: the operator pulls along the approach only
        OperatorPhase p;
        p.name = "jaws round the bottle";
        p.goals[1] = point_goal(Eigen::Vector3d(b0.x() - kBottleAhead, 0, 0), Eigen::Vector3d(1, 0, 0));
        p.tolerance = 0.005;
        run(p);
      }
      command(TpoCommand::kGripper);
      ops->StartGraspWait(sim.time());
      wait_until("grasp felt or seen", 10.0, [&] { return ops->GraspSensed(sim.time(), perceive()); });
      arm_to(InputSide::kRight, "lift the bottle", gripper() + Eigen::Vector3d(0, 0, kLift), 0.015, 0.03);
      command(TpoCommand::kRightForce);
      // 2. The left rope to the base; back off, round the crate, to the box.
      command(TpoCommand::kChange);
      command(TpoCommand::kLeftForce);
      const Eigen::Vector3d base0 = rig.PointOf("locomotion");
      drive_to("back off from the table", Eigen::Vector2d(kBackOffX, base0.y()), 0.04);
      // The operator watches the bottle: the base goes where the carried bottle is over the box.
      const Eigen::Vector2d bottle_from_base = (bottle_pos() - rig.PointOf("locomotion")).head<2>();
      const Eigen::Vector2d at_box = box_centre.head<2>() - bottle_from_base;
      drive_to("round the crate", Eigen::Vector2d(kBackOffX, at_box.y()), 0.04);
      drive_to("drive to the box", at_box, 0.02);
      command(TpoCommand::kLeftForce);
      // 3. The bottle into the box: over its centre, down until it stands on the floor, open.
      command(TpoCommand::kRightForce);
      {
        const Eigen::Vector3d b = bottle_pos();
        arm_to(InputSide::kRight, "bottle over the box",
               gripper() + Eigen::Vector3d(box_centre.x() - b.x(), box_centre.y() - b.y(), 0), 0.012, 0.025);
      }
      auto bottle_seen_in_box = [&] {
        const CommandPerception& seen = ops->Seen(sim.time());
        return seen.object_resting || seen.object_fallen;
      };
      {
        const double bottom = bottle_pos().z() - kBottleHalfHeight;
        const double floor_z = box_centre.z() + kBoxFloorTop;
        arm_to(InputSide::kRight, "lower it into the box", gripper() - Eigen::Vector3d(0, 0, bottom - floor_z + 0.01), 0.01,
               0.0, bottle_seen_in_box);
      }
      command(TpoCommand::kGripper);
      wait_until("jaws seen open", 10.0, [&] { return ops->Seen(sim.time()).gripper_opening > 0.6; });
      // The fixed jaw leans on the released bottle: first away from it, then back.
      {
        const int site = sim.SiteId("right_ee");  // the fixed jaw is on the point's -x side
        const Eigen::Vector3d away(-d->site_xmat[9 * site + 0], -d->site_xmat[9 * site + 3], -d->site_xmat[9 * site + 6]);
        arm_to(InputSide::kRight, "fixed jaw off the bottle", gripper() + 0.015 * away, 0.005, 0.01);
      }
      arm_to(InputSide::kRight, "jaws back off the bottle", gripper() + Eigen::Vector3d(-0.10, 0, 0), 0.015, 0.03);
      arm_to(InputSide::kRight, "raise the arm", gripper() + Eigen::Vector3d(0, 0, 0.15), 0.02, 0.04);
      command(TpoCommand::kRightForce);
      // 4. Drive to the button, the left rope back to the hand, press.
      command(TpoCommand::kLeftForce);
      // The base stops with the button ahead of the left shoulder: the hand reaches out to it
      // (the arm folded inwards, its shoulder at the abduction limit, barely moves).
      drive_to("drive to the button", Eigen::Vector2d(cap_top.x() - kButtonReach, cap_top.y() - kButtonLeft), 0.02);
      command(TpoCommand::kLeftForce);
      command(TpoCommand::kChange);
      command(TpoCommand::kLeftForce);
      arm_to(InputSide::kLeft, "hand over the button", cap_top + Eigen::Vector3d(0, 0, kBallRadius + 0.04), 0.012, 0.03);
      arm_to(InputSide::kLeft, "press the button", cap_top + Eigen::Vector3d(0, 0, kBallRadius - 0.02), 1.0, 0.0,
             [&] { return ops->Seen(sim.time()).target_pressed; });
      arm_to(InputSide::kLeft, "release the button", cap_top + Eigen::Vector3d(0, 0, kBallRadius + 0.06), 0.02, 0.04);
      command(TpoCommand::kLeftForce);
      rig.Idle(1.0);
    } else {
      rig.RunRecording(900.0, 2.0);
      rig.Idle(1.0);
    }

    // Judged from the simulator.
    const Eigen::Vector3d b = bottle_pos();
    const Eigen::Vector2d offset = (b - box_centre).head<2>();
    const double bottle_speed = FreeBodySpeed(m, d, bottle_joint);
    const double slack = kBoxInnerHalf - kBottleRadius;
    const bool inside = std::abs(offset.x()) <= slack && std::abs(offset.y()) <= slack &&
                        std::abs(b.z() - (box_centre.z() + kBoxFloorTop + kBottleHalfHeight)) < 0.01;
    const bool upright = bottle_upright() > std::cos(10.0 * M_PI / 180.0);
    const int robot_bottle = robot.TouchingContactsWith(bottle_body);
    const bool at_rest = bottle_speed < 0.02 && robot_bottle == 0;
    const int failures = collisions + drops;
    const double completion = first_active_s >= 0 && pressed_s >= 0 ? pressed_s - first_active_s : -1.0;
    MissionChecks checks;
    rig.AddOperatorCheck(completed, &checks);
    checks.Add("bottle_in_box", inside && upright && at_rest,
               "offset (" + FormatMeasure(offset.x()) + ", " + FormatMeasure(offset.y()) + ") m within " +
                   FormatMeasure(slack) + " m, centre " + FormatMeasure(b.z() - box_centre.z()) + " m above the box, " +
                   (upright ? "upright" : "tilted") + ", speed " + FormatMeasure(bottle_speed) + ", robot contacts " +
                   std::to_string(robot_bottle));
    checks.AddAtLeast("button_pressed", max_travel, kPressedTravel, "m of cap travel");
    checks.AddAtMost("no_failures", static_cast<double>(failures), 0.0, "failures (collisions, bottle falls)");
    nlohmann::json summary = rig.recorder().Summary(*this, checks);
    summary["condition"] = ConditionName(condition);
    summary["completion_time_s"] = completion;
    summary["failures"] = failures;
    summary["collisions"] = collisions;
    summary["bottle_drops"] = drops;
    summary["failure_log"] = failure_log;
    summary["button_presses"] = 0;  // set below
    summary["repeated_presses"] = ops ? ops->repeated_presses() : 0;
    summary["voice_commands"] = ops ? ops->spoken() : 0;
    summary["commands"] = ops ? ops->commands() : 0;
    summary["haptic_messages_sent"] = 0;  // A: no boards (replaced below when there are)
    summary["bottle_final"] = {b.x(), b.y(), b.z()};
    summary["box_centre"] = {box_centre.x(), box_centre.y(), box_centre.z()};
    summary["button_max_travel_m"] = max_travel;
    rig.AddTpoSummary(&summary);
    // Ring presses made: the simulated operator's; a live or recorded one's as the controller
    // took them.
    summary["button_presses"] = ops ? ops->presses() : summary.value("haptic_button_actions", 0);
    if (ops) {
      const CommandTiming& t = ops->timing();
      summary["operator_timing_s"] = {{"speech", t.speech_s}, {"helper_reaction", t.helper_reaction_s}, {"ok", t.ok_s},
                                      {"press_reach", t.press_reach_s}, {"press_hold", t.press_hold_s},
                                      {"tactile_reaction", t.tactile_reaction_s}, {"glance", t.glance_s},
                                      {"visual_delay", t.visual_delay_s}, {"grasp_settle", t.grasp_settle_s}};
    }
    rig.SaveOperatorRecording();
    auto plots = rig.StandardPlots();
    PlotSpec bottle_plot = TimePlot("Bottle position, gripper opening and failures", "[m], [0..1], [count]");
    bottle_plot.series = {{"bottle_x", "bottle x"}, {"bottle_y", "bottle y"}, {"bottle_z", "bottle z"},
                          {"gripper_opening", "gripper opening"}, {"failures", "failures"}};
    plots.emplace_back("bottle.png", bottle_plot);
    PlotSpec felt_plot = TimePlot("What the operator feels (finger belts) and presses", "[0..1]");
    felt_plot.series = {{"felt_right_finger", "right finger squeeze"}, {"felt_left_finger", "left finger squeeze"},
                        {"buttons_pressed", "ring buttons held", true}, {"button_travel", "emergency button travel [m]"}};
    plots.emplace_back("haptics.png", felt_plot);
    return rig.recorder().Finish(summary, plots);
  }
};

}  // namespace

std::unique_ptr<Mission> MakeHapticBottleMission() { return std::make_unique<HapticBottle>(); }

}  // namespace marionette
