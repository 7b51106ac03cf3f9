#include "bottle_operator.h"

#include <functional>
#include <string>

namespace marionette {
namespace {

using G = BottleGeometry;

constexpr double kGraspAbove = 0.06;       // m, the grasp above the bottle's centre (the gripper clears the box's rim)
// The bottle's centre sits this far ahead of the right end-effector point (site right_ee, at
// the jaws' root) when it is well inside the open jaws.
constexpr double kBottleAhead = 0.035;
// ... and this far to its left (+y with the jaws opening sideways): the fixed jaw's face is
// 2.5 cm to the point's right, and the operator brings it 3 mm from the bottle (a tall bottle
// pushed by the closing jaw across a wider gap tips over).
constexpr double kBottleLeft = -0.025 + 0.003 + G::kBottleRadius;
constexpr double kPreGraspBack = 0.10;     // m behind the bottle before moving in
constexpr double kLift = 0.10;             // m
constexpr double kBackOffX = -0.35;        // base x behind the crate's near face
constexpr double kBallRadius = 0.071;      // m, the left hand
constexpr double kButtonLeft = 0.25;       // m, base y to the button's right
constexpr double kButtonReach = 0.56;      // m, base x behind the button (the wheels 5 cm off the drawer unit)

}  // namespace

bool PlayBottleOperator(TpoRig* rig, const BottleScene& scene, OperatorCommands* ops, std::vector<double>* extra) {
  const double& sim_time = rig->robot().sim().data()->time;
  auto now = [&] { return sim_time; };
  bool completed = true;
  // A's second person, at the control node's GUI.
  bool helper_gripper_closed = false;
  auto execute = [&](TpoCommand c) {
    OperatorEvent e;
    e.t = now();
    switch (c) {
      case TpoCommand::kRightForce:
      case TpoCommand::kLeftForce: {
        e.side = c == TpoCommand::kRightForce ? InputSide::kRight : InputSide::kLeft;
        e.type = rig->tpo().inputs()[Index(e.side)].active ? OperatorEventType::kDeactivate : OperatorEventType::kActivate;
        rig->QueueControlEvent(e);
        break;
      }
      case TpoCommand::kChange:
        e.side = InputSide::kLeft;
        e.type = OperatorEventType::kSetControlPoint;
        e.control_point = rig->tpo().params().control_points[rig->tpo().inputs()[0].control_point].name == "locomotion"
                              ? "left_ee"
                              : "locomotion";  // the GUI shows where the left rope is
        rig->QueueControlEvent(e);
        break;
      case TpoCommand::kGripper:
        helper_gripper_closed = !helper_gripper_closed;
        rig->SetGripperOpening(helper_gripper_closed ? 0.0 : 1.0);
        break;
    }
  };
  // A bottle seen falling ends the trial (the thesis's experimenter put it back in the
  // gripper; this operator does not re-grasp): the remaining phases are not played.
  auto run = [&](OperatorPhase phase) {
    if (!completed) return;
    completed &= rig->RunPhase(phase, extra);
    completed &= !ops->Seen(now()).object_fallen;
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
    ops->Issue(c, now());
    bool done = false;  // Step reports the end once
    wait_until(std::string("command: ") + CommandWord(c), 20.0, [&] {
      if (!done) done = ops->Step(now(), execute);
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
  auto gripper = [&] { return rig->PointOf("right_gripper_cartesian"); };

  // 1. Pick the bottle: behind it, in between the jaws, close, feel or see the grasp, lift.
  command(TpoCommand::kRightForce);
  const Eigen::Vector3d b0 = scene.bottle();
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
  ops->StartGraspWait(now());
  wait_until("grasp felt or seen", 10.0, [&] { return ops->GraspSensed(now()); });
  arm_to(InputSide::kRight, "lift the bottle", gripper() + Eigen::Vector3d(0, 0, kLift), 0.015, 0.03);
  command(TpoCommand::kRightForce);
  // 2. The left rope to the base; back off, round the crate, to the box.
  command(TpoCommand::kChange);
  command(TpoCommand::kLeftForce);
  const Eigen::Vector3d base0 = rig->PointOf("locomotion");
  drive_to("back off from the table", Eigen::Vector2d(kBackOffX, base0.y()), 0.04);
  // The operator watches the bottle: the base goes where the carried bottle is over the box.
  const Eigen::Vector2d bottle_from_base = (scene.bottle() - rig->PointOf("locomotion")).head<2>();
  const Eigen::Vector2d at_box = scene.box_centre().head<2>() - bottle_from_base;
  drive_to("round the crate", Eigen::Vector2d(kBackOffX, at_box.y()), 0.04);
  drive_to("drive to the box", at_box, 0.02);
  command(TpoCommand::kLeftForce);
  // 3. The bottle into the box: over its centre, down until it stands on the floor, open.
  command(TpoCommand::kRightForce);
  {
    const Eigen::Vector3d b = scene.bottle();
    arm_to(InputSide::kRight, "bottle over the box",
           gripper() + Eigen::Vector3d(scene.box_centre().x() - b.x(), scene.box_centre().y() - b.y(), 0), 0.012, 0.025);
  }
  auto bottle_seen_in_box = [&] {
    const CommandPerception& seen = ops->Seen(now());
    return seen.object_resting || seen.object_fallen;
  };
  {
    const double bottom = scene.bottle().z() - G::kBottleHalfHeight;
    const double floor_z = scene.box_centre().z() + G::kBoxFloorTop;
    arm_to(InputSide::kRight, "lower it into the box", gripper() - Eigen::Vector3d(0, 0, bottom - floor_z + 0.01), 0.01,
           0.0, bottle_seen_in_box);
  }
  command(TpoCommand::kGripper);
  wait_until("jaws seen open", 10.0, [&] { return ops->Seen(now()).gripper_opening > 0.6; });
  // The fixed jaw leans on the released bottle: first away from it, then back.
  {
    const int site = rig->robot().sim().SiteId("right_ee");  // the fixed jaw is on the point's -x side
    const mjData* d = rig->robot().sim().data();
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
  drive_to("drive to the button", Eigen::Vector2d(scene.cap_top().x() - kButtonReach, scene.cap_top().y() - kButtonLeft), 0.02);
  command(TpoCommand::kLeftForce);
  command(TpoCommand::kChange);
  command(TpoCommand::kLeftForce);
  arm_to(InputSide::kLeft, "hand over the button", scene.cap_top() + Eigen::Vector3d(0, 0, kBallRadius + 0.04), 0.012, 0.03);
  arm_to(InputSide::kLeft, "press the button", scene.cap_top() + Eigen::Vector3d(0, 0, kBallRadius - 0.02), 1.0, 0.0,
         [&] { return ops->Seen(now()).target_pressed; });
  arm_to(InputSide::kLeft, "release the button", scene.cap_top() + Eigen::Vector3d(0, 0, kBallRadius + 0.06), 0.02, 0.04);
  command(TpoCommand::kLeftForce);
  rig->Idle(1.0);
  return completed;
}

}  // namespace marionette
