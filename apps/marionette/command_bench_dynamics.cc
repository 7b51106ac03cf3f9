// `marionette bench dynamics`: RNEA and CRBA (plus gravity and Coriolis terms) of
// marionette::core on both arm chains and the whole robot, with Orocos KDL timed on the same
// chains and tree in the same run (ChainIdSolver_RNE, ChainDynParam, TreeIdSolver_RNE), printed
// as JSON with speedups (KDL time / ours).

#include <iostream>
#include <limits>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bench_timer.h"
#include "cli_args.h"
#include "commands.h"
#include "data_dir.h"
#include "marionette/core/dynamics/rigid_body_dynamics.h"
#include "marionette/missions/simulated_robot.h"
#include "marionette/urdf/urdf_reader.h"
#if MARIONETTE_WITH_KDL
#include "marionette/kdl/kdl_chain_dynamics.h"
#endif

namespace marionette::cli {
namespace {

using nlohmann::json;

struct State {
  Eigen::VectorXd q, v, a;
};

State RandomState(const KinematicModel& model, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = model.num_q();
  State s{model.NeutralConfiguration(), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    s.q[i] += 0.5 * u(rng);
    s.v[i] = u(rng);
    s.a[i] = 3.0 * u(rng);
  }
  s.q = s.q.cwiseMax(model.LowerLimits()).cwiseMin(model.UpperLimits());
  return s;
}

// One entry: ours and, when built with KDL, KDL's time and the speedup.
json Entry(const Timing& ours, const Timing* kdl) {
  json e = {{"ours", TimingJson(ours)}};
  if (kdl) {
    e["kdl"] = TimingJson(*kdl);
    e["speedup_vs_kdl"] = kdl->median_us / ours.median_us;
  }
  return e;
}

json BenchChain(const KinematicModel& robot, const std::string& base, const std::string& tip, double* worst_speedup) {
  const KinematicModel chain = ChainModel(robot, base, tip);
  chain.CheckDynamics();
  const int n = chain.num_q();
  const State s = RandomState(chain, 11);
  const Eigen::Vector3d g = kStandardGravity;
  DynamicsData data(chain);
  Eigen::VectorXd tau(n);
  Eigen::MatrixXd M(n, n);
  volatile double sink = 0.0;
  const Timing rnea = TimeCalls([&] {
    InverseDynamics(chain, s.q, s.v, s.a, g, &data, tau);
    sink = sink + tau[0];
  });
  const Timing crba = TimeCalls([&] {
    MassMatrix(chain, s.q, &data, M);
    sink = sink + M(0, 0);
  });
  const Timing gravity = TimeCalls([&] {
    GravityTorques(chain, s.q, g, &data, tau);
    sink = sink + tau[0];
  });
  const Timing coriolis = TimeCalls([&] {
    NonlinearEffects(chain, s.q, s.v, Eigen::Vector3d::Zero(), &data, tau);
    sink = sink + tau[0];
  });
  json out = {{"base", base}, {"tip", tip}, {"num_q", n}};
#if MARIONETTE_WITH_KDL
  KdlChainDynamics kdl(robot, base, tip, g);
  Eigen::VectorXd tau_k(n);
  Eigen::MatrixXd M_k(n, n);
  const Timing k_rnea = TimeCalls([&] {
    kdl.InverseDynamics(s.q, s.v, s.a, &tau_k);
    sink = sink + tau_k[0];
  });
  const Timing k_crba = TimeCalls([&] {
    kdl.MassMatrix(s.q, &M_k);
    sink = sink + M_k(0, 0);
  });
  const Timing k_gravity = TimeCalls([&] {
    kdl.Gravity(s.q, &tau_k);
    sink = sink + tau_k[0];
  });
  const Timing k_coriolis = TimeCalls([&] {
    kdl.Coriolis(s.q, s.v, &tau_k);
    sink = sink + tau_k[0];
  });
  // Same numbers, or the timing compares different work.
  InverseDynamics(chain, s.q, s.v, s.a, g, &data, tau);
  kdl.InverseDynamics(s.q, s.v, s.a, &tau_k);
  MassMatrix(chain, s.q, &data, M);
  kdl.MassMatrix(s.q, &M_k);
  // KDL has no armature: compare without it.
  Eigen::VectorXd armature(n);
  for (int i = 0; i < n; ++i) armature[i] = chain.joint(chain.movable_joints()[i]).armature;
  out["max_abs_difference_vs_kdl"] = {
      {"rnea", (tau - armature.cwiseProduct(s.a) - tau_k).cwiseAbs().maxCoeff()},
      {"crba", (M - Eigen::MatrixXd(armature.asDiagonal()) - M_k).cwiseAbs().maxCoeff()}};
  out["rnea"] = Entry(rnea, &k_rnea);
  out["crba"] = Entry(crba, &k_crba);
  out["gravity"] = Entry(gravity, &k_gravity);
  out["coriolis"] = Entry(coriolis, &k_coriolis);
  *worst_speedup = std::min({*worst_speedup, k_rnea.median_us / rnea.median_us, k_crba.median_us / crba.median_us});
#else
  out["rnea"] = Entry(rnea, nullptr);
  out["crba"] = Entry(crba, nullptr);
  out["gravity"] = Entry(gravity, nullptr);
  out["coriolis"] = Entry(coriolis, nullptr);
#endif
  return out;
}

json BenchWholeRobot(const KinematicModel& robot, double* worst_speedup) {
  const int n = robot.num_q();
  const State s = RandomState(robot, 13);
  DynamicsData data(robot);
  Eigen::VectorXd tau(n), p(n), ctv(n);
  Eigen::MatrixXd M(n, n);
  volatile double sink = 0.0;
  const Timing rnea = TimeCalls([&] {
    InverseDynamics(robot, s.q, s.v, s.a, kStandardGravity, &data, tau);
    sink = sink + tau[0];
  });
  const Timing crba = TimeCalls([&] {
    MassMatrix(robot, s.q, &data, M);
    sink = sink + M(0, 0);
  });
  const Timing momentum = TimeCalls([&] {
    GeneralizedMomentum(robot, s.q, s.v, &data, p, ctv);
    sink = sink + p[0];
  });
  json out = {{"num_q", n}, {"num_links", robot.num_links()}};
  out["crba"] = Entry(crba, nullptr);
  out["crba"]["note"] = "KDL has no tree mass matrix";
  out["generalized_momentum"] = Entry(momentum, nullptr);
#if MARIONETTE_WITH_KDL
  KdlTreeInverseDynamics kdl(robot, kStandardGravity);
  std::vector<int> ours(n);
  for (int i = 0; i < n; ++i) ours[i] = robot.QIndex(kdl.joint_names()[i]);
  Eigen::VectorXd qk(n), vk(n), ak(n), tau_k(n);
  for (int i = 0; i < n; ++i) {
    qk[i] = s.q[ours[i]];
    vk[i] = s.v[ours[i]];
    ak[i] = s.a[ours[i]];
  }
  const Timing k_rnea = TimeCalls([&] {
    kdl.InverseDynamics(qk, vk, ak, &tau_k);
    sink = sink + tau_k[0];
  });
  out["rnea"] = Entry(rnea, &k_rnea);
  // KDL has no armature: compare without it.
  InverseDynamics(robot, s.q, s.v, s.a, kStandardGravity, &data, tau);
  kdl.InverseDynamics(qk, vk, ak, &tau_k);
  double difference = 0.0;
  for (int i = 0; i < n; ++i) {
    const double armature = robot.joint(robot.movable_joints()[ours[i]]).armature * ak[i];
    difference = std::max(difference, std::abs(tau[ours[i]] - armature - tau_k[i]));
  }
  out["max_abs_difference_vs_kdl"] = {{"rnea", difference}};
  *worst_speedup = std::min(*worst_speedup, k_rnea.median_us / rnea.median_us);
#else
  out["rnea"] = Entry(rnea, nullptr);
#endif
  return out;
}

}  // namespace

int RunBenchDynamicsCommand(const std::vector<std::string>& argv) {
  const Args args = Parse(argv, {"--data", "--urdf", "--base", "--tips"}, {});
  if (args.help) {
    std::cout << R"(usage: marionette bench dynamics [--urdf FILE --base LINK --tips LINK,LINK] [--data DIR]

Times marionette::core rigid-body dynamics and Orocos KDL on the same chains and tree, in this
process on one core, and prints JSON:
  chains[]       per arm chain (base -> tip): rnea, crba, gravity, coriolis, each with ours,
                 kdl (ChainIdSolver_RNE, ChainDynParam) and speedup_vs_kdl (KDL time / ours)
  whole_robot    rnea (ours vs KDL TreeIdSolver_RNE), crba and generalized_momentum (ours)
  min_speedup_vs_kdl, meets_2x_target
Default robot: the CENTAURO-like MJCF robot, chains pelvis -> arm1_8 and pelvis -> arm2_8
(torso yaw and the 7 arm joints). --urdf benches any URDF (e.g. the real CENTAURO's) with the
chains --base -> each of --tips.
)";
    return 0;
  }
  KinematicModel robot;
  std::string source, base = "pelvis";
  std::vector<std::string> tips = {"arm1_8", "arm2_8"};
  if (args.Has("--urdf")) {
    source = args.Get("--urdf");
    robot = ReadUrdfFile(source).model;
    base = args.Get("--base", "torso_2");
  } else {
    const std::filesystem::path data = ResolveDataDir(args.Get("--data"));
    SimulatedRobot sim(data / "worlds/centauro_empty.xml", data / "robots/centauro_like/robot.yaml");
    robot = sim.model();
    source = (data / "robots/centauro_like").string();
  }
  if (args.Has("--tips")) {
    tips.clear();
    std::stringstream list(args.Get("--tips"));
    for (std::string tip; std::getline(list, tip, ',');)
      if (!tip.empty()) tips.push_back(tip);
    if (tips.empty()) throw std::invalid_argument("--tips: expected a comma-separated list of link names");
  }
  robot.CheckDynamics();
  double worst = std::numeric_limits<double>::infinity();
  json out = {{"robot", source}};
  out["chains"] = json::array();
  for (const std::string& tip : tips) out["chains"].push_back(BenchChain(robot, base, tip, &worst));
  out["whole_robot"] = BenchWholeRobot(robot, &worst);
#if MARIONETTE_WITH_KDL
  out["min_speedup_vs_kdl"] = worst;
  out["meets_2x_target"] = worst >= 2.0;
#endif
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace marionette::cli
