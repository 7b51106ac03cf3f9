// Bimanual grasp laws (thesis §6.3): required grasp force, mass from the hands' forces, the object
// frame, and the cooperative admittance that closes the grasp and carries the object.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "marionette/core/autonomy/bimanual_grasp.h"

namespace marionette {
namespace {

TEST(GraspForce, MatchesTheThesisNumbers) {
  const BimanualGraspParams p;  // k = 1.4, μ_s = 0.6
  EXPECT_NEAR(RequiredGraspForce(p, 2.111), 24.16, 0.01);  // the block's estimate [T 6.4.3]
  EXPECT_NEAR(RequiredGraspForce(p, 2.671), 30.57, 0.01);  // the container's
}

TEST(GraspForce, ParametersAreValidatedNamingTheField) {
  BimanualGraspParams p;
  p.safety_gain = 0.9;
  try {
    ValidateBimanualGraspParams(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("safety_gain"), std::string::npos) << e.what();
  }
  p = {};
  p.damping.y() = 0.0;
  EXPECT_THROW(ValidateBimanualGraspParams(p), std::invalid_argument);
  p = {};
  p.static_friction = -0.2;
  EXPECT_THROW(CooperativeTransport{p}, std::invalid_argument);
}

TEST(MassEstimator, AveragesTheWeightTheHandsCarry) {
  MassEstimator estimator(9.81);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.5);
  const double m = 1.958;
  for (int k = 0; k < 2000; ++k) {
    const double share = 0.3 + 0.4 * (k % 7) / 7.0;  // the load moves between the hands
    estimator.Add(Eigen::Vector3d(1.0, 24.0, -share * m * 9.81 + noise(rng)),
                  Eigen::Vector3d(-1.0, -24.0, -(1 - share) * m * 9.81 + noise(rng)));
  }
  EXPECT_EQ(estimator.samples(), 2000);
  EXPECT_NEAR(estimator.mass_kg(), m, 0.005);
  EXPECT_NEAR(estimator.std_kg(), std::sqrt(2.0) * 0.5 / 9.81, 0.01);
}

TEST(ObjectFrame, YRunsFromTheRightContactToTheLeftAndZStaysUp) {
  const Eigen::Matrix3d R = ObjectFrame(Eigen::Vector3d(1.0, 0.3, 0.9), Eigen::Vector3d(1.1, -0.2, 0.95));
  EXPECT_TRUE((R.transpose() * R).isIdentity(1e-12));
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_TRUE(R.col(1).isApprox(Eigen::Vector3d(-0.1, 0.5, -0.05).normalized(), 1e-12));
  EXPECT_GT(R.col(2).z(), 0.99);
}

class Transport : public ::testing::Test {
 protected:
  Transport() : law_(BimanualGraspParams{}) {}
  CooperativeTransport law_;
  const Eigen::Vector3d left_{0.6, 0.25, 1.0}, right_{0.6, -0.25, 1.0};
  const Eigen::Matrix3d I_ = Eigen::Matrix3d::Identity();
};

TEST_F(Transport, ClosingMovesBothHandsInwardsUntilTheyFeelTheForce) {
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  HandVelocities v = law_.Velocities(zero, 45.0, zero, zero, left_, right_, I_, false);
  EXPECT_TRUE(v.left.isApprox(Eigen::Vector3d(0, -45.0 / 2500.0, 0), 1e-12)) << v.left.transpose();
  EXPECT_TRUE(v.right.isApprox(Eigen::Vector3d(0, 45.0 / 2500.0, 0), 1e-12)) << v.right.transpose();
  // Squeezed as asked: the object pushes the left hand out (+y) and the right one out (−y).
  v = law_.Velocities(zero, 45.0, Eigen::Vector3d(3, 45, -9), Eigen::Vector3d(-3, -45, -9), left_, right_, I_, false);
  EXPECT_TRUE(v.left.isZero(1e-12)) << v.left.transpose();
  EXPECT_TRUE(v.right.isZero(1e-12)) << v.right.transpose();
  // Too hard: they open.
  v = law_.Velocities(zero, 20.0, Eigen::Vector3d(0, 45, 0), Eigen::Vector3d(0, -45, 0), left_, right_, I_, false);
  EXPECT_GT(v.left.y(), 0.0);
  EXPECT_LT(v.right.y(), 0.0);
}

TEST_F(Transport, CarriesWithTheOperatorsVelocityAndTheFollowerKeepsItsOffset) {
  law_.Start(left_, right_, I_);
  const Eigen::Vector3d xdot(0.1, 0.0, 0.05);
  const Eigen::Vector3d fl(0, 24, -9.6), fr(0, -24, -9.6);
  HandVelocities v = law_.Velocities(xdot, 24.0, fl, fr, left_, right_, I_, true);
  EXPECT_TRUE(v.left.isApprox(xdot, 1e-12));
  EXPECT_TRUE(v.right.isApprox(xdot, 1e-12));
  // The follower lags 2 cm behind: K/D pulls it back, the leader is untouched (up to the 2 cm
  // turning the object frame by 2.3 degrees against the squeeze forces).
  v = law_.Velocities(xdot, 24.0, fl, fr, left_, right_ - Eigen::Vector3d(0.02, 0, 0), I_, true);
  EXPECT_LT((v.left - xdot).norm(), 1e-5);
  EXPECT_NEAR(v.right.x() - xdot.x(), 200.0 * 0.02 / 2500.0, 1e-5);
  // The offset turns with the robot base.
  const Eigen::Matrix3d R_WB = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d l2(0.0, 0.6, 1.0), r2 = l2 + R_WB * (right_ - left_);
  v = law_.Velocities(Eigen::Vector3d::Zero(), 24.0, R_WB * fl, R_WB * fr, l2, r2, R_WB, true);
  EXPECT_TRUE(v.right.isZero(1e-9)) << v.right.transpose();
}

TEST_F(Transport, AlongTheSqueezeAxisOnlyTheForceSetsTheWidth) {
  law_.Start(left_, right_, I_);
  // The hands 1 cm wider apart than at t0, squeezing 2 N too hard: both open, the follower is
  // not pulled back towards its old offset (which would hold the squeeze up).
  const HandVelocities v = law_.Velocities(Eigen::Vector3d::Zero(), 22.0, Eigen::Vector3d(0, 24, 0), Eigen::Vector3d(0, -24, 0),
                                           left_ + Eigen::Vector3d(0, 0.01, 0), right_, I_, true);
  EXPECT_NEAR(v.left.y(), 2.0 / 2500.0, 1e-12);
  EXPECT_NEAR(v.right.y(), -2.0 / 2500.0, 1e-12);
}

TEST_F(Transport, CorrectionsAreClampedToTheirSpeed) {
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  const HandVelocities v = law_.Velocities(zero, 1e4, zero, zero, left_, right_, I_, false);
  EXPECT_NEAR(v.left.norm(), law_.params().max_correction_speed, 1e-12);
}

}  // namespace
}  // namespace marionette
