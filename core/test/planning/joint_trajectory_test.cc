// JointTrajectory: through every waypoint, at rest at both ends of each segment, never above a
// velocity or acceleration limit (checked by differentiating the samples), the slowest joint sets
// each segment's duration, bad input named.
#include "marionette/core/planning/joint_trajectory.h"

#include <gtest/gtest.h>

namespace marionette {
namespace {

Eigen::VectorXd V(std::initializer_list<double> values) {
  Eigen::VectorXd v(values.size());
  int i = 0;
  for (double x : values) v[i++] = x;
  return v;
}

TEST(JointTrajectory, StaysWithinLimitsAndPassesThroughWaypoints) {
  const Eigen::VectorXd vmax = V({1.0, 2.0, 0.5}), amax = V({3.0, 6.0, 2.0});
  std::vector<Eigen::VectorXd> w = {V({0, 0, 0}), V({1.5, -0.2, 0.1}), V({1.4, 0.8, 0.1}), V({-0.5, 0.8, 0.9})};
  const JointTrajectory trajectory(w, vmax, amax, 2.0);
  ASSERT_GT(trajectory.duration(), 0.0);
  const double dt = 1e-4;
  Eigen::VectorXd q(3), qd(3), q_prev(3), qd_prev(3);
  trajectory.Sample(2.0, q_prev, qd_prev);
  EXPECT_TRUE(q_prev.isApprox(w[0]));
  EXPECT_EQ(qd_prev.norm(), 0.0);
  double worst_v = 0, worst_a = 0;
  for (double t = 2.0 + dt; t <= trajectory.end_s() + 0.01; t += dt) {
    trajectory.Sample(t, q, qd);
    worst_v = std::max(worst_v, (qd.cwiseQuotient(vmax)).cwiseAbs().maxCoeff());
    worst_v = std::max(worst_v, ((q - q_prev) / dt).cwiseQuotient(vmax).cwiseAbs().maxCoeff());
    worst_a = std::max(worst_a, ((qd - qd_prev) / dt).cwiseQuotient(amax).cwiseAbs().maxCoeff());
    q_prev = q;
    qd_prev = qd;
  }
  EXPECT_LE(worst_v, 1.0 + 1e-6);
  EXPECT_LE(worst_a, 1.0 + 1e-3);
  EXPECT_GT(worst_v, 0.9);  // and it uses them: not a needlessly slow profile
  EXPECT_TRUE(q.isApprox(w.back()));
  EXPECT_EQ(qd.norm(), 0.0);
  // Each waypoint is reached at rest.
  double t_corner = 2.0;
  for (int k = 0; k < 3; ++k) {
    while (trajectory.SegmentAt(t_corner) == k && t_corner < trajectory.end_s()) t_corner += 1e-4;
    trajectory.Sample(t_corner, q, qd);
    EXPECT_LT((q - w[k + 1]).cwiseAbs().maxCoeff(), 1e-3) << "waypoint " << k + 1;
    EXPECT_LT(qd.cwiseAbs().maxCoeff(), 0.05) << "waypoint " << k + 1;
  }
}

TEST(JointTrajectory, SlowestJointSetsTheDuration) {
  // Joint 0 moves 2 rad at 1 rad/s, 10 rad/s²: 0.1 s up, 1.9 s cruise, 0.1 s down = 2.1 s.
  const JointTrajectory t({V({0, 0}), V({2, 0.1})}, V({1, 1}), V({10, 10}));
  EXPECT_NEAR(t.duration(), 2.1, 1e-9);
  // Short move: triangular, 2·sqrt(d/a).
  const JointTrajectory s({V({0}), V({0.1})}, V({1}), V({10}));
  EXPECT_NEAR(s.duration(), 2.0 * std::sqrt(0.01), 1e-9);
  // Repeated waypoints take no time.
  const JointTrajectory r({V({0.3}), V({0.3}), V({0.3})}, V({1}), V({1}));
  EXPECT_EQ(r.duration(), 0.0);
}

TEST(JointTrajectory, BadInputIsNamed) {
  EXPECT_THROW(JointTrajectory({}, V({1}), V({1})), std::invalid_argument);
  try {
    JointTrajectory({V({0, 0}), V({1, std::nan("")})}, V({1, 1}), V({1, 1}));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("waypoint 1"), std::string::npos) << e.what();
  }
  try {
    JointTrajectory({V({0, 0})}, V({1, 0}), V({1, 1}));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("joint 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace marionette
