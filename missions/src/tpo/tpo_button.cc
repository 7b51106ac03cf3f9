// tpo-button-blocking-link [T 4.3.4]: press a button behind a low wall of bricks with the right
// arm, shaped by two virtual forces on the same arm — the left input pulls the elbow up over
// the bricks, the right input guides the gripper tip — with Blocking Link on, so the tip force
// only moves the joints after the elbow. Success (simulator): the button cap was pressed (its
// slide joint travelled >= 7 mm, touch sensor >= 2.5 N) and no robot part touched a brick.
//
// The simulated operator: pulls the elbow up to where a lifted elbow belongs (its picture of
// the posture the world was checked with), then lifts the hanging gripper, brings it over the
// button (seeded position) and down, and presses until the cap gives way. Collision avoidance
// against static obstacles is on, so the ropes can pull the arm towards the wall without
// touching it.

#include <array>
#include <cmath>
#include <random>

#include "marionette/missions/tpo_rig.h"
#include "tpo_missions.h"

namespace marionette {
namespace {

constexpr double kPressedTravel = 0.007;  // m of cap travel that counts as pressed
constexpr double kPressForce = 2.5;       // N on the cap's touch sensor (~3 N at 7 mm travel)

class ButtonBlockingLink final : public Mission {
 public:
  std::string name() const override { return "tpo-button-blocking-link"; }
  std::string description() const override {
    return "TelePhysicalOperation with two forces on the right arm (elbow + gripper tip) and Blocking Link: lift "
           "the elbow over a brick wall and press the button behind it; success = cap pressed >= 7 mm with >= 2.5 N and "
           "no brick touched (simulator).";
  }

  nlohmann::json Run(const MissionOptions& options) override {
    TpoRig rig(options, options.data_dir / "worlds/tpo_button.xml",
               {"button_travel", "button_force", "brick_contacts", "tip_x", "tip_y", "tip_z", "elbow_x", "elbow_y",
                "elbow_z"});
    SimulatedRobot& robot = rig.robot();
    Simulation& sim = robot.sim();
    mjModel* m = sim.model();
    std::mt19937_64 rng(options.seed);
    // The button moves within the range the world documents; the brick wall stays where it is
    // (the world's header: moving it breaks the reachability it was checked for).
    std::uniform_real_distribution<double> button_x(0.74, 0.78), button_y(-0.28, -0.20);
    const int bricks = sim.BodyId("bricks"), button = sim.BodyId("button");
    m->body_pos[3 * button + 0] = button_x(rng);
    m->body_pos[3 * button + 1] = button_y(rng);
    sim.Forward();
    robot.SetJointPositions(robot.config().Posture("home"));
    robot.SetStaticObstacleAvoidance(true, {"button"});  // the arm keeps away from table and bricks
    rig.Start();

    const int press_joint = sim.JointId("button_press");
    const int press_qpos = m->jnt_qposadr[press_joint];
    const int cap_geom = sim.GeomId("button_cap_geom");
    const Eigen::Vector3d cap_top = Eigen::Map<const Eigen::Vector3d>(sim.data()->geom_xpos + 3 * cap_geom) +
                                    Eigen::Vector3d(0, 0, m->geom_size[3 * cap_geom + 1]);
    const int touch = mj_name2id(m, mjOBJ_SENSOR, "button_touch");
    if (touch < 0) throw std::invalid_argument("tpo-button-blocking-link: world has no touch sensor 'button_touch'");
    const int touch_adr = m->sensor_adr[touch];
    double max_travel = 0.0, max_force = 0.0;
    long brick_contact_cycles = 0;
    std::vector<double> extra(9, 0.0);  // the extra columns
    auto track = [&]() {
      const mjData* d = sim.data();
      max_travel = std::max(max_travel, -d->qpos[press_qpos]);
      max_force = std::max(max_force, d->sensordata[touch_adr]);
      const int touching = robot.TouchingContactsWith(bricks);
      if (touching) {
        ++brick_contact_cycles;
        rig.recorder().CountForbiddenContact();
      }
      const Eigen::Vector3d tip = rig.PointOf("right_tip"), elbow = rig.PointOf("right_elbow");
      extra = {-d->qpos[press_qpos], d->sensordata[touch_adr], static_cast<double>(touching),
               tip.x(), tip.y(), tip.z(), elbow.x(), elbow.y(), elbow.z()};
      return true;
    };

    bool completed = true;
    if (rig.scripted()) {
      // The operator's picture of the lifted elbow: where it is in the arm posture the world was
      // checked with (shoulder abducted, elbow above the shoulder, ahead of the wall).
      const Eigen::VectorXd home = robot.config().Posture("home");
      Eigen::VectorXd lifted = home;
      const std::array<const char*, 7> arm = {"j_arm2_1", "j_arm2_2", "j_arm2_3", "j_arm2_4",
                                              "j_arm2_5", "j_arm2_6", "j_arm2_7"};
      const std::array<double, 7> reach = {0.973, -2.408, -0.586, -1.152, 0.849, -1.309, 0.108};
      for (int k = 0; k < 7; ++k) lifted[robot.config().JointIndex(arm[k])] = reach[k];
      robot.SetJointPositions(lifted);
      sim.Forward();
      const Eigen::Vector3d elbow_up = rig.PointOf("right_elbow");
      robot.SetJointPositions(home);
      sim.Forward();

      OperatorPhase lift;
      lift.name = "lift the elbow over the bricks";
      lift.start_events = {OperatorEvent{0, InputSide::kLeft, OperatorEventType::kSetControlPoint, "right_elbow"},
                           OperatorEvent{0, InputSide::kRight, OperatorEventType::kSetControlPoint, "right_tip"},
                           OperatorEvent{0, InputSide::kLeft, OperatorEventType::kBlocking, "", true},
                           OperatorEvent{0, InputSide::kLeft, OperatorEventType::kActivate},
                           OperatorEvent{0, InputSide::kRight, OperatorEventType::kActivate}};
      lift.goals[0] = WristGoal{WristGoal::Kind::kPoint, elbow_up};
      lift.goals[0].min_pull_m = 0.03;
      lift.tolerance = 0.08;
      lift.stall_tolerance = 0.12;
      lift.done = track;
      completed &= rig.RunPhase(lift, &extra);
      // With the elbow held up by the left rope, the right rope takes the tip up, over the wall
      // and down onto the cap (Blocking Link: the tip force moves only the joints after the elbow).
      struct Waypoint { const char* name; Eigen::Vector3d target; double tolerance; };
      const Eigen::Vector3d tip0 = rig.PointOf("right_tip");
      const std::array<Waypoint, 3> waypoints = {
          Waypoint{"tip up", Eigen::Vector3d(tip0.x(), tip0.y(), cap_top.z() + 0.25), 0.03},
          Waypoint{"tip over the button", cap_top + Eigen::Vector3d(0, 0, 0.13), 0.03},
          Waypoint{"tip down above the button", cap_top + Eigen::Vector3d(0, 0, 0.04), 0.015}};
      for (const Waypoint& w : waypoints) {
        OperatorPhase over;
        over.name = w.name;
        over.goals[0] = lift.goals[0];
        over.goals[1] = WristGoal{WristGoal::Kind::kPoint, w.target};
        over.goals[1].min_pull_m = 0.03;
        over.tolerance = w.tolerance;
        over.stall_tolerance = 0.10;  // via points: close is good enough once it stops improving
        over.done = track;
        if (completed) completed &= rig.RunPhase(over, &extra);
      }
      OperatorPhase press;
      press.name = "press";
      press.goals[0] = lift.goals[0];
      press.goals[1] = WristGoal{WristGoal::Kind::kPoint, cap_top - Eigen::Vector3d(0, 0, 0.015)};
      press.goals[1].min_pull_m = 0.04;
      press.tolerance = 1.0;  // the operator presses until the button gives way
      press.hold_s = 0.3;
      press.done = [&] {
        track();
        return -sim.data()->qpos[press_qpos] >= kPressedTravel;
      };
      if (completed) completed &= rig.RunPhase(press, &extra);
      OperatorPhase release;
      release.name = "release";
      release.goals[0] = lift.goals[0];
      release.goals[1] = WristGoal{WristGoal::Kind::kPoint, cap_top + Eigen::Vector3d(0, 0, 0.08)};
      release.tolerance = 0.03;
      release.done = track;
      if (completed) rig.RunPhase(release, &extra);
      rig.Idle(0.5);
    } else {
      rig.RunRecording(300.0, 1.0, [&] { track(); });
    }

    MissionChecks checks;
    rig.AddOperatorCheck(completed, &checks);
    checks.AddAtLeast("button_pressed", max_travel, kPressedTravel, "m of cap travel");
    checks.AddAtLeast("button_force_reached", max_force, kPressForce, "N");
    checks.AddAtMost("no_brick_touched", static_cast<double>(brick_contact_cycles), 0.0, "cycles");
    nlohmann::json summary = rig.recorder().Summary(*this, checks);
    summary["button_max_travel_m"] = max_travel;
    summary["pressed_travel_m"] = kPressedTravel;
    summary["button_max_force_n"] = max_force;
    summary["press_force_threshold_n"] = kPressForce;
    summary["brick_contact_cycles"] = brick_contact_cycles;
    rig.AddTpoSummary(&summary);
    rig.SaveOperatorRecording();
    auto plots = rig.StandardPlots();
    PlotSpec force_plot = TimePlot("Button contact force and robot-brick contacts", "[N], [contacts]");
    force_plot.series = {{"button_force", "button touch force"}, {"brick_contacts", "robot-brick contacts"}};
    plots.emplace_back("button_force.png", force_plot);
    PlotSpec travel_plot = force_plot;
    travel_plot.title = "Button cap travel";
    travel_plot.y_label = "[m]";
    travel_plot.series = {{"button_travel", "cap travel"}};
    plots.emplace_back("button_travel.png", travel_plot);
    return rig.recorder().Finish(summary, plots);
  }
};

}  // namespace

std::unique_ptr<Mission> MakeTpoButtonMission() { return std::make_unique<ButtonBlockingLink>(); }

}  // namespace marionette
