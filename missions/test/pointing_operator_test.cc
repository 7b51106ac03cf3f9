// The scripted laser-pointer person: aims, sweeps and paths start where the aim is and take the
// time their length asks for; the tremor has the RMS it was given.
#include <gtest/gtest.h>

#include <cmath>

#include "marionette/missions/pointing_operator.h"

namespace marionette {
namespace {

TEST(PointingOperator, FollowPathStartsWhereTheAimIsAndTakesItsLengthOverTheSpeed) {
  PointingOperatorParams params;
  PointingOperator person(params, 1);
  const Eigen::Vector3d a(2.0, 0.0, 0.5), b(2.0, 0.3, 0.5), c(2.0, 0.3, 0.9);
  person.SetAim(a);
  person.AimAt(1.0, b);  // minimum-jerk sweep a -> b
  const double mid = 0.5 * (1.0 + person.sweep_end_s());
  const Eigen::Vector3d from = person.AimPoint(mid);
  EXPECT_LT((person.AimPoint(person.sweep_end_s()) - b).norm(), 1e-12);
  // A path started mid-sweep starts from where the aim is then, not from a stale point.
  person.FollowPath(mid, {c, b}, 0.2);
  EXPECT_LT((person.AimPoint(mid) - from).norm(), 1e-12);
  const double length = (c - from).norm() + (b - c).norm();
  EXPECT_NEAR(person.sweep_end_s() - mid, length / 0.2, 1e-9);
  EXPECT_LT((person.AimPoint(mid + (c - from).norm() / 0.2) - c).norm(), 1e-9);
  EXPECT_LT((person.AimPoint(person.sweep_end_s() + 1.0) - b).norm(), 1e-12);
}

TEST(PointingOperator, TremorHasTheRequestedRms) {
  PointingOperatorParams params;
  params.tremor_rms_rad = 2e-3;
  PointingOperator person(params, 7);
  person.SetAim(Eigen::Vector3d(3.0, 0.0, params.hand_W.z()));  // straight along +x
  double sum = 0.0;
  int n = 0;
  for (double t = 1.0; t < 61.0; t += 0.01, ++n) {
    const Eigen::Vector3d beam = person.Pose(t).linear().col(2);
    sum += beam.y() * beam.y() + beam.z() * beam.z();
  }
  EXPECT_NEAR(std::sqrt(sum / n / 2.0), 2e-3, 0.4e-3);
}

}  // namespace
}  // namespace marionette
