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
#include "bimanual_rig.h"
#include "marionette/mujoco/contacts.h"

namespace marionette {
namespace {

const Eigen::Vector3d kBlockHalf(0.125, 0.20, 0.125);  // the block's known size (catalogue), m
constexpr double kGraspAbove = 0.09;      // m above the block centre (forearms above the table)
constexpr double kSideGap = 0.01;
constexpr double kAheadClearance = 0.15;  // m in front of the block's face while widening
constexpr double kHeightTolerance = 0.03; // m, hands' height at the sides         // m between each hand and its face before the squeeze
constexpr double kLiftSpeed = 0.04;       // m/s
constexpr double kLowerSpeed = 0.03;      // m/s
constexpr double kOpenSpeed = 0.05;       // m/s
constexpr double kSettled = 0.03;         // the squeeze has settled within this of its target
constexpr double kSettledMin_n = 0.3;     // ... or within this, for light objects
constexpr double kSettleHold_s = 0.5;     // ... for this long
constexpr double kMaxMassError = 0.05;    // of the true mass, for success
constexpr double kDefaultMass = 1.958;    // kg, the thesis's wooden block

Eigen::Vector3d Clamp(const Eigen::Vector3d& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm ? Eigen::Vector3d(v * (max_norm / n)) : v;
}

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
            {"--initial-force", true, "N  the squeeze before the mass is known, 10..150 (default bimanual.yaml's)"}};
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
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    const int table = sim.BodyId("block_table"), block = sim.BodyId("block");
    m->body_pos[3 * table + 0] = uniform(1.3, 1.6);
    m->body_pos[3 * table + 1] = uniform(-0.1, 0.1);
    const int block_q = m->jnt_qposadr[sim.JointId("block_free")];
    const double yaw = uniform(-0.15, 0.15);
    m->qpos0[block_q + 0] = m->body_pos[3 * table] - uniform(0.14, 0.16);
    m->qpos0[block_q + 1] = m->body_pos[3 * table + 1] + uniform(-0.05, 0.05);
    m->qpos0[block_q + 2] = 0.926;
    m->qpos0[block_q + 3] = std::cos(yaw / 2);
    m->qpos0[block_q + 4] = m->qpos0[block_q + 5] = 0.0;
    m->qpos0[block_q + 6] = std::sin(yaw / 2);
    rig.SetBodyMass("block", mass);
    mj_resetData(m, sim.data());
    sim.Forward();
    robot.SetJointPositions(robot.Posture("home", {{"head_pitch", -0.3}}));
    robot.SetStaticObstacleAvoidance(true);  // the arms keep off the table; the block is free
    rig.Start();

    // Judging only (simulator truth): where the block is, how hard each hand really squeezes.
    const mjData* d = sim.data();
    const int left_hand = robot.BodyOfLink(robot.SiteFrame(cfg.left_site).link);
    const int right_hand = robot.BodyOfLink(robot.SiteFrame(cfg.right_site).link);
    auto block_pos = [&] { return Eigen::Vector3d(d->qpos[block_q], d->qpos[block_q + 1], d->qpos[block_q + 2]); };
    const double block_z0 = 0.925;
    CooperativeTransport law(cfg.grasp);
    MassEstimator estimator(cfg.grasp.gravity);
    Eigen::Matrix3d R_b = Eigen::Matrix3d::Identity();
    double f_target = initial_force, mass_estimate = 0.0;
    double grasp_error_max_ratio = 0.0, max_lift = 0.0, slip = 0.0, estimate_start_rel = 0.0;
    bool judging_grip = false, weighing = false;
    auto true_grip = [&](int hand) {  // normal force the block exerts on the hand, along ±y_b
      const Eigen::Vector3d f = ContactForceOn(m, d, block, hand);
      return std::abs(f.dot(R_b.col(1)));
    };
    rig.SetCycleHook([&] {
      const Eigen::Vector3d b = block_pos();
      R_b = ObjectFrame(rig.left_position(), rig.right_position());
      const double tl = true_grip(left_hand), tr = true_grip(right_hand);
      if (judging_grip)
        grasp_error_max_ratio = std::max(grasp_error_max_ratio, std::max(std::abs(tl - f_target), std::abs(tr - f_target)) / f_target);
      if (weighing) {
        max_lift = std::max(max_lift, b.z() - block_z0);
        const double rel = b.z() - 0.5 * (rig.left_position().z() + rig.right_position().z());
        slip = std::max(slip, std::abs(rel - estimate_start_rel));
      }
      rig.SetExtra({b.x(), b.y(), b.z(), tl, tr, rig.left_force().dot(R_b.col(1)), -rig.right_force().dot(R_b.col(1)),
                    f_target, mass_estimate});
    });

    // 1. Find the block by its marker.
    std::optional<ObjectEstimate> object;
    int cycle = 0;
    rig.RunPhase("find the marker", 3.0, [&](BimanualCommand*) {
      if (cycle++ % 50 == 0) object = rig.LookForObject(kBlockHalf);
      return object && object->detections >= 5;
    });
    // 2. Both hands to the block's sides: first wide of them, then just off the faces.
    // `ahead`: how far in front of the block's centre (along the robot's x), `gap`: how far out
    // of its faces.
    auto goals = [&](double ahead, double gap, Eigen::Vector3d* left, Eigen::Vector3d* right) {
      const Eigen::Vector3d c = object->centre_W + Eigen::Vector3d(0, 0, kGraspAbove) - ahead * rig.R_WB().col(0);
      *left = c + object->grasp_axis_W * (kBlockHalf.y() + cfg.left_contact_offset_m + gap);
      *right = c - object->grasp_axis_W * (kBlockHalf.y() + cfg.right_contact_offset_m + gap);
    };
    auto approach = [&](const std::string& name, double ahead, double gap, double speed, double tolerance) {
      rig.RunPhase(name, 25.0, [&, ahead, gap, speed, tolerance](BimanualCommand* c) {
        Eigen::Vector3d gl, gr;
        goals(ahead, gap, &gl, &gr);
        const Eigen::Vector3d el = gl - rig.left_position(), er = gr - rig.right_position();
        // Horizontally within `tolerance`; in height within kHeightTolerance (the faces are
        // tall; the gripper's jaws come near the table top, where collision avoidance slows it).
        auto there = [&](const Eigen::Vector3d& e) { return e.head<2>().norm() < tolerance && std::abs(e.z()) < kHeightTolerance; };
        if (there(el) && there(er)) return true;
        *c = rig.SplitWithVtr(Clamp(cfg.approach_gain * el, speed), Clamp(cfg.approach_gain * er, speed));
        return false;
      });
    };
    if (object) {
      // Widen first, in front of the block; then forward beside it; then in to its faces.
      approach("open the arms in front of the block", kBlockHalf.x() + kAheadClearance, cfg.widen_m, cfg.approach_speed, 0.03);
      approach("hands wide of the block's sides", 0.0, cfg.widen_m, cfg.approach_speed, 0.015);
      approach("hands at the block's sides", 0.0, kSideGap, 0.5 * cfg.approach_speed, 0.006);
    }
    // 3. Zero the force estimate with the hands free, then squeeze to the initial force.
    rig.Hold("settle the hands", 0.6);
    rig.TareForces();
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    auto squeeze = [&](BimanualCommand* c, const Eigen::Vector3d& xdot, bool stiff) {
      const HandVelocities v = law.Velocities(xdot, f_target, rig.left_force(), rig.right_force(), rig.left_position(),
                                              rig.right_position(), rig.R_WB(), stiff);
      c->left = v.left;
      c->right = v.right;
    };
    auto normal_forces = [&] {
      const Eigen::Matrix3d R = ObjectFrame(rig.left_position(), rig.right_position());
      return Eigen::Vector2d(rig.left_force().dot(R.col(1)), -rig.right_force().dot(R.col(1)));
    };
    double held_since = -1.0;
    rig.RunPhase("squeeze to the initial force", 10.0, [&](BimanualCommand* c) {
      const Eigen::Vector2d n = normal_forces();
      const bool reached = n.minCoeff() >= 0.95 * f_target;
      if (!reached) held_since = -1.0;
      else if (held_since < 0) held_since = sim.time();
      if (reached && sim.time() - held_since >= 0.3) return true;
      squeeze(c, zero, false);
      return false;
    });
    // 4. Lift, settle, weigh.
    law.Start(rig.left_position(), rig.right_position(), rig.R_WB());
    const double hands_z0 = 0.5 * (rig.left_position().z() + rig.right_position().z());
    rig.RunPhase("lift", 5.0, [&](BimanualCommand* c) {
      if (0.5 * (rig.left_position().z() + rig.right_position().z()) - hands_z0 >= cfg.lift_m) return true;
      squeeze(c, Eigen::Vector3d(0, 0, kLiftSpeed), true);
      return false;
    });
    double until = sim.time() + 0.5;
    rig.RunPhase("let it settle in the hands", 1.5, [&](BimanualCommand* c) {
      squeeze(c, zero, true);
      return sim.time() >= until;
    });
    estimate_start_rel = block_pos().z() - 0.5 * (rig.left_position().z() + rig.right_position().z());
    weighing = true;
    rig.RunPhase("estimate the mass", 2.0 + cfg.mass_samples * robot.dt(), [&](BimanualCommand* c) {
      estimator.Add(rig.left_force(), rig.right_force());
      mass_estimate = estimator.mass_kg();
      squeeze(c, zero, true);
      return estimator.samples() >= cfg.mass_samples;
    });
    weighing = false;
    // 5. The grasp force the estimated mass needs: ramped in force_ramp_s, then held until the
    // estimated squeeze has settled within kSettled of it for kSettleHold_s (judged then).
    const double f_required = RequiredGraspForce(cfg.grasp, mass_estimate);
    const double ramp_start = sim.time();
    double settled_since = -1.0;
    rig.RunPhase("squeeze with the required force", cfg.force_ramp_s + 20.0, [&](BimanualCommand* c) {
      const double s = cfg.force_ramp_s > 0 ? std::min(1.0, (sim.time() - ramp_start) / cfg.force_ramp_s) : 1.0;
      f_target = initial_force + s * (f_required - initial_force);
      const Eigen::Vector2d n = normal_forces();
      const bool settled = s >= 1.0 && (n.array() - f_required).abs().maxCoeff() <= std::max(kSettled * f_required, kSettledMin_n);
      if (!settled) settled_since = -1.0;
      else if (settled_since < 0) settled_since = sim.time();
      judging_grip = settled;
      if (settled && sim.time() - settled_since >= kSettleHold_s) return true;
      squeeze(c, zero, true);
      return false;
    });
    judging_grip = false;
    // 6. Down until the table carries it, release, hands away.
    held_since = -1.0;
    rig.RunPhase("put it down", 8.0, [&](BimanualCommand* c) {
      const double load = -(rig.left_force().z() + rig.right_force().z());
      const bool resting = load < 0.3 * mass_estimate * cfg.grasp.gravity;
      if (!resting) held_since = -1.0;
      else if (held_since < 0) held_since = sim.time();
      if (resting && sim.time() - held_since >= 0.15) return true;
      squeeze(c, Eigen::Vector3d(0, 0, -kLowerSpeed), true);
      return false;
    });
    until = sim.time() + 1.5;
    rig.RunPhase("let go", 2.5, [&](BimanualCommand* c) {
      const Eigen::Matrix3d R = ObjectFrame(rig.left_position(), rig.right_position());
      c->left = kOpenSpeed * R.col(1);
      c->right = -kOpenSpeed * R.col(1);
      return sim.time() >= until;
    });
    rig.Hold("hands still", 1.0);

    // Judged from the simulator.
    const Eigen::Vector3d b = block_pos();
    const int m_block_q = m->jnt_dofadr[sim.JointId("block_free")];
    double block_speed = 0.0;
    for (int i = 0; i < 6; ++i) block_speed = std::max(block_speed, std::abs(d->qvel[m_block_q + i]));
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
    summary["mass_estimate_std_kg"] = estimator.std_kg();
    summary["mass_samples"] = estimator.samples();
    summary["initial_force_n"] = initial_force;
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
