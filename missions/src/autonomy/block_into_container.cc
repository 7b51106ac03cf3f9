// block-into-container [T 6.4.4]: the thesis's two-stage bimanual experiment. Stage 1: the robot
// grasps the 1.958 kg block (marker id 7), weighs it, and the operator carries it over the open
// container on the place table; the robot lowers it in and lets go. Stage 2: the robot grasps the
// container (marker id 8) with the block inside — 2.630 kg it does not know — weighs it, and the
// operator carries it to the final place, a table on the robot's right; the robot sets it down.
// Success (simulator): the block lies inside the container, the container rests flat, released,
// within 5 cm of the final place; nothing was dropped; each hand's true squeeze stayed within
// ±15 % of f̄ in both carries.

#include <algorithm>
#include <cmath>
#include <random>

#include "autonomy_missions.h"
#include "bimanual_grasp_phases.h"
#include "marionette/mujoco/contacts.h"
#include "operator_carry.h"

namespace marionette {
namespace {

const Eigen::Vector3d kBlockHalf(0.125, 0.20, 0.125);      // the catalogue's sizes, m
const Eigen::Vector3d kContainerHalf(0.20, 0.26, 0.07);
const Eigen::Vector2d kContainerInnerHalf(0.19, 0.25);
constexpr double kContainerFloor = 0.01;                   // m, floor thickness
constexpr double kContainerWall = 0.14;                    // m, wall height
constexpr int kContainerMarker = 8;
constexpr double kContainerGraspAbove = 0.03;              // m above its centre: on the walls
// m, the held object's bottom over the walls / the support while carried: the forearms hang below
// the grip (an arm pushed the container; an arm kept off a table edge squeezed the pair)
constexpr double kClearance = 0.15;
constexpr double kSupportClearance = 0.20;
constexpr double kHandsOverBlock = 0.05;                   // m, the hands over the block's top when done
constexpr double kMaxGripError = 0.15;                     // of f̄, while carried
constexpr double kDropped_n = 1.0;                         // a hand squeezing less has lost its object
constexpr double kFinalTolerance = 0.05;                   // m, container centre to the final place
constexpr double kBackOff = 0.4;                           // m the base backs off between the stages
constexpr double kCarefulBaseSpeed = 0.12;                 // m/s, the base while carrying a loaded container


class BlockIntoContainer final : public Mission {
 public:
  std::string name() const override { return "block-into-container"; }
  std::string description() const override {
    return "Two-stage bimanual transport of unknown masses: the block into an open container, then the container "
           "(block inside, 2.63 kg) to the final place, each weighed from joint torques and squeezed with k m g / 2mu; "
           "success = block in the container, container on the final place, nothing dropped, squeeze within 15 %.";
  }

  nlohmann::json Run(const MissionOptions& options) override {
    BimanualRig rig(options, options.data_dir / "worlds/bimanual_container.xml",
                    {"block_x", "block_y", "block_z", "container_x", "container_y", "container_z", "grip_true_left",
                     "grip_true_right", "grip_target", "stage"});
    const BimanualConfig& cfg = rig.config();
    ObjectOperator person(options, SuitParams(options.data_dir / "robots/centauro_like/tpo.yaml"), cfg);
    SimulatedRobot& robot = rig.robot();
    Simulation& sim = robot.sim();
    mjModel* m = sim.model();
    std::mt19937_64 rng(options.seed);
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const int block_q = PlaceBlockOnTable(&sim, &rng, 1.3, 1.5);
    const int table = sim.BodyId("block_table"), block = sim.BodyId("block"), place = sim.BodyId("place_area");
    const int stand = sim.BodyId("container_stand"), container = sim.BodyId("container");
    m->body_pos[3 * place + 0] = m->body_pos[3 * table] - 0.15 + uniform(-0.05, 0.05);
    m->body_pos[3 * place + 1] = uniform(0.95, 1.25);
    for (int k = 0; k < 2; ++k) m->body_pos[3 * stand + k] = m->body_pos[3 * place + k];
    const int final_body = sim.BodyId("final_table");
    m->body_pos[3 * final_body + 0] = m->body_pos[3 * table] - 0.15 + uniform(-0.05, 0.05);
    m->body_pos[3 * final_body + 1] = uniform(-1.25, -0.95);
    const int container_q = m->jnt_qposadr[sim.JointId("container_free")];
    const double yaw = uniform(-0.1, 0.1);
    m->qpos0[container_q + 0] = m->body_pos[3 * place];
    m->qpos0[container_q + 1] = m->body_pos[3 * place + 1];
    m->qpos0[container_q + 2] = m->body_pos[3 * stand + 2] + 0.001;
    m->qpos0[container_q + 3] = std::cos(yaw / 2);
    m->qpos0[container_q + 4] = m->qpos0[container_q + 5] = 0.0;
    m->qpos0[container_q + 6] = std::sin(yaw / 2);
    mj_resetData(m, sim.data());
    sim.Forward();
    const mjData* d = sim.data();
    // The final place: the final table on the robot's right (its frame, on the top).
    const int final_table = sim.BodyId("final_table");
    const Eigen::Vector3d final_place(m->body_pos[3 * final_table], m->body_pos[3 * final_table + 1],
                                      m->body_pos[3 * final_table + 2]);
    robot.SetJointPositions(robot.Posture("home", {{"head_pitch", -0.3}}));
    robot.SetStaticObstacleAvoidance(true);
    rig.Start();

    // The hands' places at the start, in the base frame (they go back there so the head camera
    // sees the next object).
    const Eigen::Vector3d base0 = robot.state().base_pose;
    const Eigen::Matrix3d R0 = rig.R_WB();
    const Eigen::Vector3d left_home_B = R0.transpose() * (rig.left_position() - Eigen::Vector3d(base0.x(), base0.y(), 0));
    const Eigen::Vector3d right_home_B = R0.transpose() * (rig.right_position() - Eigen::Vector3d(base0.x(), base0.y(), 0));
    const int left_hand = robot.BodyOfLink(robot.SiteFrame(cfg.left_site).link);
    const int right_hand = robot.BodyOfLink(robot.SiteFrame(cfg.right_site).link);
    auto pos = [&](int q) { return Eigen::Vector3d(d->qpos[q], d->qpos[q + 1], d->qpos[q + 2]); };
    BimanualGraspPhases block_grasp(&rig, kBlockHalf, cfg.initial_force_n);
    BimanualGraspPhases container_grasp(&rig, kContainerHalf, cfg.initial_force_n, kContainerGraspAbove, kContainerMarker);
    BimanualGraspPhases* held = &block_grasp;
    int held_body = block, stage = 1;
    bool carrying = false, dropped = false;
    double grip_error_max = 0.0;
    rig.SetCycleHook([&] {
      const Eigen::Vector3d b = pos(block_q), c = pos(container_q);
      const Eigen::Matrix3d R_b = ObjectFrame(rig.left_position(), rig.right_position());
      const double tl = std::abs(ContactForceOn(m, d, held_body, left_hand).dot(R_b.col(1)));
      const double tr = std::abs(ContactForceOn(m, d, held_body, right_hand).dot(R_b.col(1)));
      if (carrying) {
        const double f = held->force_target();
        grip_error_max = std::max(grip_error_max, std::max(std::abs(tl - f), std::abs(tr - f)) / f);
        dropped |= std::min(tl, tr) < kDropped_n;
      }
      person.Observe(sim.time(), held_body == block ? b : Eigen::Vector3d(c + Eigen::Vector3d(0, 0, kContainerHalf.z())),
                     robot.state().base_pose);
      rig.SetExtra({b.x(), b.y(), b.z(), c.x(), c.y(), c.z(), tl, tr, held->force_target(), static_cast<double>(stage)});
    });
    // The operator's carry (up over the walls first; a careful person drives a loaded robot
    // slowly); `object` is where the person sees the held object's centre.
    auto carry = [&](BimanualGraspPhases* grasp, const Eigen::Vector3d& carry_to) {
      OperatorCarryPlan plan;
      plan.carry_to = carry_to;
      plan.object = [&] {
        return held_body == block ? pos(block_q) : Eigen::Vector3d(pos(container_q) + Eigen::Vector3d(0, 0, kContainerHalf.z()));
      };
      plan.raise_first = true;
      plan.max_base_speed = kCarefulBaseSpeed;
      plan.carrying = &carrying;
      OperatorCarry(grasp, &person, &rig, plan);
    };

    // Stage 1: the block into the container (its bottom over the walls while carried).
    const Eigen::Vector3d container0 = pos(container_q);
    block_grasp.FindAndReach();
    block_grasp.Grasp();
    block_grasp.Weigh();
    block_grasp.SqueezeAsRequired();
    carry(&block_grasp, container0 + Eigen::Vector3d(0, 0, kContainerWall + kBlockHalf.z() + kClearance));
    rig.RunPhase("hands up out of the container", 3.0, [&](BimanualCommand* c) {
      const bool up = std::min(rig.left_position().z(), rig.right_position().z()) >
                      container0.z() + kContainerFloor + 2 * kBlockHalf.z() + kHandsOverBlock;
      if (up) return true;
      c->left = c->right = Eigen::Vector3d(0, 0, 0.08);
      return false;
    });
    // Back towards the robot at this height until in front of the block's near face (the block
    // lies between the hands where they let go), then home: a straight line from over the block
    // would cut its top edge.
    const Eigen::Vector3d released_at = 0.5 * (rig.left_position() + rig.right_position());
    const double face_x_B = (rig.R_WB().transpose() * released_at).x() - kBlockHalf.x();
    constexpr double kFaceMargin = 0.06;  // m: about the hand's radius
    rig.RunPhase("hands back in front of the block", 10.0, [&](BimanualCommand* c) {
      const Eigen::Matrix3d R = rig.R_WB();
      auto in_front = [&](const Eigen::Vector3d& at) { return (R.transpose() * at).x() < face_x_B - kFaceMargin; };
      if (in_front(rig.left_position()) && in_front(rig.right_position())) return true;
      c->left = in_front(rig.left_position()) ? Eigen::Vector3d::Zero() : Eigen::Vector3d(-0.1 * R.col(0));
      c->right = in_front(rig.right_position()) ? Eigen::Vector3d::Zero() : Eigen::Vector3d(-0.1 * R.col(0));
      return false;
    });
    rig.RunPhase("hands back to their start places", 10.0, [&](BimanualCommand* c) {
      const Eigen::Vector3d base = robot.state().base_pose;
      const Eigen::Vector3d origin(base.x(), base.y(), 0);
      const Eigen::Vector3d el = origin + rig.R_WB() * left_home_B - rig.left_position();
      const Eigen::Vector3d er = origin + rig.R_WB() * right_home_B - rig.right_position();
      if (el.norm() < 0.03 && er.norm() < 0.03) return true;
      auto limit = [](Eigen::Vector3d v) { return v.norm() > 0.1 ? Eigen::Vector3d(v * (0.1 / v.norm())) : v; };
      c->left = limit(2.0 * el);
      c->right = limit(2.0 * er);
      return false;
    });
    // Back off so that the head camera sees the container's marker (too close, it is below the
    // image).
    const Eigen::Vector2d backed = robot.state().base_pose.head<2>() - kBackOff * rig.R_WB().col(0).head<2>();
    rig.RunPhase("back off to see the container", 10.0, [&](BimanualCommand* c) {
      const Eigen::Vector2d e = backed - robot.state().base_pose.head<2>();
      if (e.norm() < 0.02) return true;
      c->base_xy = e.norm() > 0.1 ? Eigen::Vector2d(e * (0.15 / e.norm())) : Eigen::Vector2d(1.5 * e);
      c->left = c->right = Eigen::Vector3d(c->base_xy.x(), c->base_xy.y(), 0.0);  // the hands ride along
      return false;
    });
    // Stage 2: the container, the block inside, to the final place.
    stage = 2;
    held = &container_grasp;
    held_body = container;
    container_grasp.FindAndReach();
    container_grasp.Grasp();
    container_grasp.Weigh();
    container_grasp.SqueezeAsRequired();
    // Carried over whichever is higher, the stand it leaves or the table it goes to.
    const double support = std::max(final_place.z(), container0.z());
    carry(&container_grasp,
          Eigen::Vector3d(final_place.x(), final_place.y(), support + kContainerHalf.z() + kSupportClearance));

    // Judged from the simulator.
    const Eigen::Vector3d b = pos(block_q), c = pos(container_q);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_c(d->xmat + 9 * container);
    const Eigen::Vector3d block_in_c = R_c.transpose() * (b - c);
    const bool block_inside = std::abs(block_in_c.x()) <= kContainerInnerHalf.x() - kBlockHalf.x() + 0.01 &&
                              std::abs(block_in_c.y()) <= kContainerInnerHalf.y() - kBlockHalf.y() + 0.01 &&
                              std::abs(block_in_c.z() - (kContainerFloor + kBlockHalf.z())) < 0.02;
    const Eigen::Vector3d offset = c - final_place;
    const int container_dof = m->jnt_dofadr[sim.JointId("container_free")];
    double speed = 0.0;
    for (int i = 0; i < 6; ++i) speed = std::max(speed, std::abs(d->qvel[container_dof + i]));
    const bool placed = offset.head<2>().norm() <= kFinalTolerance && std::abs(offset.z()) < 0.01 && R_c(2, 2) > 0.995 &&
                        speed < 0.02 && robot.TouchingContactsWith(container) == 0;
    MissionChecks checks;
    rig.AddPhaseCheck(&checks);
    checks.Add("block_in_container", block_inside,
               "block at (" + FormatMeasure(block_in_c.x()) + ", " + FormatMeasure(block_in_c.y()) + ", " +
                   FormatMeasure(block_in_c.z()) + ") m in the container frame");
    checks.Add("container_on_final_place", placed,
               "offset " + FormatMeasure(offset.head<2>().norm()) + " m (<= 0.05), height " + FormatMeasure(offset.z()) +
                   ", speed " + FormatMeasure(speed));
    checks.Add("never_dropped", !dropped, dropped ? "a hand lost its object while carrying" : "both hands held them");
    checks.AddAtMost("grasp_force_within_15_percent", grip_error_max, kMaxGripError, "of the target");
    nlohmann::json summary = rig.recorder().Summary(*this, checks);
    summary["block_mass_estimate_kg"] = block_grasp.mass_estimate();
    summary["container_mass_estimate_kg"] = container_grasp.mass_estimate();
    summary["block_mass_true_kg"] = m->body_mass[block];
    summary["container_mass_true_kg"] = m->body_mass[block] + m->body_mass[container];
    summary["grasp_force_target_n"] = {block_grasp.required_force(), container_grasp.required_force()};
    summary["grasp_force_error_max_ratio"] = grip_error_max;
    summary["container_offset_from_final_m"] = {offset.x(), offset.y()};
    rig.AddSummary(&summary);
    auto plots = rig.StandardPlots();
    PlotSpec grip = TimePlot("True squeeze per hand (simulator) and target; stage 1 block, 2 container", "[N]");
    grip.series = {{"grip_true_left", "left"}, {"grip_true_right", "right"}, {"grip_target", "target", true, "black"}};
    plots.emplace_back("grasp_force.png", grip);
    return rig.recorder().Finish(summary, plots);
  }
};

}  // namespace

std::unique_ptr<Mission> MakeBlockIntoContainerMission() { return std::make_unique<BlockIntoContainer>(); }

}  // namespace marionette
