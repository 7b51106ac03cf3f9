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

#include "haptics/bottle_operator.h"
#include "haptics/bottle_scene.h"
#include "haptics/haptics_missions.h"
#include "marionette/haptics/board_server.h"
#include "marionette/missions/operator_commands.h"
#include "marionette/missions/tpo_rig.h"

namespace marionette {
namespace {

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
    std::mt19937_64 rng(options.seed);
    BottleScene scene(&robot, &rng);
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

    const TpoController& tpo = rig.tpo();
    std::unique_ptr<OperatorCommands> ops;
    if (simulated) {
      std::mt19937_64 person(options.seed * 104729 + 7);
      ops = std::make_unique<OperatorCommands>(condition, CommandTiming::Draw(&person));
    }
    auto felt = [&](int arm, int belt) {
      if (!boards) return 0.0;
      return static_cast<double>(belt == 0 ? boards->board(arm).squeeze_forearm() : boards->board(arm).squeeze_finger());
    };
    // What the operator can see and feel (the condition decides what the boards give).
    auto perceive = [&] {
      CommandPerception p;
      for (int side = 0; side < 2; ++side) p.force_active[side] = tpo.inputs()[side].active;
      const int left_cp = tpo.inputs()[0].control_point;
      p.left_on_base = left_cp >= 0 && tpo.params().control_points[left_cp].name == "locomotion";
      p.gripper_opening = robot.state().gripper_opening;
      p.object_resting = scene.bottle_on_box_floor();
      p.object_fallen = scene.bottle_fell();
      p.target_pressed = scene.button_pressed();
      if (boards)
        for (int arm = 0; arm < 2; ++arm) {
          p.vibrating[arm] = {boards->outputs(arm).forearm_motor, boards->outputs(arm).finger_motor};
          p.squeeze[arm] = {felt(arm, 0), felt(arm, 1)};
        }
      return p;
    };
    std::vector<double> extra(9, 0.0);
    rig.SetCycleHook([&] {
      const double now = robot.sim().time();
      if (boards) boards->Step(static_cast<std::uint32_t>(std::lround(now * 1000.0)), ops->pressed());
      scene.Track(now, tpo, &rig.recorder());
      const Eigen::Vector3d b = scene.bottle();
      const int pressed = ops ? ops->pressed()[0][0] + ops->pressed()[0][1] + ops->pressed()[1][0] + ops->pressed()[1][1] : 0;
      extra = {b.x(), b.y(), b.z(), robot.state().gripper_opening, scene.button_travel(), static_cast<double>(scene.failures()),
               felt(1, 1), felt(0, 1), static_cast<double>(pressed)};
      if (ops) ops->Observe(now, perceive());  // what the operator sees and feels, for later
    });

    bool completed = true;
    if (simulated) {
      completed = PlayBottleOperator(&rig, scene, ops.get(), &extra);
    } else {
      rig.RunRecording(900.0, 2.0);
      rig.Idle(1.0);
    }

    // Judged from the simulator.
    MissionChecks checks;
    rig.AddOperatorCheck(completed, &checks);
    scene.Judge(&checks);
    nlohmann::json summary = rig.recorder().Summary(*this, checks);
    summary["condition"] = ConditionName(condition);
    scene.AddSummary(&summary);
    summary["repeated_presses"] = ops ? ops->repeated_presses() : 0;
    summary["voice_commands"] = ops ? ops->spoken() : 0;
    summary["commands"] = ops ? ops->commands() : 0;
    summary["haptic_messages_sent"] = 0;  // A: no boards (replaced below when there are)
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
