#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "marionette/core/laser/operating_point.h"
#include "marionette/core/laser/robot_body_filter.h"
#include "marionette/core/laser/spot_appearance.h"
#include "marionette/core/laser/spot_depth.h"
#include "marionette/core/laser/spot_filter.h"
#include "marionette/core/laser/spot_tracker.h"
#include "../test_robots.h"

namespace marionette {
namespace {

TEST(SpotFilter, CriticallyDampedStepHasNoOvershootAndTheAnalyticResponse) {
  SpotFilter f({9.0, 1.0});
  f.Reset(Eigen::Vector3d::Zero());
  const Eigen::Vector3d u(1.0, -2.0, 0.5);
  double max_ratio = 0;
  for (int k = 1; k <= 300; ++k) {  // 30 Hz camera, 10 s
    f.Step(u, 1.0 / 30);
    max_ratio = std::max(max_ratio, f.position().x() / u.x());
    const double t = k / 30.0;
    // ζ = 1: x(t) = u (1 − (1 + ωt) e^{−ωt}).
    const double expected = 1.0 - (1.0 + 9.0 * t) * std::exp(-9.0 * t);
    EXPECT_NEAR(f.position().x(), expected, 1e-4) << "t = " << t;
  }
  EXPECT_LE(max_ratio, 1.0 + 1e-9);
  EXPECT_NEAR((f.position() - u).norm(), 0.0, 1e-9);
  EXPECT_NEAR(f.velocity().norm(), 0.0, 1e-6);
}

TEST(SpotFilter, IgnoresNonFiniteInputAndSettlesOverLongGaps) {
  SpotFilter f;
  f.Reset(Eigen::Vector3d(1, 1, 1));
  f.Step(Eigen::Vector3d(NAN, 0, 0), 0.1);
  EXPECT_EQ(f.position(), Eigen::Vector3d(1, 1, 1));
  f.Step(Eigen::Vector3d(2, 2, 2), 1e9);
  EXPECT_EQ(f.position(), Eigen::Vector3d(2, 2, 2));
  EXPECT_THROW(SpotFilter({0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(SpotFilter({9.0, -1.0}), std::invalid_argument);
}

SpotObservation Seen(double t, const Eigen::Vector3d& p) {
  SpotObservation o;
  o.colour_stamp_s = o.depth_stamp_s = t;
  o.detected = o.has_point = true;
  o.p_R = p;
  return o;
}

TEST(SpotTracker, GatesStampsCropBoxAndRobotThenLosesTheSpot) {
  SpotTrackerParams params;
  params.crop_box_R = Eigen::AlignedBox3d(Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(3, 1, 2));
  params.lost_timeout_s = 0.5;
  SpotTracker tracker(params);
  EXPECT_FALSE(tracker.Update(Seen(0.0, {1, 0, 1})).valid == false);
  EXPECT_TRUE(tracker.estimate().fresh);
  EXPECT_EQ(tracker.estimate().p_R, Eigen::Vector3d(1, 0, 1));  // acquired: starts at the spot

  SpotObservation skewed = Seen(0.1, {1.2, 0, 1});
  skewed.depth_stamp_s = 0.1 - 0.05;
  EXPECT_EQ(tracker.Update(skewed).rejection, SpotRejection::kStampSkew);
  EXPECT_EQ(tracker.Update(Seen(0.2, {5, 0, 1})).rejection, SpotRejection::kOutsideCropBox);
  SpotObservation robot = Seen(0.3, {1.2, 0, 1});
  robot.on_robot = true;
  EXPECT_EQ(tracker.Update(robot).rejection, SpotRejection::kOnRobot);
  EXPECT_TRUE(tracker.estimate().valid);  // held within the timeout
  EXPECT_NEAR((tracker.estimate().p_R - Eigen::Vector3d(1, 0, 1)).norm(), 0.0, 1e-9);

  SpotObservation none;
  none.colour_stamp_s = none.depth_stamp_s = 0.51;
  EXPECT_FALSE(tracker.Update(none).valid);  // 0.51 s since the last acceptance
  EXPECT_EQ(tracker.estimate().rejection, SpotRejection::kNotDetected);

  // Reacquired elsewhere: restarts there, no sweep from the old point.
  EXPECT_TRUE(tracker.Update(Seen(0.6, {2, 0.5, 0.5})).valid);
  EXPECT_EQ(tracker.estimate().p_R, Eigen::Vector3d(2, 0.5, 0.5));
  // Then follows smoothly.
  tracker.Update(Seen(0.6 + 1.0 / 30, {2.1, 0.5, 0.5}));
  EXPECT_GT(tracker.estimate().p_R.x(), 2.0);
  EXPECT_LT(tracker.estimate().p_R.x(), 2.1);
  // Time going backwards (a replayed log): reset.
  EXPECT_TRUE(tracker.Update(Seen(0.1, {1, 0, 1})).valid);
  EXPECT_EQ(tracker.estimate().p_R, Eigen::Vector3d(1, 0, 1));
}

TEST(SpotTracker, HoldSettlesOnTheLastMeasurementAndLastsWhileTheRobotHidesTheSpot) {
  SpotTrackerParams params;
  params.lost_timeout_s = 0.5;
  params.max_hidden_hold_s = 3.0;
  SpotTracker tracker(params);
  double t = 0;
  tracker.Update(Seen(t, {1, 0, 1}));
  // The spot jumps 20 cm; one frame later it is hidden: the filter had not caught up yet.
  t += 1.0 / 30;
  tracker.Update(Seen(t, {1, 0.2, 1}));
  EXPECT_LT(tracker.estimate().p_R.y(), 0.15);
  SpotObservation hidden;
  hidden.hidden_by_robot = true;
  for (int k = 0; k < 60; ++k) {  // 2 s hidden: longer than lost_timeout_s, held all along
    t += 1.0 / 30;
    hidden.colour_stamp_s = hidden.depth_stamp_s = t;
    ASSERT_TRUE(tracker.Update(hidden).valid) << "t " << t;
    EXPECT_TRUE(tracker.estimate().hidden);
  }
  EXPECT_NEAR(tracker.estimate().p_R.y(), 0.2, 1e-3);  // settled on the last measurement
  EXPECT_NEAR(tracker.estimate().v_R.norm(), 0.0, 1e-2);
  // Not hidden any more and not seen: the ordinary timeout applies (already exceeded).
  SpotObservation none;
  none.colour_stamp_s = none.depth_stamp_s = t + 1.0 / 30;
  EXPECT_FALSE(tracker.Update(none).valid);
  // Hidden for longer than max_hidden_hold_s: lost too.
  tracker.Update(Seen(10.0, {1, 0, 1}));
  hidden.colour_stamp_s = hidden.depth_stamp_s = 13.1;  // 3.1 s > max_hidden_hold_s
  EXPECT_FALSE(tracker.Update(hidden).valid);
}

TEST(SpotDepth, MedianOfTheWindowIgnoresHolesAndBackground) {
  const int w = 40, h = 30;
  std::vector<float> depth(w * h, 2.5f);  // background at 2.5 m
  for (int v = 10; v < 20; ++v)
    for (int u = 10; u < 20; ++u) depth[v * w + u] = 1.0f;  // a board at 1 m
  depth[15 * w + 15] = 0.0f;                                // hole at the spot
  depth[15 * w + 16] = NAN;
  const CameraIntrinsics K{w, h, 50.0, 50.0, 19.5, 14.5};
  const DepthImageView view{w, h, depth.data()};
  // At the board's edge (u = 10): the window sees board and background; the median is the board.
  auto p = SpotPointInCamera(K, view, 11.0, 15.0);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->z(), 1.0, 1e-6);
  EXPECT_NEAR(p->x(), (11.0 - 19.5) / 50.0, 1e-6);
  EXPECT_NEAR(p->y(), (15.0 - 14.5) / 50.0, 1e-6);
  EXPECT_TRUE(SpotPointInCamera(K, view, 15.0, 15.0).has_value());  // the hole is filled
  EXPECT_FALSE(SpotPointInCamera(K, view, -1.0, 3.0).has_value());
  std::vector<float> empty(w * h, 0.0f);
  EXPECT_FALSE(SpotPointInCamera(K, DepthImageView{w, h, empty.data()}, 5, 5).has_value());
}

TEST(RobotBodyFilter, PointsNearTheLinkCapsulesAreOnTheRobot) {
  const KinematicModel model = testing::PlanarBaseRobot();
  KinematicData data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_q());
  q[0] = 1.0;  // base x
  ForwardKinematics(model, q, &data);
  const int arm1 = model.LinkIndex("arm1");
  // Upper arm: a capsule from the shoulder to 0.4 m along x, radius 5 cm.
  RobotBodyFilter filter(model, {BodyCapsule{arm1, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.4, 0, 0), 0.05}}, 0.02);
  // The shoulder is at base (1, 0) + (0.2, 0, 1.0).
  EXPECT_TRUE(filter.OnRobot(data, Eigen::Vector3d(1.4, 0.0, 1.06)));   // 6 cm above the axis
  EXPECT_FALSE(filter.OnRobot(data, Eigen::Vector3d(1.4, 0.0, 1.08)));  // 8 cm: outside 5 + 2
  EXPECT_NEAR(filter.Distance(data, Eigen::Vector3d(1.2, 0.0, 1.3)), 0.25, 1e-9);
  // Line of sight: from a camera above the base to points behind and beside the upper arm.
  const Eigen::Vector3d camera(1.0, 0.0, 1.5);
  EXPECT_TRUE(filter.HidesPoint(data, camera, Eigen::Vector3d(1.6, 0.0, 0.5)));    // the arm in between
  EXPECT_FALSE(filter.HidesPoint(data, camera, Eigen::Vector3d(1.6, 0.5, 0.5)));   // passes beside it
  EXPECT_FALSE(filter.HidesPoint(data, camera, Eigen::Vector3d(1.3, 0.0, 1.2)));   // in front of it
  // A point on the capsule's own surface is not hidden by it (the last centimetre is free).
  EXPECT_FALSE(filter.HidesPoint(data, Eigen::Vector3d(1.4, 0.0, 1.5), Eigen::Vector3d(1.4, 0.0, 1.05)));
  EXPECT_THROW(RobotBodyFilter(model, {BodyCapsule{99, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.1}}), std::invalid_argument);
}

TEST(SpotAppearance, LocalContrastSeesADrawnSpotAndLosesItWhenBlurredIntoTheBackground) {
  const int w = 64, h = 48;
  std::vector<std::uint8_t> plain(w * h * 3, 120);
  std::vector<std::uint8_t> rgb = plain;
  const Eigen::Vector2d uv(30.3, 20.6);
  const int drawn = CompositeSpot(rgb.data(), w, h, uv, 1.0, 1.5, SpotAppearance{});
  const int seen = LocalSpotContrast(rgb.data(), w, h, uv, 1.0);
  EXPECT_GE(drawn, kMinVisibleSpotContrast);
  EXPECT_GE(seen, kMinVisibleSpotContrast);
  EXPECT_LE(seen, drawn);  // the excess over the surrounding ring, at most what was added
  EXPECT_EQ(LocalSpotContrast(plain.data(), w, h, uv, 1.0), 0);
  // A 9x9 box blur, as a strong defocus or smear would: the same light spread thin.
  std::vector<std::uint8_t> blurred = rgb;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0, n = 0;
        for (int dy = -4; dy <= 4; ++dy)
          for (int dx = -4; dx <= 4; ++dx) {
            const int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
            sum += rgb[(yy * w + xx) * 3 + c];
            ++n;
          }
        blurred[(y * w + x) * 3 + c] = static_cast<std::uint8_t>(sum / n);
      }
  EXPECT_LT(LocalSpotContrast(blurred.data(), w, h, uv, 1.0), kMinVisibleSpotContrast);
  // Away from the spot: nothing stands out.
  EXPECT_LT(LocalSpotContrast(rgb.data(), w, h, Eigen::Vector2d(8, 8), 1.0), 5);
}

TEST(SpotAppearance, LightAddedMeasuresANearSpotOnALightWallThatNoRingAroundItShows) {
  // A near pointer on a light blue wall: the halo covers any ring around the core and clips red
  // there too, yet the white core in its pink glow is plain to see.
  const int w = 160, h = 120;
  std::vector<std::uint8_t> wall(w * h * 3);
  for (int i = 0; i < w * h; ++i) wall[i * 3] = 190, wall[i * 3 + 1] = 222, wall[i * 3 + 2] = 228;
  std::vector<std::uint8_t> rgb = wall;
  const Eigen::Vector2d uv(80.4, 60.2);
  SpotAppearance a;
  a.halo_scale = 3.0;
  a.halo_fraction = 0.35;
  ASSERT_GE(CompositeSpot(rgb.data(), w, h, uv, 6.0, 4.0, a), kMinVisibleSpotContrast);
  EXPECT_LT(LocalSpotContrast(rgb.data(), w, h, uv, 6.0), kMinVisibleSpotContrast);
  EXPECT_GE(SpotLightAdded(rgb.data(), wall.data(), w, h, uv, 18.0), kMinVisibleSpotContrast);
  EXPECT_EQ(SpotLightAdded(wall.data(), wall.data(), w, h, uv, 18.0), 0);
  // Only within the radius: measured away from the spot, nothing was added.
  EXPECT_LT(SpotLightAdded(rgb.data(), wall.data(), w, h, Eigen::Vector2d(5, 5), 3.0), 5);
  // A far, faint spot on the same wall adds too little to be seen.
  std::vector<std::uint8_t> faint = wall;
  CompositeSpot(faint.data(), w, h, uv, 0.7, 0.1, SpotAppearance{});
  EXPECT_LT(SpotLightAdded(faint.data(), wall.data(), w, h, uv, 3.0), kMinVisibleSpotContrast);
}

TEST(OperatingPoint, TheChosenThresholdSpendsExactlyTheFalsePositiveBudget) {
  // 200 spot-free images with confidences 0.000, 0.005, ..., 0.995; 100 spots, 90 of them
  // found with confidences spread over 0.6..0.999, 10 detections off the spot at 0.99.
  std::vector<ScoredImage> images;
  for (int i = 0; i < 200; ++i) images.push_back({i * 0.005, false, false});
  for (int i = 0; i < 90; ++i) images.push_back({0.6 + i * 0.0044, true, true});
  for (int i = 0; i < 10; ++i) images.push_back({0.99, true, false});
  const OperatingPoint p = ChooseThreshold(images, 0.02);  // 4 of 200 may fire
  EXPECT_EQ(p.spot_free, 200);
  EXPECT_EQ(p.spots, 100);
  EXPECT_NEAR(p.threshold, 0.975 + 1e-4, 1e-9);  // just above the fifth most confident (0.975)
  EXPECT_DOUBLE_EQ(p.false_positive_rate, 4.0 / 200);
  // Spots found at >= 0.9751: 0.6 + i 0.0044 >= 0.9751 for i >= 86 -> 4 of 100; off-spot ones never count.
  EXPECT_DOUBLE_EQ(p.recall, 4.0 / 100);
  // A looser budget lowers the threshold and finds more; a zero budget sits above every false alarm.
  const OperatingPoint loose = ChooseThreshold(images, 0.3);
  EXPECT_LT(loose.threshold, p.threshold);
  EXPECT_GT(loose.recall, p.recall);
  EXPECT_LE(loose.false_positive_rate, 0.3);
  const OperatingPoint strict = ChooseThreshold(images, 0.0);
  EXPECT_DOUBLE_EQ(strict.false_positive_rate, 0.0);
  EXPECT_GT(strict.threshold, 0.995);
  // The floor holds where the budget would allow less; without spot-free images it is the floor.
  EXPECT_DOUBLE_EQ(ChooseThreshold(images, 0.9, 0.5).threshold, 0.5);
  EXPECT_DOUBLE_EQ(ChooseThreshold({{0.7, true, true}}, 0.01, 0.4).threshold, 0.4);
  EXPECT_THROW(ChooseThreshold(images, 1.0), std::invalid_argument);
  EXPECT_THROW(ChooseThreshold(images, 0.01, 0.9, 0.8), std::invalid_argument);
  // EvaluateThreshold counts confidence >= threshold.
  const OperatingPoint at = EvaluateThreshold(images, 0.6025);
  EXPECT_DOUBLE_EQ(at.recall, 0.89);
  EXPECT_DOUBLE_EQ(at.false_positive_rate, 79.0 / 200);
}

}  // namespace
}  // namespace marionette
