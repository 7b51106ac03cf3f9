// Rigid-body dynamics on hand-built trees, each quantity checked against an independent route:
// the mass matrix and gravity torques from the links' centre-of-mass Jacobians (PointJacobian),
// the Coriolis terms from finite differences of M (Lagrange's equations), RNEA against
// M q̈ + C q̇ + g, and the analytic pendulum. The comparisons with KDL and MuJoCo are in
// adapters/test (kdl_dynamics_test, mujoco_dynamics_test).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "marionette/core/dynamics/rigid_body_dynamics.h"
#include "test_robots.h"

namespace marionette {
namespace {

// A physically valid random inertial: principal moments satisfying the triangle inequality,
// rotated by a random rotation, with a random centre of mass.
LinkInertia RandomInertia(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  LinkInertia in;
  in.mass = 0.5 + 3.0 * u(rng);
  in.com_L = Eigen::Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) * 0.3;
  const double a = 0.01 + 0.05 * u(rng), b = 0.01 + 0.05 * u(rng);
  const double c = std::abs(a - b) + (a + b - std::abs(a - b)) * u(rng);  // |a-b| <= c <= a+b
  const Eigen::Matrix3d R = Eigen::Quaterniond::UnitRandom().toRotationMatrix();
  in.inertia_Cm_L = R * Eigen::Vector3d(a, b, c).asDiagonal() * R.transpose();
  return in;
}

// Rebuilds `source` with random inertials on every link but the root, and armature on every
// other movable joint.
KinematicModel WithInertias(const KinematicModel& source, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::srand(static_cast<unsigned>(seed));  // Quaterniond::UnitRandom
  KinematicModelBuilder b;
  for (const Link& link : source.links()) b.AddLink(link.name);
  for (int j : source.topological_joints()) {
    Joint joint = source.joint(j);
    if (joint.is_movable() && joint.q_index % 2 == 1) joint.armature = 0.05 * (1 + joint.q_index);
    b.AddJoint(joint, source.link(joint.parent_link).name, source.link(joint.child_link).name);
  }
  for (int l = 0; l < source.num_links(); ++l)
    if (l != source.root_link()) b.SetLinkInertia(l, RandomInertia(rng));
  return std::move(b).Build();
}

// M from the links' Jacobians: Σ m Jcᵀ Jc + Jωᵀ I_R Jω, plus armature.
Eigen::MatrixXd MassMatrixFromJacobians(const KinematicModel& model, const Eigen::VectorXd& q) {
  KinematicData kd(model);
  ForwardKinematics(model, q, &kd);
  const int n = model.num_q();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n), J(6, n);
  for (int l = 0; l < model.num_links(); ++l) {
    const LinkInertia& in = model.link(l).inertia;
    PointJacobian(model, kd, l, in.com_L, J);
    const Eigen::Matrix3d R = kd.X_RL[l].rotation;
    M += in.mass * J.topRows<3>().transpose() * J.topRows<3>() +
         J.bottomRows<3>().transpose() * (R * in.inertia_Cm_L * R.transpose()) * J.bottomRows<3>();
  }
  for (int i = 0; i < n; ++i) M(i, i) += model.joint(model.movable_joints()[i]).armature;
  return M;
}

struct Case {
  KinematicModel model;
  Eigen::VectorXd q, v, a;
};

Case MakeCase(const KinematicModel& source, std::uint64_t seed) {
  Case c{WithInertias(source, seed), {}, {}, {}};
  std::mt19937_64 rng(seed + 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = c.model.num_q();
  c.q = c.v = c.a = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    c.q[i] = 0.8 * u(rng);
    c.v[i] = 1.5 * u(rng);
    c.a[i] = 3.0 * u(rng);
  }
  return c;
}

std::vector<Case> Cases() {
  std::vector<Case> cases;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    cases.push_back(MakeCase(testing::BranchingRobot(), seed));
    cases.push_back(MakeCase(testing::PlanarBaseRobot(), seed));
  }
  return cases;
}

double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

TEST(Dynamics, MassMatrixEqualsTheSumOverLinksOfTheirJacobianInertias) {
  for (Case& c : Cases()) {
    DynamicsData data(c.model);
    Eigen::MatrixXd M(c.model.num_q(), c.model.num_q());
    MassMatrix(c.model, c.q, &data, M);
    EXPECT_LT(RelativeError(M, MassMatrixFromJacobians(c.model, c.q)), 1e-12);
    EXPECT_LT(RelativeError(M, M.transpose()), 1e-15);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
  }
}

TEST(Dynamics, GravityTorquesAreMinusTheLinksWeightsThroughTheirJacobians) {
  const Eigen::Vector3d g(0.3, -0.2, -9.81);
  for (Case& c : Cases()) {
    DynamicsData data(c.model);
    const int n = c.model.num_q();
    Eigen::VectorXd tau(n), expected = Eigen::VectorXd::Zero(n);
    GravityTorques(c.model, c.q, g, &data, tau);
    KinematicData kd(c.model);
    ForwardKinematics(c.model, c.q, &kd);
    Eigen::MatrixXd J(3, n);
    for (int l = 0; l < c.model.num_links(); ++l) {
      PointLinearJacobian(c.model, kd, l, c.model.link(l).inertia.com_L, J);
      expected -= J.transpose() * (c.model.link(l).inertia.mass * g);
    }
    EXPECT_LT(RelativeError(tau, expected), 1e-12);
  }
}

TEST(Dynamics, InverseDynamicsIsMassMatrixTimesAccelerationPlusNonlinearEffects) {
  for (Case& c : Cases()) {
    DynamicsData data(c.model);
    const int n = c.model.num_q();
    Eigen::VectorXd tau(n), h(n);
    Eigen::MatrixXd M(n, n);
    InverseDynamics(c.model, c.q, c.v, c.a, kStandardGravity, &data, tau);
    NonlinearEffects(c.model, c.q, c.v, kStandardGravity, &data, h);
    MassMatrix(c.model, c.q, &data, M);
    EXPECT_LT(RelativeError(tau, M * c.a + h), 1e-12);
  }
}

// Lagrange: C q̇ = Ṁ q̇ − ½ ∂(q̇ᵀ M q̇)/∂q, and (Christoffel) Cᵀ q̇ = ½ ∂(q̇ᵀ M q̇)/∂q; both from
// central differences of M.
TEST(Dynamics, CoriolisTermsMatchLagrangesEquationsFromFiniteDifferencesOfTheMassMatrix) {
  const double eps = 1e-6;
  for (Case& c : Cases()) {
    DynamicsData data(c.model);
    const int n = c.model.num_q();
    Eigen::MatrixXd Mp(n, n), Mm(n, n);
    auto M_at = [&](const Eigen::VectorXd& q, Eigen::MatrixXd* M) { MassMatrix(c.model, q, &data, *M); };
    M_at(c.q + eps * c.v, &Mp);
    M_at(c.q - eps * c.v, &Mm);
    const Eigen::VectorXd Mdot_v = (Mp - Mm) / (2 * eps) * c.v;
    Eigen::VectorXd dT(n);  // ½ ∂(q̇ᵀMq̇)/∂q_i
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd dq = Eigen::VectorXd::Zero(n);
      dq[i] = eps;
      M_at(c.q + dq, &Mp);
      M_at(c.q - dq, &Mm);
      dT[i] = 0.5 * c.v.dot((Mp - Mm) / (2 * eps) * c.v);
    }
    Eigen::VectorXd Cv(n), p(n), CTv(n);
    NonlinearEffects(c.model, c.q, c.v, Eigen::Vector3d::Zero(), &data, Cv);
    EXPECT_LT(RelativeError(Cv, Mdot_v - dT), 1e-7);
    GeneralizedMomentum(c.model, c.q, c.v, &data, p, CTv);
    EXPECT_LT(RelativeError(CTv, dT), 1e-7);
    Eigen::MatrixXd M(n, n);
    MassMatrix(c.model, c.q, &data, M);
    EXPECT_LT(RelativeError(p, M * c.v), 1e-12);
  }
}

// A point mass m on a massless rod of length l, hinge about y, gravity along −z:
// τ = m l² q̈ + m g l cos q (q = 0: rod along +x).
TEST(Dynamics, PendulumMatchesItsTextbookEquation) {
  KinematicModelBuilder b;
  b.AddLink("world");
  const int bob = b.AddLink("bob");
  Joint hinge;
  hinge.name = "hinge";
  hinge.type = JointType::kContinuous;
  hinge.axis_J = Eigen::Vector3d(0, -1, 0);  // positive q lifts the bob
  b.AddJoint(hinge, "world", "bob");
  const double m = 2.0, l = 0.7, g = 9.81;
  LinkInertia point;
  point.mass = m;
  point.com_L = Eigen::Vector3d(l, 0, 0);
  b.SetLinkInertia(bob, point);
  const KinematicModel model = std::move(b).Build();
  DynamicsData data(model);
  Eigen::VectorXd tau(1);
  for (double q : {0.0, 0.4, -1.2}) {
    const double qdd = 1.7;
    InverseDynamics(model, Eigen::VectorXd::Constant(1, q), Eigen::VectorXd::Constant(1, 2.0),
                    Eigen::VectorXd::Constant(1, qdd), kStandardGravity, &data, tau);
    EXPECT_NEAR(tau[0], m * l * l * qdd + m * g * l * std::cos(q), 1e-12);
  }
}

TEST(Dynamics, PerCycleCallsDoNotAllocate) {
  Case c = MakeCase(testing::BranchingRobot(), 4);
  DynamicsData data(c.model);
  const int n = c.model.num_q();
  Eigen::VectorXd tau(n), p(n), ctv(n);
  Eigen::MatrixXd M(n, n);
  Eigen::internal::set_is_malloc_allowed(false);
  InverseDynamics(c.model, c.q, c.v, c.a, kStandardGravity, &data, tau);
  NonlinearEffects(c.model, c.q, c.v, kStandardGravity, &data, tau);
  GravityTorques(c.model, c.q, kStandardGravity, &data, tau);
  MassMatrix(c.model, c.q, &data, M);
  GeneralizedMomentum(c.model, c.q, c.v, &data, p, ctv);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(tau.allFinite() && M.allFinite() && p.allFinite());
}

TEST(KinematicModelInertia, RejectsUnphysicalInertialsNamingTheLink) {
  KinematicModelBuilder b;
  b.AddLink("base");
  const int arm = b.AddLink("arm");
  LinkInertia bad;
  bad.mass = -1.0;
  try {
    b.SetLinkInertia(arm, bad);
    FAIL() << "negative mass accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("link 'arm'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mass"), std::string::npos) << e.what();
  }
  bad.mass = 1.0;
  bad.inertia_Cm_L = Eigen::Vector3d(0.01, 0.01, 0.05).asDiagonal();  // 0.01 + 0.01 < 0.05
  EXPECT_THROW(b.SetLinkInertia(arm, bad), std::invalid_argument);
  bad.inertia_Cm_L = Eigen::Vector3d(0.01, -0.01, 0.01).asDiagonal();
  EXPECT_THROW(b.SetLinkInertia(arm, bad), std::invalid_argument);
}

TEST(KinematicModelInertia, CheckDynamicsNamesAJointThatMovesNoMass) {
  KinematicModelBuilder b;
  b.AddLink("base");
  b.AddLink("empty");
  Joint j;
  j.name = "j1";
  j.type = JointType::kContinuous;
  b.AddJoint(j, "base", "empty");
  const KinematicModel model = std::move(b).Build();
  try {
    model.CheckDynamics();
    FAIL() << "massless joint accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'j1'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'empty'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace marionette
