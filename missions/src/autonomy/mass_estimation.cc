// mass-estimation [T 6.4.2, "Object mass estimation validation"]: the robot finds a block by its
// ArUco marker, brings both hands to the block's sides (arms and base shared by the VTR
// weights), squeezes it with the initial grasp force, lifts it, estimates its mass from the
// forces its joint torque sensors feel at the hands, squeezes with the grasp force that mass
// needs, and puts the block back down. The mass goes to the simulator only.
// Success (simulator): the block was lifted clear of the table and held without slipping while
// it was weighed, the estimate is within 5 % of the true mass, and the block is back on the
// table, released.

#include <cmath>
#include <random>

#include "autonomy_missions.h"
#include "bimanual_grasp_phases.h"
#include "marionette/mujoco/contacts.h"
#include "marionette/mujoco/free_body.h"

namespace marionette {
namespace {

const Eigen::Vector3d kBlockHalf(0.125, 0.20, 0.125);  // the block's known size (catalogue), m
constexpr double kMaxMassError = 0.05;    // of the true mass, for success
constexpr double kDefaultMass = 1.958;    // kg, the thesis's wooden block

class MassEstimation final : public Mission {
 public:
  std::string name() const override { return "mass-estimation"; }
  std::string description() const override {
    return "Bimanual grasp of a block of unknown mass: find it by its ArUco marker, reach its sides, squeeze, lift, "
           "estimate the mass from joint torques, squeeze with k m g / (2 mu), put it down; success = lifted and "
           "held without slipping, estimate within 5 %, back on the table (simulator).";
  }
  std::vector<MissionFlag> flags() const override {
    return {{"--mass", true, "KG  the block's mass, 0.5..4 (default 1.958; the simulator's only)"},
            {"--initial-force", true, "N  the squeeze before the mass is known, 10..150 (default bimanual.yaml's)"},
            {"--model-mass-error", true,
             "F  the estimators' link masses off by up to +-F (0..0.2, drawn per link from the seed; default 0)"}};
  }

  nlohmann::json Run(const MissionOptions& options) override {
    if (!options.operator_input.empty())
      throw std::invalid_argument("mass-estimation has no operator: --operator applies to the TPO missions");
    const double mass = FlagNumber(options, "--mass", kDefaultMass, 0.5, 4.0, "kg");
    BimanualRig rig(options, options.data_dir / "worlds/bimanual_lab.xml",
                    {"block_x", "block_y", "block_z", "grip_true_left", "grip_true_right", "grip_est_left",
                     "grip_est_right", "grip_target", "mass_estimate"});
    const BimanualConfig& cfg = rig.config();
    const double initial_force = FlagNumber(options, "--initial-force", cfg.initial_force_n, 10.0, 150.0, "N");
    SimulatedRobot& robot = rig.robot();
    Simulation& sim = robot.sim();
    mjModel* m = sim.model();
    // The scene from the seed, within the world's documented ranges.
    std::mt19937_64 rng(options.seed);
    const int block_q = PlaceBlockOnTable(&sim, &rng, 1.3, 1.6);
    const int block = sim.BodyId("block");
    rig.SetBodyMass("block", mass);
    const double model_error = FlagNumber(options, "--model-mass-error", 0.0, 0.0, 0.2, "fraction");
    if (model_error > 0.0) rig.SetModelMassError(model_error, options.seed);
    mj_resetData(m, sim.data());
    sim.Forward();
    robot.SetJointPositions(robot.Posture("home", {{"head_pitch", -0.3}}));
    robot.SetStaticObstacleAvoidance(true);  // the arms keep off the table; the block is free
    rig.Start();

    // Judging only (simulator truth): where the block is, how hard each hand really squeezes.
    BimanualGraspPhases grasp(&rig, kBlockHalf, initial_force);
    const mjData* d = sim.data();
    const int left_hand = robot.BodyOfLink(robot.SiteFrame(cfg.left_site).link);
    const int right_hand = robot.BodyOfLink(robot.SiteFrame(cfg.right_site).link);
    auto block_pos = [&] { return Eigen::Vector3d(d->qpos[block_q], d->qpos[block_q + 1], d->qpos[block_q + 2]); };
    const double block_z0 = 0.925;
    double grasp_error_max_ratio = 0.0, max_lift = 0.0, slip = 0.0, weigh_rel = std::nan("");
    rig.SetCycleHook([&] {
      const Eigen::Vector3d b = block_pos();
      const Eigen::Matrix3d R_b = ObjectFrame(rig.left_position(), rig.right_position());
      const double tl = std::abs(ContactForceOn(m, d, block, left_hand).dot(R_b.col(1)));
      const double tr = std::abs(ContactForceOn(m, d, block, right_hand).dot(R_b.col(1)));
      const double f = grasp.force_target();
      if (grasp.holding_at_target())
        grasp_error_max_ratio = std::max(grasp_error_max_ratio, std::max(std::abs(tl - f), std::abs(tr - f)) / f);
      if (grasp.weighing()) {
        max_lift = std::max(max_lift, b.z() - block_z0);
        const double rel = b.z() - 0.5 * (rig.left_position().z() + rig.right_position().z());
        if (std::isnan(weigh_rel)) weigh_rel = rel;
        slip = std::max(slip, std::abs(rel - weigh_rel));
      }
      const Eigen::Vector2d n = grasp.NormalForces();
      rig.SetExtra({b.x(), b.y(), b.z(), tl, tr, n.x(), n.y(), f, grasp.mass_estimate()});
    });
    // The experiment [T 6.4.2]: reach, squeeze, lift, weigh, squeeze as required, put back.
    grasp.FindAndReach();
    grasp.Grasp();
    grasp.Weigh();
    grasp.SqueezeAsRequired();
    grasp.PutDown();
    grasp.Release();
    const double mass_estimate = grasp.mass_estimate(), f_required = grasp.required_force();

    // Judged from the simulator.
    const Eigen::Vector3d b = block_pos();
    const double block_speed = FreeBodySpeed(m, d, sim.JointId("block_free"));
    const int touching = robot.TouchingContactsWith(block);
    const double error = mass_estimate - mass;
    MissionChecks checks;
    rig.AddPhaseCheck(&checks);
    checks.Add("block_lifted_clear", max_lift >= 0.6 * cfg.lift_m,
               "block rose " + FormatMeasure(max_lift) + " m while weighed, expected >= " + FormatMeasure(0.6 * cfg.lift_m));
    checks.AddAtMost("no_slip_while_weighing", slip, 0.005, "m");
    checks.Add("mass_within_5_percent", std::abs(error) <= kMaxMassError * mass,
               "error " + FormatMeasure(error) + " kg of " + FormatMeasure(mass) + " kg");
    checks.Add("block_back_on_table", std::abs(b.z() - block_z0) < 0.01 && block_speed < 0.02 && touching == 0,
               "height " + FormatMeasure(b.z() - block_z0) + " m off, speed " + FormatMeasure(block_speed) +
                   ", robot contacts " + std::to_string(touching));
    nlohmann::json summary = rig.recorder().Summary(*this, checks);
    summary["mass_true_kg"] = mass;
    summary["mass_estimate_kg"] = mass_estimate;
    summary["mass_error_kg"] = error;
    summary["mass_error_ratio"] = error / mass;
    summary["mass_estimate_std_kg"] = grasp.mass_estimate_std();
    summary["mass_samples"] = grasp.mass_samples();
    summary["initial_force_n"] = initial_force;
    summary["model_mass_error"] = model_error;
    summary["grasp_force_target_n"] = f_required;
    summary["grasp_force_error_max_ratio"] = grasp_error_max_ratio;
    summary["block_max_lift_m"] = max_lift;
    summary["slip_while_weighing_m"] = slip;
    rig.AddSummary(&summary);
    auto plots = rig.StandardPlots();
    PlotSpec grip = TimePlot("Grasp force per hand: estimated (joint torques) and true (simulator), target", "[N]");
    grip.series = {{"grip_est_left", "left, estimated"}, {"grip_est_right", "right, estimated"},
                   {"grip_true_left", "left, true", true}, {"grip_true_right", "right, true", true},
                   {"grip_target", "target", true, "black"}};
    plots.emplace_back("grasp_force.png", grip);
    PlotSpec est = TimePlot("Mass estimate (running mean) and the block's height", "[kg], [m]");
    est.series = {{"mass_estimate", "mass estimate [kg]"}, {"block_z", "block z [m]"}};
    est.lines = {{mass, "true mass", "#2a9d2a"}};
    plots.emplace_back("mass_estimate.png", est);
    return rig.recorder().Finish(summary, plots);
  }
};

}  // namespace

std::unique_ptr<Mission> MakeMassEstimationMission() { return std::make_unique<MassEstimation>(); }

}  // namespace marionette
