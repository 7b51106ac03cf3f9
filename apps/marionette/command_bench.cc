// `marionette bench kinematics`: timings of the kinematics/IK/physics/render stack, with KDL
// as the side-by-side baseline, printed as JSON.

#include <algorithm>
#include <chrono>
#include <iostream>
#include <random>

#include <nlohmann/json.hpp>

#include "bench_timer.h"
#include "cli_args.h"
#include "commands.h"
#include "data_dir.h"
#include "marionette/core/control/differential_ik.h"
#include "marionette/core/control/joint_velocity_bounds.h"
#include "marionette/config/tpo_config.h"
#include "marionette/core/tpo/tpo_controller.h"
#include "marionette/missions/simulated_robot.h"
#include "marionette/missions/tpo_setup.h"
#include "marionette/render/offscreen_renderer.h"
#if MARIONETTE_WITH_KDL
#include "marionette/kdl/kdl_chain_kinematics.h"
#endif

namespace marionette::cli {
namespace {

using nlohmann::json;

json BenchKinematics(const std::filesystem::path& data_dir) {
  SimulatedRobot robot(data_dir / "worlds/centauro_empty.xml", data_dir / "robots/centauro_like/robot.yaml");
  const KinematicModel& model = robot.model();
  const LinkFrame left = robot.SiteFrame(robot.config().end_effectors.at("left").site);
  const LinkFrame right = robot.SiteFrame(robot.config().end_effectors.at("right").site);
  const int left_flange = model.LinkIndex("arm1_8");
  const int right_flange = model.LinkIndex("arm2_8");
  KinematicData data(model);
  Eigen::VectorXd q = model.NeutralConfiguration();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int i = 0; i < q.size(); ++i) q[i] += u(rng);
  q = q.cwiseMax(model.LowerLimits()).cwiseMin(model.UpperLimits());
  Eigen::MatrixXd J_left(6, model.num_q()), J_right(6, model.num_q());
  volatile double sink = 0.0;

  json out;
  out["model"] = {{"num_q", model.num_q()}, {"num_links", model.num_links()}};
  // Ours: full-tree FK + both arms' flange Jacobians (the chains KDL computes below).
  const Timing ours = TimeCalls([&] {
    ForwardKinematics(model, q, &data);
    PointJacobian(model, data, left_flange, Eigen::Vector3d::Zero(), J_left);
    PointJacobian(model, data, right_flange, Eigen::Vector3d::Zero(), J_right);
    sink = sink + J_left(0, 5) + J_right(1, 5);
  }, 400, 200);
  out["fk_and_both_arm_jacobians"] = TimingJson(ours);

#if MARIONETTE_WITH_KDL
  // KDL on the same chains: pelvis → arm1_8 and pelvis → arm2_8 (torso yaw + 7 arm joints).
  KdlChainKinematics kdl_left(model, "pelvis", "arm1_8"), kdl_right(model, "pelvis", "arm2_8");
  auto chain_q = [&](const KdlChainKinematics& chain) {
    Eigen::VectorXd qc(chain.num_joints());
    for (int i = 0; i < chain.num_joints(); ++i) qc[i] = q[model.QIndex(chain.joint_names()[i])];
    return qc;
  };
  const Eigen::VectorXd ql = chain_q(kdl_left), qr = chain_q(kdl_right);
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  Eigen::Matrix<double, 6, Eigen::Dynamic> Jl(6, kdl_left.num_joints()), Jr(6, kdl_right.num_joints());
  const Timing kdl = TimeCalls([&] {
    kdl_left.FkAndJacobian(ql, &R, &p, &Jl);
    kdl_right.FkAndJacobian(qr, &R, &p, &Jr);
    sink = sink + Jl(0, 1) + Jr(0, 1);
  }, 400, 200);
  out["kdl_fk_and_both_arm_jacobians"] = TimingJson(kdl);
  out["kdl_chains"] = {{"left", {kdl_left.base_link(), kdl_left.tip_link(), kdl_left.num_joints()}},
                       {"right", {kdl_right.base_link(), kdl_right.tip_link(), kdl_right.num_joints()}}};
  out["ratio_ours_over_kdl"] = ours.median_us / kdl.median_us;
  out["speedup_vs_kdl"] = kdl.median_us / ours.median_us;
#endif

  // One whole-body IK step: both end-effector tasks (6 rows each), posture, bounds; at the
  // home posture (typical) and at the random configuration above (joints near their limits,
  // so the SNS saturation rounds run).
  WholeBodyController& wb = robot.controller();
  DifferentialIk ik(model, wb.params().ik, 4);
  Eigen::VectorXd lower(model.num_q()), upper(model.num_q()), qdot(model.num_q());
  Eigen::VectorXd previous = Eigen::VectorXd::Zero(model.num_q());
  const Eigen::VectorXd posture = Eigen::VectorXd::Constant(model.num_q(), 0.05);
  const Eigen::VectorXd weights = Eigen::VectorXd::Ones(model.num_q());
  const Eigen::VectorXd q_lower = model.LowerLimits(), q_upper = model.UpperLimits();
  Eigen::VectorXd q_home = q;
  for (std::size_t i = 0; i < wb.params().io_joint_q.size(); ++i)
    q_home[wb.params().io_joint_q[i]] = robot.config().Posture("home")[static_cast<Eigen::Index>(i)];
  for (const auto& [label, q_ik] : {std::pair<std::string, Eigen::VectorXd>{"ik_step", q_home},
                                    std::pair<std::string, Eigen::VectorXd>{"ik_step_near_limits", q}}) {
    long saturated = 0, solves = 0;
    previous.setZero();
    const Timing ik_step = TimeCalls([&] {
      ForwardKinematics(model, q_ik, &data);
      ComputeJointVelocityBounds(wb.params().bounds, q_lower, q_upper, wb.params().velocity_limit,
                                 wb.params().acceleration_limit, q_ik, previous, lower, upper);
      ik.ClearTasks();
      CartesianTask task;
      task.priority = 1;
      task.link = left.link;
      task.p_LP = left.X_LP.translation;
      task.velocity << 0.1, 0.05, -0.02, 0.1, 0.0, 0.0;
      ik.AddTask(task);
      task.link = right.link;
      task.p_LP = right.X_LP.translation;
      task.velocity << -0.1, 0.05, 0.03, 0.0, 0.2, 0.0;
      ik.AddTask(task);
      ik.SetPosture(posture, weights);
      saturated += ik.Solve(data, lower, upper, qdot).saturated_joints;
      ++solves;
      previous = qdot;  // steady state: the acceleration bound is relative to the last solution
      sink = sink + qdot[3];
    }, 200, 20);
    out[label] = TimingJson(ik_step);
    out[label]["mean_saturated_joints"] = static_cast<double>(saturated) / solves;
    out[label]["tasks"] = "FK + bounds + 2 x 6-D end-effector tasks + posture, all " +
                          std::to_string(model.num_q()) + " joints";
  }

  // Physics + control, headless, no camera: the whole-body controller holding both hands still.
  robot.SetJointPositions(robot.config().Posture("home"));
  const double sim_seconds = 3.0;
  const int steps = static_cast<int>(sim_seconds / robot.dt());
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) {
    robot.BeginCycle();
    CartesianTask hold;
    hold.priority = 1;
    hold.link = right.link;
    hold.p_LP = right.X_LP.translation;
    hold.velocity << 0.02 * std::sin(k * 1e-3), 0, 0, 0, 0, 0;
    robot.controller().ik().AddTask(hold);
    robot.EndCycle();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out["physics_and_control"] = {{"sim_time_s", sim_seconds}, {"wall_time_s", wall},
                                {"real_time_factor", sim_seconds / wall},
                                {"us_per_cycle", wall / steps * 1e6}};

  // RGB-D rendering of the head camera.
  try {
    // Sensor settings: no anti-aliasing (exact per-pixel depth), no shadows/reflections/skybox.
    OffscreenRendererOptions sensor;
    sensor.multisamples = 0;
    sensor.skybox = false;  // one pass: colour and depth together
    OffscreenRenderer renderer(robot.sim().model(), sensor);
    RgbdFrame frame;
    for (const auto& [w, h] : {std::pair{640, 480}, std::pair{1280, 720}}) {
      const Timing render = TimeCalls([&] { renderer.RenderCamera(robot.sim().data(), "head_camera", w, h, true, &frame); }, 20, 3);
      out["render_rgbd_" + std::to_string(w) + "x" + std::to_string(h)] = {{"median_ms", render.median_us / 1000},
                                                                           {"p99_ms", render.p99_us / 1000}};
    }
  } catch (const std::exception& e) {
    out["render_error"] = e.what();
  }
  out["targets"] = {{"fk_jacobians_speedup_vs_kdl_min", 2.0}, {"ik_step_median_us_max", 50.0},
                    {"physics_real_time_factor_min", 5.0}, {"render_640x480_ms_max", 15.0}};
  (void)sink;
  return out;
}

// TPO: latency from a wrist sample to the joint command written to RobotIo, in process, with
// both inputs active on the two end-effectors of the CENTAURO-like robot.
json BenchTpo(const std::filesystem::path& data_dir) {
  SimulatedRobot robot(data_dir / "worlds/centauro_empty.xml", data_dir / "robots/centauro_like/robot.yaml");
  robot.SetJointPositions(robot.config().Posture("home"));
  TpoController tpo(robot.model(), ResolveTpoConfig(LoadTpoConfig(data_dir / "robots/centauro_like/tpo.yaml"), robot));
  WholeBodyController& wb = robot.controller();
  robot.BeginCycle();
  for (InputSide side : {InputSide::kLeft, InputSide::kRight})
    tpo.HandleEvent({0.0, side, OperatorEventType::kActivate}, wb.data());
  const int cycles = 20000;
  std::vector<double> latency_us, cycle_us;
  latency_us.reserve(cycles);
  cycle_us.reserve(cycles);
  for (int k = 0; k < cycles; ++k) {
    const double t = k * robot.dt();
    const double phase = 2 * M_PI * 0.25 * t;
    robot.BeginCycle();
    const auto start = std::chrono::steady_clock::now();
    // A new sample from each tracker (100 Hz in reality; every cycle here, the worst case).
    for (InputSide side : {InputSide::kLeft, InputSide::kRight}) {
      WristPoseSample sample;
      sample.t = t;
      sample.side = side;
      sample.X_OI.translation = Eigen::Vector3d(0.15 * std::sin(phase), 0.1 * std::cos(phase), 0.1 * std::sin(2 * phase));
      tpo.HandleSample(sample);
    }
    tpo.Step(t, wb.q(), &wb);
    const IkResult ik = robot.controller().Solve(&robot.command());
    robot.io().Write(robot.command());
    const auto written = std::chrono::steady_clock::now();
    tpo.AfterSolve(wb);
    (void)ik;
    latency_us.push_back(std::chrono::duration<double, std::micro>(written - start).count());
    robot.StepHolding();
    cycle_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  auto percentile = [](std::vector<double> v, double p) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()))];
  };
  return {{"sample_to_command_latency_us", {{"p50", percentile(latency_us, 0.5)}, {"p99", percentile(latency_us, 0.99)},
                                            {"max", percentile(latency_us, 1.0)}}},
          {"tpo_cycle_with_physics_us", {{"p50", percentile(cycle_us, 0.5)}, {"p99", percentile(cycle_us, 0.99)}}},
          {"cycles", cycles},
          {"setup", "CENTAURO-like, both inputs active on left_ee/right_ee (postural), one sample per input per cycle"},
          {"thesis_latency_ms", {{"left", 29.30}, {"right", 28.48}, {"note", "camera sample to command over Wi-Fi"}}}};
}

}  // namespace

int RunBenchCommand(const std::vector<std::string>& argv) {
  if (!argv.empty() && argv[0] == "bt") return RunBenchBtCommand({argv.begin() + 1, argv.end()});
  if (!argv.empty() && argv[0] == "laser") return RunBenchLaserCommand({argv.begin() + 1, argv.end()});
  if (!argv.empty() && argv[0] == "dynamics") return RunBenchDynamicsCommand({argv.begin() + 1, argv.end()});
  if (!argv.empty() && argv[0] == "plan") return RunBenchPlanCommand({argv.begin() + 1, argv.end()});
  const Args args = Parse(argv, {"--data"}, {});
  if (args.help || args.positional.empty()) {
    std::cout << R"(usage: marionette bench kinematics|tpo|bt|laser|dynamics|plan [--data DIR]

Prints JSON timings measured in this process, on one core:
  fk_and_both_arm_jacobians      our FK of the whole CENTAURO-like tree + both arms' Jacobians
  kdl_fk_and_both_arm_jacobians  KDL on the same chains (pelvis -> arm1_8, pelvis -> arm2_8)
  ratio_ours_over_kdl            < 0.5 means at least 2x faster than KDL
  ik_step                        one whole-body IK step (FK, bounds, two 6-D tasks, posture)
  physics_and_control            real-time factor of 1 kHz physics + control, no camera
  render_rgbd_WxH                head-camera colour + depth rendering
tpo:
  sample_to_command_latency_us   wrist sample in -> joint command written to RobotIo (TPO Suit
                                 processing, control node, whole-body IK), p50/p99/max
  tpo_cycle_with_physics_us      the same plus one physics step
)";
    return args.help ? 0 : 2;
  }
  const std::string& which = args.positional[0];
  if (which == "kinematics") {
    std::cout << BenchKinematics(ResolveDataDir(args.Get("--data"))).dump(2) << "\n";
  } else if (which == "tpo") {
    std::cout << BenchTpo(ResolveDataDir(args.Get("--data"))).dump(2) << "\n";
  } else {
    throw std::invalid_argument("bench: unknown benchmark '" + which + "', expected kinematics, tpo, bt, laser, dynamics or plan");
  }
  return 0;
}

}  // namespace marionette::cli
