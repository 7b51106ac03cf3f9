// VTR and its weights: β against the direct formula on random Jacobians, known cases (scaled
// identity, a lost axis), the smooth step's ends, monotony and continuity, the split summing
// back to the input, the ellipsoid's surface along each axis at distance β.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/LU>

#include "marionette/core/autonomy/vtr.h"

namespace marionette {
namespace {

TEST(Vtr, MatchesTheDirectFormulaOnRandomJacobians) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 0.4);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::MatrixXd J(3, 7);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 7; ++c) J(r, c) = n(rng);
    const Eigen::Matrix3d JJt = J * J.transpose();
    const Eigen::Matrix3d inverse = JJt.inverse();
    const Eigen::Vector3d beta = VelocityTransmissionRatios(J);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(beta[i], 1.0 / std::sqrt(inverse(i, i)), 1e-9 * beta[i]);
  }
}

TEST(Vtr, KnownCasesAndALostAxis) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, 4);
  J.leftCols<3>() = 2.0 * Eigen::Matrix3d::Identity();
  EXPECT_LT((VelocityTransmissionRatios(J) - Eigen::Vector3d::Constant(2.0)).norm(), 1e-12);
  J(2, 2) = 0.0;  // nothing moves the end-effector along z
  const Eigen::Vector3d beta = VelocityTransmissionRatios(J);
  EXPECT_NEAR(beta.x(), 2.0, 1e-12);
  EXPECT_NEAR(beta.y(), 2.0, 1e-12);
  EXPECT_EQ(beta.z(), 0.0);
  // The ellipsoid's semi-axes are the singular values of J.
  const ManipulabilityEllipsoid e = Ellipsoid(J);
  EXPECT_NEAR(e.semi_axes[0], 0.0, 1e-7);  // √ of a rounding-level eigenvalue
  EXPECT_NEAR(e.semi_axes[2], 2.0, 1e-12);
}

TEST(Vtr, WeightIsOneAboveZeroBelowAndSmoothAndMonotoneBetween) {
  const double d = 0.4, delta = 0.1;
  EXPECT_EQ(VtrWeight(0.5, d, delta), 1.0);
  EXPECT_EQ(VtrWeight(0.9, d, delta), 1.0);
  EXPECT_EQ(VtrWeight(0.3, d, delta), 0.0);
  EXPECT_EQ(VtrWeight(0.0, d, delta), 0.0);
  EXPECT_NEAR(VtrWeight(0.4, d, delta), 0.5, 1e-12);
  double previous = 0.0;
  for (double b = 0.3; b <= 0.5; b += 1e-4) {
    const double w = VtrWeight(b, d, delta);
    EXPECT_GE(w, previous - 1e-15);
    EXPECT_LT(w - previous, 2e-3);  // continuous: no jump
    previous = w;
  }
  // Zero slope (and curvature) at both thresholds: 1e-4 inside, the weight has moved by ~10 s³.
  EXPECT_LT(VtrWeight(0.3 + 1e-4, d, delta), 2e-9);
  EXPECT_GT(VtrWeight(0.5 - 1e-4, d, delta), 1.0 - 2e-9);
}

TEST(Vtr, SplitSumsBackToTheInputAndMovesTheBaseOnlyWhereTheArmCannot) {
  const Eigen::Vector3d w(1.0, 0.25, 0.0), u(0.3, -0.2, 0.1);
  const VtrSplit s = SplitByVtr(w, u);
  EXPECT_LT((s.arm + s.base - u).norm(), 1e-15);
  EXPECT_EQ(s.base.x(), 0.0);  // high VTR along x: the arm alone
  EXPECT_EQ(s.arm.z(), 0.0);   // no VTR along z: the base alone
  // Nothing moves along an axis the input does not command.
  const VtrSplit only_x = SplitByVtr(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.2, 0.0, 0.0));
  EXPECT_EQ(only_x.base.y(), 0.0);
  EXPECT_EQ(only_x.base.z(), 0.0);
}

TEST(Vtr, ThresholdsAreValidatedNamingTheAxis) {
  VtrThresholds t;
  EXPECT_NO_THROW(ValidateVtrThresholds(t));
  t.delta.y() = 0.0;
  try {
    ValidateVtrThresholds(t);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("delta.y"), std::string::npos) << e.what();
  }
  t = VtrThresholds{};
  t.d.z() = 0.05;
  EXPECT_THROW(ValidateVtrThresholds(t), std::invalid_argument);
}

}  // namespace
}  // namespace marionette
