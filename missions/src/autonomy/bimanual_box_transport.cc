// bimanual-box-transport [T 6.4.3, "Box approaching and transporting"]: the robot reaches a box
// of unknown mass by its ArUco marker, grasps it with both hands, lifts and weighs it, squeezes
// with the force that mass needs, and the operator carries it to a target on another table with
// one TPO Cartesian rope (the box's velocity; the arms take what their VTR allows, the base the
// rest), then the robot puts it down and lets go. The target table's place comes from the seed.
// Success (simulator): the box rests released inside the target rectangle, flat; it never left
// either hand while carried; each hand's true squeeze stayed within ±15 % of f̄ while carried.

#include <algorithm>
#include <cmath>
#include <random>

#include "autonomy_missions.h"
#include "bimanual_grasp_phases.h"
#include "marionette/mujoco/contacts.h"
#include "marionette/mujoco/free_body.h"
#include "operator_carry.h"

namespace marionette {
namespace {

const Eigen::Vector3d kBoxHalf(0.125, 0.20, 0.125);  // the box's known size (catalogue), m
const Eigen::Vector2d kTargetHalf(0.175, 0.25);      // the target rectangle (world doc)
constexpr double kDefaultMass = 1.958;               // kg
constexpr double kCarryHeight = 0.18;                // m over its resting height while carried (forearms clear the table)
constexpr double kMaxGripError = 0.15;               // of f̄, while carried
constexpr double kDropped_n = 1.0;                   // a hand squeezing less than this has lost the box


class BimanualBoxTransport final : public Mission {
 public:
  std::string name() const override { return "bimanual-box-transport"; }
  std::string description() const override {
    return "Bimanual transport of a box of unknown mass: marker-guided grasp, mass from joint torques, squeeze "
           "k m g / (2 mu), carried by one TPO Cartesian rope with VTR-shared arms and base, placed on a seeded "
           "target; success = on target, never dropped, true squeeze within 15 % of the target while carried.";
  }
  std::vector<MissionFlag> flags() const override {
    return {{"--mass", true, "KG  the box's mass, 0.5..4 (default 1.958; the simulator's only)"}};
  }

  nlohmann::json Run(const MissionOptions& options) override {
    const double mass = FlagNumber(options, "--mass", kDefaultMass, 0.5, 4.0, "kg");
    BimanualRig rig(options, options.data_dir / "worlds/bimanual_transport.xml",
                    {"box_x", "box_y", "box_z", "grip_true_left", "grip_true_right", "grip_est_left", "grip_est_right",
                     "grip_target", "op_vx", "op_vy", "op_vz", "box_tilt_deg"});
    const BimanualConfig& cfg = rig.config();
    ObjectOperator person(options, SuitParams(options.data_dir / "robots/centauro_like/tpo.yaml"), cfg);
    SimulatedRobot& robot = rig.robot();
    Simulation& sim = robot.sim();
    mjModel* m = sim.model();
    std::mt19937_64 rng(options.seed);
    const int box_q = PlaceBlockOnTable(&sim, &rng, 1.3, 1.5);
    const int box = sim.BodyId("block"), place = PlaceBesideBlockTable(&sim, &rng, "place_area", 0.95, 1.25);
    rig.SetBodyMass("block", mass);
    mj_resetData(m, sim.data());
    sim.Forward();
    robot.SetJointPositions(robot.Posture("home", {{"head_pitch", -0.3}}));
    robot.SetStaticObstacleAvoidance(true);
    rig.Start();

    BimanualGraspPhases grasp(&rig, kBoxHalf, cfg.initial_force_n);
    const mjData* d = sim.data();
    const int left_hand = robot.BodyOfLink(robot.SiteFrame(cfg.left_site).link);
    const int right_hand = robot.BodyOfLink(robot.SiteFrame(cfg.right_site).link);
    auto box_pos = [&] { return Eigen::Vector3d(d->qpos[box_q], d->qpos[box_q + 1], d->qpos[box_q + 2]); };
    const Eigen::Vector3d target = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * place);
    bool carrying = false, dropped = false;
    double grip_error_max = 0.0;
    Eigen::Vector3d op_velocity = Eigen::Vector3d::Zero();
    rig.SetCycleHook([&] {
      const Eigen::Vector3d b = box_pos();
      const Eigen::Matrix3d R_b = ObjectFrame(rig.left_position(), rig.right_position());
      const double tl = std::abs(ContactForceOn(m, d, box, left_hand).dot(R_b.col(1)));
      const double tr = std::abs(ContactForceOn(m, d, box, right_hand).dot(R_b.col(1)));
      if (carrying) {
        const double f = grasp.force_target();
        grip_error_max = std::max(grip_error_max, std::max(std::abs(tl - f), std::abs(tr - f)) / f);
        dropped |= std::min(tl, tr) < kDropped_n;
      }
      person.Observe(sim.time(), b, robot.state().base_pose);  // the person watches the box and the base
      const Eigen::Vector2d n = grasp.NormalForces();
      const double tilt = std::acos(std::clamp(d->xmat[9 * box + 8], -1.0, 1.0)) * 180.0 / M_PI;  // box z vs up
      rig.SetExtra({b.x(), b.y(), b.z(), tl, tr, n.x(), n.y(), grasp.force_target(), op_velocity.x(), op_velocity.y(),
                    op_velocity.z(), tilt});
    });

    grasp.FindAndReach();
    grasp.Grasp();
    grasp.Weigh();
    grasp.SqueezeAsRequired();
    // The operator carries it (base rope, then box rope) until its centre is over the target,
    // kCarryHeight above its resting height; then the robot sets it down.
    OperatorCarryPlan plan;
    plan.carry_to = target + Eigen::Vector3d(0, 0, kBoxHalf.z() + kCarryHeight);
    plan.object = box_pos;
    plan.carrying = &carrying;
    plan.object_velocity = &op_velocity;
    OperatorCarry(&grasp, &person, &rig, plan);

    // Judged from the simulator.
    const Eigen::Vector3d b = box_pos();
    const Eigen::Vector3d offset = b - target;
    const double box_speed = FreeBodySpeed(m, d, sim.JointId("block_free"));
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_box(d->xmat + 9 * box);
    // The footprint inside the rectangle: the box's corners, in the table frame.
    double outside = -1.0;
    for (int sx : {-1, 1})
      for (int sy : {-1, 1}) {
        const Eigen::Vector3d corner = offset + R_box * Eigen::Vector3d(sx * kBoxHalf.x(), sy * kBoxHalf.y(), 0);
        outside = std::max(outside, std::max(std::abs(corner.x()) - kTargetHalf.x(), std::abs(corner.y()) - kTargetHalf.y()));
      }
    const bool flat = std::abs(offset.z() - kBoxHalf.z()) < 0.01 && R_box(2, 2) > 0.995;
    const int touching = robot.TouchingContactsWith(box);
    MissionChecks checks;
    rig.AddPhaseCheck(&checks);
    checks.Add("box_inside_target", outside <= 0.0,
               "footprint " + FormatMeasure(std::max(0.0, outside)) + " m outside the rectangle (centre offset " +
                   FormatMeasure(offset.x()) + ", " + FormatMeasure(offset.y()) + ")");
    checks.Add("box_flat_at_rest_released", flat && box_speed < 0.02 && touching == 0,
               "height " + FormatMeasure(offset.z()) + " m, speed " + FormatMeasure(box_speed) + ", robot contacts " +
                   std::to_string(touching));
    checks.Add("never_dropped", !dropped, dropped ? "a hand lost the box while carrying" : "both hands held it");
    checks.AddAtMost("grasp_force_within_15_percent", grip_error_max, kMaxGripError, "of the target");
    nlohmann::json summary = rig.recorder().Summary(*this, checks);
    summary["mass_true_kg"] = mass;
    summary["mass_estimate_kg"] = grasp.mass_estimate();
    summary["mass_error_kg"] = grasp.mass_estimate() - mass;
    summary["grasp_force_target_n"] = grasp.required_force();
    summary["grasp_force_error_max_ratio"] = grip_error_max;
    summary["target"] = {target.x(), target.y(), target.z()};
    summary["box_final"] = {b.x(), b.y(), b.z()};
    summary["box_offset_from_target_m"] = {offset.x(), offset.y()};
    summary["dropped"] = dropped;
    summary["operator"] = person.simulated() ? "simulated" : options.operator_input;
    summary["rejected_input_samples"] = person.rejected_samples();
    rig.AddSummary(&summary);
    auto plots = rig.StandardPlots();
    PlotSpec grip = TimePlot("Squeeze per hand: estimated (joint torques), true (simulator), target", "[N]");
    grip.series = {{"grip_est_left", "left, estimated"}, {"grip_est_right", "right, estimated"},
                   {"grip_true_left", "left, true", true}, {"grip_true_right", "right, true", true},
                   {"grip_target", "target", true, "black"}};
    plots.emplace_back("grasp_force.png", grip);
    PlotSpec carry = TimePlot("Operator's object velocity (TPO Cartesian) and the base's share", "[m/s]");
    carry.series = {{"op_vx", "object x"}, {"op_vy", "object y"}, {"op_vz", "object z"},
                    {"cmd_base_x", "base x", true}, {"cmd_base_y", "base y", true}};
    plots.emplace_back("carry.png", carry);
    return rig.recorder().Finish(summary, plots);
  }
};

}  // namespace

std::unique_ptr<Mission> MakeBimanualBoxTransportMission() { return std::make_unique<BimanualBoxTransport>(); }

}  // namespace marionette
