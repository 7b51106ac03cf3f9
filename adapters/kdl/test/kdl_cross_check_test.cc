// Cross-checks marionette::core kinematics (ForwardKinematics, PointJacobian) against Orocos KDL
// built by kdl_parser from the same URDF, and against finite differences; and checks that
// KdlChainKinematics converts a KinematicModel the way kdl_parser converts the URDF.
//
// The CENTAURO tests read the shared robot folder (MARIONETTE_TEST_SHARED_DIR); they skip when it
// is absent, as it is in users' clones. The inline-URDF tests always run.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <new>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "marionette/core/kinematics/forward_kinematics.h"
#include "marionette/kdl/kdl_chain_kinematics.h"
#include "marionette/urdf/urdf_reader.h"

// Counts global operator new calls while armed, for the no-allocation test (KDL's std
// containers allocate through it; Eigen allocations in our code are caught by
// EIGEN_RUNTIME_NO_MALLOC, which marionette::core defines).
namespace {
std::atomic<bool> g_count_allocations{false};
std::atomic<long> g_allocations{0};
}  // namespace

// GCC 12 flags free() in a replaced operator delete as mismatched with operator new; it is not.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  if (g_count_allocations.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace marionette {
namespace {

using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

constexpr double kCrossCheckTolerance = 1e-9;
constexpr double kFiniteDifferenceTolerance = 1e-6;

// A small arm with rotated joint frames, every joint type and a side branch:
// base -(fixed)- mount -(revolute z)- l1 -(revolute y, rpy)- l2 -(prismatic x)- l3
//   -(continuous, tilted axis)- l4 -(fixed)- tool;  l1 -(revolute x)- side.
constexpr const char* kArmUrdf = R"(<?xml version="1.0"?>
<robot name="test_arm">
  <link name="base"/><link name="mount"/><link name="l1"/><link name="l2"/><link name="l3"/>
  <link name="l4"/><link name="tool"/><link name="side"/>
  <joint name="mount_fixed" type="fixed">
    <origin xyz="0.1 -0.05 0.2" rpy="0.1 0.2 0.3"/><parent link="base"/><child link="mount"/>
  </joint>
  <joint name="j1" type="revolute">
    <origin xyz="0 0 0.3" rpy="0 0 0.4"/><axis xyz="0 0 1"/>
    <parent link="mount"/><child link="l1"/><limit lower="-2" upper="2" effort="10" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <origin xyz="0.05 0.1 0.25" rpy="-0.3 0.5 0.2"/><axis xyz="0 1 0"/>
    <parent link="l1"/><child link="l2"/><limit lower="-1.5" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <joint name="j3" type="prismatic">
    <origin xyz="0.4 0 0" rpy="0 0.1 0"/><axis xyz="1 0 0"/>
    <parent link="l2"/><child link="l3"/><limit lower="-0.1" upper="0.3" effort="10" velocity="1"/>
  </joint>
  <joint name="j4" type="continuous">
    <origin xyz="0.2 0.02 -0.03" rpy="0.7 0 -0.2"/><axis xyz="0.6 0 0.8"/>
    <parent link="l3"/><child link="l4"/><limit effort="10" velocity="1"/>
  </joint>
  <joint name="tool_fixed" type="fixed">
    <origin xyz="0 0 0.12" rpy="0 -0.4 0"/><parent link="l4"/><child link="tool"/>
  </joint>
  <joint name="side_joint" type="revolute">
    <origin xyz="0 0.2 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <parent link="l1"/><child link="side"/><limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>
)";

// Two revolute joints about z; links 1 m and 0.5 m along x.
constexpr const char* kPlanarUrdf = R"(<?xml version="1.0"?>
<robot name="planar">
  <link name="base"/><link name="upper"/><link name="fore"/><link name="hand"/>
  <joint name="shoulder" type="revolute">
    <axis xyz="0 0 1"/><parent link="base"/><child link="upper"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="revolute">
    <origin xyz="1 0 0"/><axis xyz="0 0 1"/><parent link="upper"/><child link="fore"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="wrist" type="fixed">
    <origin xyz="0.5 0 0"/><parent link="fore"/><child link="hand"/>
  </joint>
</robot>
)";

std::filesystem::path CentauroUrdfPath() {
  return std::filesystem::path(MARIONETTE_TEST_SHARED_DIR) / "robots/centauro/centauro_capsule.urdf";
}

// Uniform sample inside the position limits; continuous or unbounded joints in [-pi, pi].
Eigen::VectorXd RandomConfiguration(const KinematicModel& model, std::mt19937* rng) {
  Eigen::VectorXd q(model.num_q());
  for (int i = 0; i < model.num_q(); ++i) {
    const Joint& joint = model.joint(model.movable_joints()[i]);
    double lower = joint.limits.lower, upper = joint.limits.upper;
    if (joint.type == JointType::kContinuous || !std::isfinite(lower) || !std::isfinite(upper)) {
      lower = -M_PI;
      upper = M_PI;
    }
    q[i] = std::uniform_real_distribution<double>(lower, upper)(*rng);
  }
  return q;
}

// Entries of the whole-model q for the chain's joints, in chain order.
std::vector<int> ChainQIndices(const KinematicModel& model, const KdlChainKinematics& chain) {
  std::vector<int> indices;
  for (const std::string& name : chain.joint_names()) indices.push_back(model.QIndex(name));
  return indices;
}

Eigen::VectorXd Select(const Eigen::VectorXd& q, const std::vector<int>& indices) {
  Eigen::VectorXd q_chain(static_cast<int>(indices.size()));
  for (int i = 0; i < q_chain.size(); ++i) q_chain[i] = q[indices[i]];
  return q_chain;
}

// Our tip pose and tip-origin Jacobian relative to the chain base, computed on the whole model:
// X_BT = X_RB⁻¹ X_RT and J_BT = diag(R_RB, R_RB)ᵀ J_RT restricted to the chain's columns.
struct ChainResult {
  RigidTransform X_BT;
  Matrix6X J_BT;
};

ChainResult OurChainKinematics(const KinematicModel& model, const Eigen::VectorXd& q,
                               const std::string& base_link, const std::string& tip_link,
                               const std::vector<int>& chain_q) {
  KinematicData data(model);
  ForwardKinematics(model, q, &data);
  const int base = model.LinkIndex(base_link);
  const int tip = model.LinkIndex(tip_link);
  const RigidTransform& X_RB = data.X_RL[base];
  Eigen::MatrixXd J_RT(6, model.num_q());
  PointJacobian(model, data, tip, Eigen::Vector3d::Zero(), J_RT);
  ChainResult result{X_RB.Inverse() * data.X_RL[tip], Matrix6X(6, static_cast<int>(chain_q.size()))};
  const Eigen::Matrix3d R_BR = X_RB.rotation.transpose();
  for (int i = 0; i < static_cast<int>(chain_q.size()); ++i) {
    result.J_BT.col(i).head<3>() = R_BR * J_RT.col(chain_q[i]).head<3>();
    result.J_BT.col(i).tail<3>() = R_BR * J_RT.col(chain_q[i]).tail<3>();
  }
  return result;
}

double PoseError(const Eigen::Matrix3d& R_a, const Eigen::Vector3d& p_a, const Eigen::Matrix3d& R_b,
                 const Eigen::Vector3d& p_b) {
  return std::max((R_a - R_b).cwiseAbs().maxCoeff(), (p_a - p_b).cwiseAbs().maxCoeff());
}

// Compares two chains over random configurations of `model` (whose joints they both name).
void ExpectChainsAgree(const KinematicModel& model, KdlChainKinematics* a, KdlChainKinematics* b,
                       int num_configurations, double tolerance) {
  ASSERT_EQ(a->joint_names(), b->joint_names());
  const std::vector<int> chain_q = ChainQIndices(model, *a);
  std::mt19937 rng(7);
  Eigen::Matrix3d R_a, R_b;
  Eigen::Vector3d p_a, p_b;
  Matrix6X J_a, J_b;
  for (int k = 0; k < num_configurations; ++k) {
    const Eigen::VectorXd q = Select(RandomConfiguration(model, &rng), chain_q);
    a->FkAndJacobian(q, &R_a, &p_a, &J_a);
    b->FkAndJacobian(q, &R_b, &p_b, &J_b);
    EXPECT_LT(PoseError(R_a, p_a, R_b, p_b), tolerance) << a->tip_link() << " configuration " << k;
    EXPECT_LT((J_a - J_b).cwiseAbs().maxCoeff(), tolerance) << a->tip_link() << " configuration " << k;
  }
}

template <typename Function>
void ExpectInvalidArgumentContaining(Function function, const std::vector<std::string>& parts) {
  try {
    function();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    for (const std::string& part : parts) {
      EXPECT_NE(std::string(error.what()).find(part), std::string::npos)
          << "message '" << error.what() << "' lacks '" << part << "'";
    }
  }
}

// ---- KdlChainKinematics on inline URDFs (always run) -------------------------------------------

TEST(KdlChainKinematics, ListsTheChainsMovableJointsBaseFirst) {
  const KdlChainKinematics chain = KdlChainKinematics::FromUrdfString(kArmUrdf, "base", "tool");
  EXPECT_EQ(chain.num_joints(), 4);
  EXPECT_EQ(chain.joint_names(), (std::vector<std::string>{"j1", "j2", "j3", "j4"}));
  const KdlChainKinematics partial = KdlChainKinematics::FromUrdfString(kArmUrdf, "l1", "l3");
  EXPECT_EQ(partial.joint_names(), (std::vector<std::string>{"j2", "j3"}));
}

TEST(KdlChainKinematics, MatchesHandComputedPlanarArm) {
  KdlChainKinematics chain = KdlChainKinematics::FromUrdfString(kPlanarUrdf, "base", "hand");
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  Matrix6X J;
  chain.FkAndJacobian(Eigen::Vector2d(M_PI / 2, -M_PI / 2), &R, &p, &J);
  // Upper arm along +y to (0, 1), forearm back along +x to (0.5, 1); hand frame unrotated.
  EXPECT_LT((p - Eigen::Vector3d(0.5, 1, 0)).norm(), 1e-12);
  EXPECT_LT((R - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  // v = ω_z ẑ × (p_tip - p_joint); ω = ẑ for both columns.
  Matrix6X expected(6, 2);
  expected << -1.0, 0.0,  //
      0.5, 0.5,           //
      0.0, 0.0,           //
      0.0, 0.0,           //
      0.0, 0.0,           //
      1.0, 1.0;
  EXPECT_LT((J - expected).cwiseAbs().maxCoeff(), 1e-12) << J;
}

TEST(KdlChainKinematics, ConvertedModelMatchesKdlParserOnEveryJointType) {
  const KinematicModel model = ReadUrdfString(kArmUrdf).model;
  for (const auto& [base, tip] : {std::pair{"base", "tool"}, std::pair{"l1", "tool"},
                                  std::pair{"mount", "side"}, std::pair{"l2", "l4"}}) {
    KdlChainKinematics converted(model, base, tip);
    KdlChainKinematics parsed = KdlChainKinematics::FromUrdfString(kArmUrdf, base, tip);
    ExpectChainsAgree(model, &converted, &parsed, 50, 1e-12);
  }
}

TEST(KdlChainKinematics, ConvertedModelMatchesOurKinematicsWithChildOffsetsAndPrismaticJoints) {
  // X_JC ≠ identity (as MJCF joints anchored away from the body origin produce) on a revolute
  // and a prismatic joint; URDF cannot express this, so compare with our own kinematics.
  KinematicModelBuilder builder;
  for (const char* name : {"root", "a", "b", "c"}) builder.AddLink(name);
  Joint revolute;
  revolute.name = "hinge";
  revolute.type = JointType::kRevolute;
  revolute.X_PJ = {RotationFromRpy(0.2, -0.1, 0.5), Eigen::Vector3d(0.1, 0.2, 0.3)};
  revolute.axis_J = Eigen::Vector3d(0.3, -0.4, 0.87);
  revolute.X_JC = {RotationFromRpy(-0.3, 0.2, 0.1), Eigen::Vector3d(-0.05, 0.0, 0.15)};
  revolute.limits = {-2, 2, 1, 1};
  builder.AddJoint(revolute, "root", "a");
  Joint prismatic = revolute;
  prismatic.name = "slider";
  prismatic.type = JointType::kPrismatic;
  prismatic.axis_J = Eigen::Vector3d(1, 1, 0);
  prismatic.X_JC = {RotationFromRpy(0.4, 0.0, -0.2), Eigen::Vector3d(0.02, -0.03, 0.04)};
  builder.AddJoint(prismatic, "a", "b");
  Joint fixed;
  fixed.name = "flange";
  fixed.X_PJ = {RotationFromRpy(0.0, 0.3, 0.0), Eigen::Vector3d(0.0, 0.0, 0.2)};
  fixed.X_JC = {RotationFromRpy(0.1, 0.0, 0.0), Eigen::Vector3d(0.01, 0.0, 0.0)};
  builder.AddJoint(fixed, "b", "c");
  const KinematicModel model = std::move(builder).Build();

  KdlChainKinematics chain(model, "root", "c");
  ASSERT_EQ(chain.joint_names(), (std::vector<std::string>{"hinge", "slider"}));
  const std::vector<int> chain_q = ChainQIndices(model, chain);
  std::mt19937 rng(3);
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  Matrix6X J;
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = RandomConfiguration(model, &rng);
    chain.FkAndJacobian(Select(q, chain_q), &R, &p, &J);
    const ChainResult ours = OurChainKinematics(model, q, "root", "c", chain_q);
    EXPECT_LT(PoseError(R, p, ours.X_BT.rotation, ours.X_BT.translation), 1e-12) << "configuration " << k;
    EXPECT_LT((J - ours.J_BT).cwiseAbs().maxCoeff(), 1e-12) << "configuration " << k;
  }
}

TEST(KdlChainKinematics, IsAnEmptyChainWhenBaseIsTip) {
  KdlChainKinematics chain = KdlChainKinematics::FromUrdfString(kArmUrdf, "l2", "l2");
  EXPECT_EQ(chain.num_joints(), 0);
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  Matrix6X J;
  chain.FkAndJacobian(Eigen::VectorXd(0), &R, &p, &J);
  EXPECT_TRUE(R.isIdentity(0.0));
  EXPECT_TRUE(p.isZero(0.0));
  EXPECT_EQ(J.cols(), 0);
}

TEST(KdlChainKinematics, RejectsUnknownLinksNamingThem) {
  const KinematicModel model = ReadUrdfString(kArmUrdf).model;
  ExpectInvalidArgumentContaining([&] { KdlChainKinematics chain(model, "bass", "tool"); },
                                  {"KinematicModel", "unknown base link 'bass'", "tool"});
  ExpectInvalidArgumentContaining([&] { KdlChainKinematics chain(model, "base", "tol"); },
                                  {"unknown tip link 'tol'"});
  ExpectInvalidArgumentContaining(
      [] { KdlChainKinematics::FromUrdfString(kArmUrdf, "base", "tol", "arm.urdf"); },
      {"arm.urdf", "unknown tip link 'tol'", "base"});
}

TEST(KdlChainKinematics, RejectsTipThatIsNotBelowBase) {
  const KinematicModel model = ReadUrdfString(kArmUrdf).model;
  ExpectInvalidArgumentContaining([&] { KdlChainKinematics chain(model, "tool", "base"); },
                                  {"tip link 'base' is not below base link 'tool'"});
  ExpectInvalidArgumentContaining([] { KdlChainKinematics::FromUrdfString(kArmUrdf, "side", "tool"); },
                                  {"tip link 'tool' is not below base link 'side'"});
}

TEST(KdlChainKinematics, RejectsMissingOrMalformedUrdfNamingTheSource) {
  ExpectInvalidArgumentContaining(
      [] { KdlChainKinematics::FromUrdfFile("/nonexistent/robot.urdf", "base", "tool"); },
      {"/nonexistent/robot.urdf", "does not exist"});
  ExpectInvalidArgumentContaining(
      [] { KdlChainKinematics::FromUrdfString("<robot name='x'><link", "base", "tool", "broken.urdf"); },
      {"broken.urdf", "kdl_parser could not read"});
}

TEST(KdlChainKinematics, DoesNotAllocateWhenEvaluating) {
  KdlChainKinematics chain = KdlChainKinematics::FromUrdfString(kArmUrdf, "base", "tool");
  const Eigen::VectorXd q = Eigen::Vector4d(0.1, -0.2, 0.05, 1.0);
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  Matrix6X J(6, chain.num_joints());
  g_allocations = 0;
  g_count_allocations = true;
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 10; ++k) {
    chain.ForwardKinematics(q, &R, &p);
    chain.Jacobian(q, &J);
    chain.FkAndJacobian(q, &R, &p, &J);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  g_count_allocations = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

// ---- CENTAURO cross-checks (need the shared robot folder) --------------------------------------

class CentauroCrossCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = CentauroUrdfPath();
    if (!std::filesystem::exists(path_)) {
      GTEST_SKIP() << "CENTAURO URDF not found at " << path_
                   << " (the shared robots folder is not part of user clones); skipping the KDL cross-check";
    }
    model_ = ReadUrdfFile(path_).model;
    for (const char* tip : {"arm1_8", "arm2_8", "D435_head_camera_link", "wheel_1"}) {
      if (model_.FindLink(tip) >= 0) tips_.push_back(tip);
    }
    ASSERT_GE(tips_.size(), 2u);
    ASSERT_EQ(tips_[0], "arm1_8");
    ASSERT_EQ(tips_[1], "arm2_8");
  }

  static constexpr const char* kBase = "pelvis";
  std::filesystem::path path_;
  KinematicModel model_;
  std::vector<std::string> tips_;
};

TEST_F(CentauroCrossCheck, ArmChainsHaveTorsoYawAndSevenArmJoints) {
  const KdlChainKinematics arm1 = KdlChainKinematics::FromUrdfFile(path_, kBase, "arm1_8");
  EXPECT_EQ(arm1.joint_names(), (std::vector<std::string>{"torso_yaw", "j_arm1_1", "j_arm1_2", "j_arm1_3",
                                                          "j_arm1_4", "j_arm1_5", "j_arm1_6", "j_arm1_7"}));
  const KdlChainKinematics arm2 = KdlChainKinematics::FromUrdfFile(path_, kBase, "arm2_8");
  EXPECT_EQ(arm2.num_joints(), 8);
}

TEST_F(CentauroCrossCheck, OurForwardKinematicsAndPointJacobianMatchKdlParser) {
  for (const std::string& tip : tips_) {
    KdlChainKinematics kdl = KdlChainKinematics::FromUrdfFile(path_, kBase, tip);
    const std::vector<int> chain_q = ChainQIndices(model_, kdl);
    std::mt19937 rng(42);
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    Matrix6X J;
    double worst_pose = 0.0, worst_jacobian = 0.0;
    for (int k = 0; k < 50; ++k) {
      const Eigen::VectorXd q = RandomConfiguration(model_, &rng);
      kdl.FkAndJacobian(Select(q, chain_q), &R, &p, &J);
      const ChainResult ours = OurChainKinematics(model_, q, kBase, tip, chain_q);
      worst_pose = std::max(worst_pose, PoseError(ours.X_BT.rotation, ours.X_BT.translation, R, p));
      worst_jacobian = std::max(worst_jacobian, (ours.J_BT - J).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst_pose, kCrossCheckTolerance) << kBase << " -> " << tip;
    EXPECT_LT(worst_jacobian, kCrossCheckTolerance) << kBase << " -> " << tip;
    std::ostringstream errors;
    errors << std::scientific << std::setprecision(2) << worst_pose << " " << worst_jacobian;
    RecordProperty(tip + "_worst_pose_and_jacobian_errors", errors.str());
  }
}

TEST_F(CentauroCrossCheck, OurPointJacobianMatchesFiniteDifferencesOfOurForwardKinematics) {
  KinematicData data(model_), plus(model_), minus(model_);
  Eigen::MatrixXd J(6, model_.num_q());
  const double h = 1e-6;
  std::mt19937 rng(11);
  for (int k = 0; k < 3; ++k) {
    const Eigen::VectorXd q = RandomConfiguration(model_, &rng);
    ForwardKinematics(model_, q, &data);
    for (const std::string& tip : tips_) {
      const int link = model_.LinkIndex(tip);
      // A point away from the link origin, so the linear part depends on the angular one.
      const Eigen::Vector3d p_LP(0.05, -0.02, 0.1);
      PointJacobian(model_, data, link, p_LP, J);
      Eigen::MatrixXd J_fd(6, model_.num_q());
      for (int i = 0; i < model_.num_q(); ++i) {
        Eigen::VectorXd q_plus = q, q_minus = q;
        q_plus[i] += h;
        q_minus[i] -= h;
        ForwardKinematics(model_, q_plus, &plus);
        ForwardKinematics(model_, q_minus, &minus);
        // v ≈ (p(q + h) - p(q - h)) / 2h;  ω ≈ log(R(q + h) R(q - h)ᵀ) / 2h, both in the root frame.
        J_fd.col(i).head<3>() = (plus.X_RL[link] * p_LP - minus.X_RL[link] * p_LP) / (2 * h);
        J_fd.col(i).tail<3>() =
            RotationVector(plus.X_RL[link].rotation * minus.X_RL[link].rotation.transpose()) / (2 * h);
      }
      EXPECT_LT((J - J_fd).cwiseAbs().maxCoeff(), kFiniteDifferenceTolerance)
          << tip << " configuration " << k;
    }
  }
}

TEST_F(CentauroCrossCheck, ChainConvertedFromOurModelMatchesKdlParserChain) {
  for (const std::string& tip : tips_) {
    KdlChainKinematics converted(model_, kBase, tip);
    KdlChainKinematics parsed = KdlChainKinematics::FromUrdfFile(path_, kBase, tip);
    ExpectChainsAgree(model_, &converted, &parsed, 50, kCrossCheckTolerance);
  }
}

}  // namespace
}  // namespace marionette
