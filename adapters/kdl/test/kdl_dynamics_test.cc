// marionette::core dynamics against Orocos KDL on the real CENTAURO URDF (read by our URDF reader
// for core, by kdl_parser for KDL): ChainIdSolver_RNE, ChainDynParam (mass, Coriolis, gravity) on
// both arm chains, and TreeIdSolver_RNE on the whole robot, to 1e-9 relative. The URDF is in the
// shared robot folder (MARIONETTE_TEST_SHARED_DIR); the tests skip when it is absent, as it is in
// users' clones. The URDF reader's inertial errors are checked on inline text.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "marionette/core/dynamics/rigid_body_dynamics.h"
#include "marionette/kdl/kdl_chain_dynamics.h"
#include "marionette/urdf/urdf_reader.h"

namespace marionette {
namespace {

std::filesystem::path CentauroUrdf() {
  return std::filesystem::path(MARIONETTE_TEST_SHARED_DIR) / "robots/centauro/centauro.urdf";
}

double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1e-9, b.cwiseAbs().maxCoeff());
}

Eigen::VectorXd Random(int n, double scale, std::mt19937_64* rng) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = u(*rng);
  return x;
}

class CentauroDynamics : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(CentauroUrdf()))
      GTEST_SKIP() << "CENTAURO URDF not found at " << CentauroUrdf() << " (the shared robot folder is not here)";
    model_ = ReadUrdfFile(CentauroUrdf()).model;
  }
  KinematicModel model_;
};

TEST_F(CentauroDynamics, ArmChainsMatchKdlChainIdSolverAndChainDynParam) {
  const Eigen::Vector3d gravity_B(0.4, -0.2, -9.8);  // the torso somewhat tilted
  for (const char* tip : {"arm1_8", "arm2_8"}) {
    const KinematicModel chain = ChainModel(model_, "torso_2", tip);
    KdlChainDynamics kdl = KdlChainDynamics::FromUrdfFile(CentauroUrdf(), "torso_2", tip, gravity_B);
    ASSERT_EQ(kdl.num_joints(), chain.num_q()) << tip;
    for (int i = 0; i < chain.num_q(); ++i) ASSERT_EQ(kdl.joint_names()[i], chain.joint(chain.movable_joints()[i]).name);
    ASSERT_NO_THROW(chain.CheckDynamics());
    DynamicsData data(chain);
    const int n = chain.num_q();
    std::mt19937_64 rng(3);
    Eigen::VectorXd tau(n), tau_kdl(n), c(n), c_kdl(n), g(n), g_kdl(n);
    Eigen::MatrixXd M(n, n), M_kdl(n, n);
    for (int trial = 0; trial < 30; ++trial) {
      const Eigen::VectorXd q = Random(n, 2.0, &rng), v = Random(n, 2.0, &rng), a = Random(n, 5.0, &rng);
      InverseDynamics(chain, q, v, a, gravity_B, &data, tau);
      kdl.InverseDynamics(q, v, a, &tau_kdl);
      EXPECT_LT(RelativeError(tau, tau_kdl), 1e-9) << tip << " trial " << trial;
      MassMatrix(chain, q, &data, M);
      kdl.MassMatrix(q, &M_kdl);
      EXPECT_LT(RelativeError(M, M_kdl), 1e-9) << tip << " trial " << trial;
      NonlinearEffects(chain, q, v, Eigen::Vector3d::Zero(), &data, c);
      kdl.Coriolis(q, v, &c_kdl);
      EXPECT_LT(RelativeError(c, c_kdl), 1e-9) << tip << " trial " << trial;
      GravityTorques(chain, q, gravity_B, &data, g);
      kdl.Gravity(q, &g_kdl);
      EXPECT_LT(RelativeError(g, g_kdl), 1e-9) << tip << " trial " << trial;
    }
  }
}

TEST_F(CentauroDynamics, WholeRobotMatchesKdlTreeIdSolver) {
  KdlTreeInverseDynamics kdl = KdlTreeInverseDynamics::FromUrdfFile(CentauroUrdf(), kStandardGravity);
  const int n = model_.num_q();
  ASSERT_EQ(static_cast<int>(kdl.joint_names().size()), n);
  std::vector<int> ours(n);  // KDL's q index -> ours
  for (int i = 0; i < n; ++i) ours[i] = model_.QIndex(kdl.joint_names()[i]);
  DynamicsData data(model_);
  std::mt19937_64 rng(5);
  Eigen::VectorXd tau(n), tau_kdl(n), q_kdl(n), v_kdl(n), a_kdl(n);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = Random(n, 2.0, &rng), v = Random(n, 2.0, &rng), a = Random(n, 5.0, &rng);
    for (int i = 0; i < n; ++i) {
      q_kdl[i] = q[ours[i]];
      v_kdl[i] = v[ours[i]];
      a_kdl[i] = a[ours[i]];
    }
    InverseDynamics(model_, q, v, a, kStandardGravity, &data, tau);
    kdl.InverseDynamics(q_kdl, v_kdl, a_kdl, &tau_kdl);
    Eigen::VectorXd tau_ours_in_kdl_order(n);
    for (int i = 0; i < n; ++i) tau_ours_in_kdl_order[i] = tau[ours[i]];
    EXPECT_LT(RelativeError(tau_ours_in_kdl_order, tau_kdl), 1e-9) << "trial " << trial;
  }
}

template <typename Function>
void ExpectErrorContaining(Function function, const std::vector<std::string>& parts) {
  try {
    function();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    for (const std::string& part : parts)
      EXPECT_NE(std::string(error.what()).find(part), std::string::npos) << error.what() << " lacks " << part;
    EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos) << error.what();
  }
}

std::string ArmUrdf(const std::string& arm_inertial) {
  return "<robot name='r'>\n<link name='base'/>\n<link name='arm'>" + arm_inertial +
         "</link>\n<joint name='j' type='continuous'><parent link='base'/><child link='arm'/></joint>\n</robot>";
}

TEST(UrdfInertials, ReadsMassCentreAndRotatedInertia) {
  const UrdfReadResult r = ReadUrdfString(ArmUrdf(
      "<inertial><origin xyz='0.1 0.2 0.3' rpy='0 0 1.5707963267948966'/><mass value='2.5'/>"
      "<inertia ixx='0.1' ixy='0' ixz='0' iyy='0.2' iyz='0' izz='0.25'/></inertial>"));
  const Link& arm = r.model.link(r.model.LinkIndex("arm"));
  ASSERT_TRUE(arm.has_inertia);
  EXPECT_DOUBLE_EQ(arm.inertia.mass, 2.5);
  EXPECT_LT((arm.inertia.com_L - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-15);
  // Rotated 90° about z: ixx and iyy swap.
  EXPECT_NEAR(arm.inertia.inertia_Cm_L(0, 0), 0.2, 1e-12);
  EXPECT_NEAR(arm.inertia.inertia_Cm_L(1, 1), 0.1, 1e-12);
  EXPECT_NO_THROW(r.model.CheckDynamics());
}

TEST(UrdfInertials, BadInertialsNameTheFileLineAndField) {
  ExpectErrorContaining([] { ReadUrdfString(ArmUrdf("<inertial><mass value='-1'/><inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial>"), "arm.urdf"); },
                        {"arm.urdf:3", "link 'arm'", "mass"});
  ExpectErrorContaining([] { ReadUrdfString(ArmUrdf("<inertial><inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial>"), "arm.urdf"); },
                        {"arm.urdf:3", "link 'arm'", "<mass"});
  ExpectErrorContaining([] { ReadUrdfString(ArmUrdf("<inertial><mass value='1'/><inertia ixx='1' ixy='0' iyy='1' iyz='0' izz='1'/></inertial>"), "arm.urdf"); },
                        {"arm.urdf:3", "'ixz'"});
  ExpectErrorContaining([] { ReadUrdfString(ArmUrdf("<inertial><mass value='1'/><inertia ixx='0.1' ixy='0' ixz='0' iyy='0.1' iyz='0' izz='0.5'/></inertial>"), "arm.urdf"); },
                        {"arm.urdf:3", "triangle inequality"});
  // No inertial at all: readable for kinematics; dynamics names the joint and the link.
  const UrdfReadResult r = ReadUrdfString(ArmUrdf(""), "arm.urdf");
  ExpectErrorContaining([&] { r.model.CheckDynamics(); }, {"joint 'j'", "link 'arm'", "no inertial"});
}

}  // namespace
}  // namespace marionette
