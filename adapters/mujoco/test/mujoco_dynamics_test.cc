// marionette::core dynamics (RNEA, CRBA, bias, gravity) against MuJoCo's own (mj_rne, mj_fullM,
// qfrc_bias) on the project's MJCF robots and on an MJCF with multi-joint bodies, anchored and
// referenced joints and rotated inertial frames: the model KinematicModelFromMujoco builds must
// give MuJoCo's numbers to 1e-9 relative.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "marionette/core/dynamics/rigid_body_dynamics.h"
#include "marionette/mujoco/mujoco_kinematics.h"
#include "marionette/mujoco/simulation.h"

namespace marionette {
namespace {

constexpr const char* kTrickyMjcf = R"(
<mujoco>
  <compiler autolimits="true" angle="radian"/>
  <option gravity="0.5 -0.3 -9.7"/>
  <worldbody>
    <body name="box" pos="3 0 0"><freejoint/><geom type="box" size=".1 .1 .1"/></body>
    <body name="base" pos="0.1 0.2 0.3" quat="0.9 0.1 0.2 0.3">
      <joint name="bx" type="slide" axis="1 0 0" armature="0.3"/>
      <joint name="by" type="slide" axis="0 1 0"/>
      <joint name="byaw" type="hinge" axis="0 0 1" armature="0.1"/>
      <geom type="sphere" size=".1" mass="4"/>
      <body name="link1" pos="0 0 0.5" euler="0.2 0.1 -0.3">
        <joint name="j1" type="hinge" axis="0 1 1" pos="0.05 0 0.1" range="-2 2" ref="0.3" armature="0.02"/>
        <inertial pos="0.2 0.01 -0.02" quat="0.8 0.2 -0.3 0.1" mass="1.3" diaginertia="0.02 0.015 0.01"/>
        <body name="link2" pos="0.4 0 0">
          <joint name="j2" type="slide" axis="0 0 1" ref="0.1" range="-0.5 0.5"/>
          <joint name="j3" type="hinge" axis="1 0 0" pos="0 0.1 0"/>
          <geom type="box" size=".05 .08 .03" pos="0.03 0 0.01" euler="0.3 0 0.2" mass="0.7"/>
          <body name="tool" pos="0.1 0 0" quat="0 1 0 0">
            <geom type="capsule" fromto="0 0 0 0.1 0.02 0" size=".02" mass="0.2"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>)";

double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1e-9, b.cwiseAbs().maxCoeff());
}

// Random states on the model's joints; every other MuJoCo dof (free objects) at rest.
void CheckAgainstMujoco(Simulation& sim, const std::string& root_body, int trials) {
  const MujocoKinematics k = KinematicModelFromMujoco(sim.model(), root_body);
  const KinematicModel& model = k.model;
  ASSERT_NO_THROW(model.CheckDynamics());
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  const int n = model.num_q();
  DynamicsData data(model);
  std::vector<int> dof(n);
  for (int i = 0; i < n; ++i) dof[i] = m->jnt_dofadr[k.mujoco_joint[i]];
  const Eigen::Vector3d gravity(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd q(n), v(n), a(n), tau(n), bias(n), g(n), p(n), ctv(n);
  Eigen::MatrixXd M(n, n), full(m->nv, m->nv);
  std::vector<mjtNum> rne(m->nv);
  for (int trial = 0; trial < trials; ++trial) {
    mj_resetData(m, d);
    for (int i = 0; i < n; ++i) {
      const int j = k.mujoco_joint[i];
      double lo = -1.5, hi = 1.5;
      if (m->jnt_limited[j]) {
        lo = std::max(lo, m->jnt_range[2 * j]);
        hi = std::min(hi, m->jnt_range[2 * j + 1]);
      }
      d->qpos[m->jnt_qposadr[j]] = lo + (hi - lo) * 0.5 * (1 + u(rng));
      d->qvel[dof[i]] = 2.0 * u(rng);
    }
    mj_forward(m, d);  // kinematics, com, velocities, qM, qfrc_bias
    ReadConfiguration(m, d, k, q);
    mju_zero(d->qacc, m->nv);  // mj_forward computed them from the forces; set ours instead
    for (int i = 0; i < n; ++i) {
      v[i] = d->qvel[dof[i]];
      a[i] = 5.0 * u(rng);
      d->qacc[dof[i]] = a[i];
    }
    mj_rne(m, d, 1, rne.data());
    mj_fullM(m, full.data(), d->qM);  // row-major n×n, symmetric
    InverseDynamics(model, q, v, a, gravity, &data, tau);
    NonlinearEffects(model, q, v, gravity, &data, bias);
    GravityTorques(model, q, gravity, &data, g);
    MassMatrix(model, q, &data, M);
    GeneralizedMomentum(model, q, v, &data, p, ctv);
    Eigen::VectorXd tau_mj(n), bias_mj(n), p_mj(n);
    Eigen::MatrixXd M_mj(n, n);
    for (int i = 0; i < n; ++i) {
      // mj_rne leaves the armature out: MuJoCo adds armature·q̈ in mj_inverse (it is in qM).
      tau_mj[i] = rne[dof[i]] + m->dof_armature[dof[i]] * a[i];
      bias_mj[i] = d->qfrc_bias[dof[i]];
      for (int r = 0; r < n; ++r) M_mj(i, r) = full(dof[i], dof[r]);
    }
    p_mj = M_mj * v;
    EXPECT_LT(RelativeError(M, M_mj), 1e-9) << "trial " << trial;
    EXPECT_LT(RelativeError(tau, tau_mj), 1e-9) << "trial " << trial;
    EXPECT_LT(RelativeError(bias, bias_mj), 1e-9) << "trial " << trial;
    EXPECT_LT(RelativeError(p, p_mj), 1e-9) << "trial " << trial;
    // Gravity alone: MuJoCo's bias at rest.
    mju_zero(d->qvel, m->nv);
    mj_forward(m, d);
    Eigen::VectorXd g_mj(n);
    for (int i = 0; i < n; ++i) g_mj[i] = d->qfrc_bias[dof[i]];
    EXPECT_LT(RelativeError(g, g_mj), 1e-9) << "trial " << trial;
  }
}

TEST(DynamicsAgainstMujoco, MultiJointBodiesAnchorsReferencesAndRotatedInertials) {
  Simulation sim = Simulation::LoadString(kTrickyMjcf, std::filesystem::temp_directory_path());
  CheckAgainstMujoco(sim, "", 20);
}

TEST(DynamicsAgainstMujoco, CentauroLikeRobotWholeBodyWithItsPlanarBase) {
  Simulation sim = Simulation::LoadFile(std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "worlds/centauro_empty.xml");
  CheckAgainstMujoco(sim, "base_link", 20);
}

TEST(DynamicsAgainstMujoco, AssistiveArm) {
  Simulation sim = Simulation::LoadFile(std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "worlds/assistive_table.xml");
  CheckAgainstMujoco(sim, "arm_base", 20);
}

}  // namespace
}  // namespace marionette
