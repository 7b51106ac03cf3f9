#include <gtest/gtest.h>

#include <random>

#include "marionette/core/kinematics/forward_kinematics.h"
#include "test_robots.h"

namespace marionette {
namespace {

TEST(KinematicModel, NumbersMovableJointsInInsertionOrder) {
  const KinematicModel model = testing::BranchingRobot();
  ASSERT_EQ(model.num_q(), 7);
  EXPECT_EQ(model.joint(model.movable_joints()[0]).name, "slide");
  EXPECT_EQ(model.joint(model.movable_joints()[6]).name, "b_j2");
  EXPECT_EQ(model.link(model.root_link()).name, "base");
  const std::vector<int> chain = model.ChainQIndices(model.LinkIndex("a_tool"));
  EXPECT_EQ(chain, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(model.ChainQIndices(model.LinkIndex("b2")), (std::vector<int>{0, 1, 5, 6}));
}

TEST(KinematicModel, RejectsSecondParentAndLoops) {
  KinematicModelBuilder b;
  b.AddLink("a");
  b.AddLink("b");
  Joint j;
  j.name = "j1";
  b.AddJoint(j, "a", "b");
  j.name = "j2";
  try {
    b.AddJoint(j, "a", "b");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("already has parent joint 'j1'"), std::string::npos) << e.what();
  }
  KinematicModelBuilder two_roots;
  two_roots.AddLink("x");
  two_roots.AddLink("y");
  try {
    std::move(two_roots).Build();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("exactly one root"), std::string::npos) << e.what();
  }
}

TEST(KinematicModel, UnknownLinkMessageListsValidNames) {
  const KinematicModel model = testing::BranchingRobot();
  try {
    model.LinkIndex("nope");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown link 'nope'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("base"), std::string::npos);
  }
}

TEST(ForwardKinematics, MatchesHandComputedPlanarChain) {
  // Two revolute joints about z, links 1 m and 0.5 m along x.
  KinematicModelBuilder b;
  b.AddLink("root");
  b.AddLink("l1");
  b.AddLink("l2");
  b.AddLink("tip");
  Joint j;
  j.type = JointType::kRevolute;
  j.axis_J = Eigen::Vector3d::UnitZ();
  j.limits = {-3, 3, 1, 1};
  j.name = "j1";
  b.AddJoint(j, "root", "l1");
  j.name = "j2";
  j.X_PJ.translation = Eigen::Vector3d(1, 0, 0);
  b.AddJoint(j, "l1", "l2");
  Joint tip;
  tip.name = "tip_fixed";
  tip.X_PJ.translation = Eigen::Vector3d(0.5, 0, 0);
  b.AddJoint(tip, "l2", "tip");
  const KinematicModel model = std::move(b).Build();
  KinematicData data(model);
  const Eigen::Vector2d q(M_PI / 2, -M_PI / 2);
  ForwardKinematics(model, q, &data);
  const int tip_link = model.LinkIndex("tip");
  EXPECT_TRUE(data.X_RL[tip_link].translation.isApprox(Eigen::Vector3d(0.5, 1.0, 0), 1e-12));
  Eigen::MatrixXd J(6, 2);
  PointJacobian(model, data, tip_link, Eigen::Vector3d::Zero(), J);
  Eigen::MatrixXd expected(6, 2);
  expected << -1.0, 0.0, 0.5, 0.5, 0, 0, 0, 0, 0, 0, 1, 1;
  EXPECT_TRUE(J.isApprox(expected, 1e-12)) << J;
}

TEST(PointJacobian, MatchesFiniteDifferencesOnBranchingTree) {
  const KinematicModel model = testing::BranchingRobot();
  KinematicData data(model), perturbed(model);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d p_LP(0.02, -0.03, 0.05);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd q(model.num_q());
    for (int i = 0; i < q.size(); ++i) q[i] = u(rng);
    for (const char* link_name : {"a_tool", "a2", "b2", "torso"}) {
      const int link = model.LinkIndex(link_name);
      ForwardKinematics(model, q, &data);
      Eigen::MatrixXd J(6, model.num_q());
      PointJacobian(model, data, link, p_LP, J);
      const double h = 1e-6;
      for (int i = 0; i < model.num_q(); ++i) {
        Eigen::VectorXd qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        ForwardKinematics(model, qp, &perturbed);
        const RigidTransform Xp = perturbed.X_RL[link];
        ForwardKinematics(model, qm, &perturbed);
        const RigidTransform Xm = perturbed.X_RL[link];
        const Eigen::Vector3d v = (Xp * p_LP - Xm * p_LP) / (2 * h);
        const Eigen::Vector3d w = RotationVector(Xp.rotation * Xm.rotation.transpose()) / (2 * h);
        EXPECT_LT((J.block<3, 1>(0, i) - v).norm(), 1e-6) << link_name << " column " << i;
        EXPECT_LT((J.block<3, 1>(3, i) - w).norm(), 1e-6) << link_name << " column " << i;
      }
      Eigen::MatrixXd Jv(3, model.num_q());
      PointLinearJacobian(model, data, link, p_LP, Jv);
      EXPECT_TRUE(Jv.isApprox(J.topRows<3>()));
    }
  }
}

TEST(ForwardKinematics, ChildOffsetTransformMovesTheChildFrame) {
  // A joint anchored 0.1 m away from the child origin (MJCF style): X_JC = translate(-0.1, 0, 0).
  KinematicModelBuilder b;
  b.AddLink("root");
  b.AddLink("body");
  Joint j;
  j.name = "hinge";
  j.type = JointType::kRevolute;
  j.axis_J = Eigen::Vector3d::UnitZ();
  j.X_PJ.translation = Eigen::Vector3d(1.1, 0, 0);
  j.X_JC.translation = Eigen::Vector3d(-0.1, 0, 0);
  j.limits = {-4, 4, 1, 1};
  b.AddJoint(j, "root", "body");
  const KinematicModel model = std::move(b).Build();
  KinematicData data(model);
  ForwardKinematics(model, Eigen::VectorXd::Constant(1, M_PI), &data);
  EXPECT_TRUE(data.X_RL[1].translation.isApprox(Eigen::Vector3d(1.2, 0, 0), 1e-12));
}

}  // namespace
}  // namespace marionette
