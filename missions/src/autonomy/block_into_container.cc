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
#include <limits>
#include <random>

#include "autonomy_missions.h"
#include "bimanual_grasp_phases.h"
#include "marionette/mujoco/contacts.h"
#include "marionette/mujoco/free_body.h"
#include "operator_carry.h"

namespace marionette {
namespace {

const Eigen::Vector3d kBlockHalf(0.125, 0.20, 0.125);      // the catalogue's sizes, m
const Eigen::Vector3d kContainerHalf(0.20, 0.26, 0.11);
const Eigen::Vector2d kContainerInnerHalf(0.19, 0.25);
constexpr double kContainerFloor = 0.01;                   // m, floor thickness
constexpr double kContainerWall = 0.22;                    // m, wall height
constexpr int kContainerMarker = 8;
// m above its centre: high on the walls, 7 cm above the loaded container's centre of mass
constexpr double kContainerGraspAbove = 0.08;
// m, the lower hand over the walls when the block is let go into the container (the left ball's
// radius, 0.071 m, and some): a hand beside the block does not fit between it and the wall
constexpr double kLetGoOverWalls = 0.09;
// m, the held object's bottom over the walls / the support while carried: the forearms hang below
// the grip (an arm pushed the container; an arm kept off a table edge squeezed the pair)
constexpr double kClearance = 0.20;
constexpr double kSupportClearance = 0.20;
constexpr double kHandsUp = 0.04;                          // m the hands rise after letting the block go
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
    const int block = sim.BodyId("block"), container = sim.BodyId("container");
    const int place = PlaceBesideBlockTable(&sim, &rng, "place_area", 0.95, 1.25);
    const int final_table = PlaceBesideBlockTable(&sim, &rng, "final_table", -1.25, -0.95);
    const int container_q = m->jnt_qposadr[sim.JointId("container_free")];
    const double yaw = uniform(-0.1, 0.1);
    m->qpos0[container_q + 0] = m->body_pos[3 * place];
    m->qpos0[container_q + 1] = m->body_pos[3 * place + 1];
    m->qpos0[container_q + 2] = m->body_pos[3 * place + 2] + 0.001;
    m->qpos0[container_q + 3] = std::cos(yaw / 2);
    m->qpos0[container_q + 4] = m->qpos0[container_q + 5] = 0.0;
    m->qpos0[container_q + 6] = std::sin(yaw / 2);
    mj_resetData(m, sim.data());
    sim.Forward();
    const mjData* d = sim.data();
    // The final place: the final table on the robot's right (its frame, on the top).
    const Eigen::Vector3d final_place(m->body_pos[3 * final_table], m->body_pos[3 * final_table + 1],
                                      m->body_pos[3 * final_table + 2]);
    robot.SetJointPositions(robot.Posture("home", {{"head_pitch", -0.3}}));
    robot.SetStaticObstacleAvoidance(true);
    rig.Start();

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
    auto carry = [&](BimanualGraspPhases* grasp, const Eigen::Vector3d& carry_to, double release_hand_z) {
      OperatorCarryPlan plan;
      plan.carry_to = carry_to;
      plan.release_hand_z = release_hand_z;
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
    // The person lets go with the hands just over the walls: the block drops the last few cm.
    carry(&block_grasp, container0 + Eigen::Vector3d(0, 0, kContainerWall + kBlockHalf.z() + kClearance),
          container0.z() + kContainerWall + kLetGoOverWalls);
    // A little up (the balls over the walls), the base back (and across) until the head camera
    // sees the container's marker (too close, it is below the image; the hands ride along, clear
    // of the block), then the arms home in joint space: straight hand lines back met a wrist limit.
    const double let_go_z = std::min(rig.left_position().z(), rig.right_position().z());
    rig.RunPhase("hands up out of the container", 3.0, [&](BimanualCommand* c) {
      if (std::min(rig.left_position().z(), rig.right_position().z()) > let_go_z + kHandsUp) return true;
      c->left = c->right = Eigen::Vector3d(0, 0, 0.08);
      return false;
    });
    // Straight in front of where the block was let go (the container's centre, as the robot's own
    // kinematics put the hands), kBackOff further away than now.
    const Eigen::Vector2d let_go_at = 0.5 * (rig.left_position() + rig.right_position()).head<2>();
    const Eigen::Vector2d x_B = rig.R_WB().col(0).head<2>();
    const double ahead = (let_go_at - robot.state().base_pose.head<2>()).dot(x_B);
    const Eigen::Vector2d backed = let_go_at - (ahead + kBackOff) * x_B;
    rig.RunPhase("back off to see the container", 10.0, [&](BimanualCommand* c) {
      const Eigen::Vector2d e = backed - robot.state().base_pose.head<2>();
      if (e.norm() < 0.02) return true;
      c->base_xy = e.norm() > 0.1 ? Eigen::Vector2d(e * (0.15 / e.norm())) : Eigen::Vector2d(1.5 * e);
      c->left = c->right = Eigen::Vector3d(c->base_xy.x(), c->base_xy.y(), 0.0);  // the hands ride along
      return false;
    });
    rig.ArmsToStart("arms back to their start posture", 10.0);
    // Stage 2: the container, the block inside, to the final place.
    stage = 2;
    held = &container_grasp;
    held_body = container;
    container_grasp.FindAndReach();
    container_grasp.Grasp();
    container_grasp.Weigh();
    container_grasp.SqueezeAsRequired();
    // Carried over whichever is higher, the table it leaves or the one it goes to.
    const double support = std::max(final_place.z(), container0.z());
    carry(&container_grasp,
          Eigen::Vector3d(final_place.x(), final_place.y(), support + kContainerHalf.z() + kSupportClearance),
          -std::numeric_limits<double>::infinity());

    // Judged from the simulator.
    const Eigen::Vector3d b = pos(block_q), c = pos(container_q);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_c(d->xmat + 9 * container);
    const Eigen::Vector3d block_in_c = R_c.transpose() * (b - c);
    const bool block_inside = std::abs(block_in_c.x()) <= kContainerInnerHalf.x() - kBlockHalf.x() + 0.01 &&
                              std::abs(block_in_c.y()) <= kContainerInnerHalf.y() - kBlockHalf.y() + 0.01 &&
                              std::abs(block_in_c.z() - (kContainerFloor + kBlockHalf.z())) < 0.02;
    const Eigen::Vector3d offset = c - final_place;
    const double speed = FreeBodySpeed(m, d, sim.JointId("container_free"));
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
