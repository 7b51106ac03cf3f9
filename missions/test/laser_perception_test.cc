// The laser perception chain with the shipped neural network in the loop: the laser lab is
// rendered with a known laser ray, the spot is drawn as a camera sees it, depth gets the
// D435-like noise, SpotNet finds the spot, the aligned depth gives its 3D point, the tracker
// follows it and reports it lost when the laser goes off. The lab's red LED and red mug stay in
// view all along.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "marionette/core/laser/spot_appearance.h"
#include "marionette/core/laser/spot_depth.h"
#include "marionette/core/laser/spot_tracker.h"
#include "marionette/laser_nn/nn_spot_detector.h"
#include "marionette/laser_sim/depth_noise.h"
#include "marionette/mujoco/simulation.h"
#include "marionette/laser_sim/laser_pointer.h"
#include "marionette/laser_sim/laser_spot_drawing.h"
#include "marionette/perception/image_augment.h"
#include "marionette/perception/image_io.h"
#include "marionette/render/offscreen_renderer.h"

namespace marionette {
namespace {

class LaserPerception : public ::testing::Test {
 protected:
  void SetUp() override {
    sim_ = std::make_unique<Simulation>(Simulation::LoadFile(std::string(MARIONETTE_TEST_DATA_DIR) + "/worlds/laser_lab.xml"));
    sim_->Forward();
    renderer_ = std::make_unique<OffscreenRenderer>(sim_->model());
    detector_ = std::make_unique<NnSpotDetector>(std::string(MARIONETTE_TEST_DATA_DIR) + "/models/spotnet.pt");
  }

  // One RGB-D frame with the laser (if any) drawn, depth noise applied.
  RgbdFrame Frame(const std::optional<LaserHit>& hit, std::mt19937_64* rng, std::optional<DrawnSpot>* drawn = nullptr) {
    RgbdFrame frame;
    renderer_->RenderCamera(sim_->data(), "rgbd", 1280, 720, true, &frame);
    if (hit) {
      const auto spot = DrawLaserSpot(sim_->model(), sim_->data(), *hit, {}, {}, &frame, rng);
      if (drawn) *drawn = spot;
    }
    ApplyDepthNoise({}, rng, &frame);
    return frame;
  }

  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::unique_ptr<NnSpotDetector> detector_;
};

TEST_F(LaserPerception, NetworkFindsTheSpotAndDepthGivesItIn3DWithinACentimetre) {
  std::mt19937_64 rng(21);
  const Eigen::Vector3d person(0.1, 0.5, 1.4);
  // Points all over the whiteboard, about 1 m from the camera.
  const Eigen::Vector3d targets[] = {{1.0, 0.2, 1.3}, {1.0, -0.35, 0.95}, {1.0, 0.45, 0.9},
                                     {1.0, -0.1, 1.45}, {1.0, 0.0, 1.1},   {1.0, -0.5, 1.35}};
  for (const Eigen::Vector3d& at : targets) {
    const auto hit = CastLaser(sim_->model(), sim_->data(), AimLaser(person, at));
    ASSERT_TRUE(hit);
    std::optional<DrawnSpot> drawn;
    const RgbdFrame frame = Frame(hit, &rng, &drawn);
    ASSERT_TRUE(drawn) << "spot at " << at.transpose() << " not visible from the camera";
    const SpotDetection d = detector_->Detect(RgbImageView{1280, 720, frame.rgb.data()});
    if (!d.detected) {  // keep the frame for a look
      RgbImage image;
      image.width = 1280;
      image.height = 720;
      image.rgb = frame.rgb;
      WriteRgbImage(std::filesystem::temp_directory_path() / "marionette_laser_perception_missed.png", image);
    }
    ASSERT_TRUE(d.detected) << "spot at " << at.transpose() << " (pixel " << drawn->pixel.transpose() << ") confidence "
                            << d.confidence << "; frame saved as marionette_laser_perception_missed.png in the temp directory";
    EXPECT_LT(std::hypot(d.u - drawn->pixel.x(), d.v - drawn->pixel.y()), 2.0) << "spot at " << at.transpose();
    const auto p_C = SpotPointInCamera(frame.intrinsics, DepthImageView{1280, 720, frame.depth_m.data()}, d.u, d.v);
    ASSERT_TRUE(p_C.has_value());
    const Eigen::Vector3d p_W = frame.X_WC * *p_C;
    EXPECT_LT((p_W - hit->point_W).norm(), 0.01) << "spot at " << at.transpose() << ", "
                                                 << (frame.X_WC.translation() - hit->point_W).norm() << " m away";
  }
}

TEST_F(LaserPerception, NoSpotIsReportedWithTheLaserOffDespiteTheRedDistractors) {
  std::mt19937_64 rng(22);
  for (int i = 0; i < 3; ++i) {
    const RgbdFrame frame = Frame(std::nullopt, &rng);
    const SpotDetection d = detector_->Detect(RgbImageView{1280, 720, frame.rgb.data()});
    EXPECT_FALSE(d.detected) << "false spot at (" << d.u << ", " << d.v << "), confidence " << d.confidence;
  }
}

// A camera of more pixels (here the frame scaled up 2.5 times, 3200x1800) sees the same spot as
// many times larger: the detector also searches such images scaled down to the resolution it
// was trained at, and reports the spot in the large image's pixels.
TEST_F(LaserPerception, NetworkFindsTheSpotInAnImageOfMorePixelsAtTheSamePlace) {
  std::mt19937_64 rng(24);
  const Eigen::Vector3d person(0.1, 0.5, 1.4);
  const Eigen::Vector3d targets[] = {{1.0, 0.2, 1.3}, {1.0, -0.35, 0.95}, {1.0, 0.0, 1.1}};
  constexpr double kScale = 2.5;
  for (const Eigen::Vector3d& at : targets) {
    const auto hit = CastLaser(sim_->model(), sim_->data(), AimLaser(person, at));
    ASSERT_TRUE(hit);
    std::optional<DrawnSpot> drawn;
    const RgbdFrame frame = Frame(hit, &rng, &drawn);
    ASSERT_TRUE(drawn);
    const RgbImage large = ResizeImage(RgbImageView{1280, 720, frame.rgb.data()}, 3200, 1800);
    const SpotDetection d = detector_->Detect(large.view());
    ASSERT_TRUE(d.detected) << "spot at " << at.transpose() << " confidence " << d.confidence;
    const Eigen::Vector2d expected = (drawn->pixel.array() + 0.5) * kScale - 0.5;
    EXPECT_LT(std::hypot(d.u - expected.x(), d.v - expected.y()), 2.0 * kScale) << "spot at " << at.transpose();
  }
  // Without the spot, the large image is spot-free at every scale searched.
  const RgbdFrame frame = Frame(std::nullopt, &rng);
  const SpotDetection d = detector_->Detect(ResizeImage(RgbImageView{1280, 720, frame.rgb.data()}, 3200, 1800).view());
  EXPECT_FALSE(d.detected) << "false spot at (" << d.u << ", " << d.v << "), confidence " << d.confidence;
}

// A near spot seen by a 12-megapixel camera: its core about 40 px across, larger than anything the
// network looks at in one patch; found at the scaled-down level, reported in full-size pixels.
TEST_F(LaserPerception, NetworkFindsALargeSpotInATwelveMegapixelImage) {
  const int w = 4000, h = 3000;
  std::mt19937_64 rng(25);
  for (const Eigen::Vector2d& centre : {Eigen::Vector2d(1234.5, 987.25), Eigen::Vector2d(3100.75, 2400.5)}) {
    RgbImage image;
    image.width = w;
    image.height = h;
    image.rgb.resize(static_cast<std::size_t>(w) * h * 3);
    for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
      const int n = static_cast<int>(rng() % 9) - 4;
      image.rgb[i] = static_cast<std::uint8_t>(150 + n), image.rgb[i + 1] = static_cast<std::uint8_t>(145 + n);
      image.rgb[i + 2] = static_cast<std::uint8_t>(135 + n);
    }
    CompositeSpot(image.rgb.data(), w, h, centre, 18.0, 3.0, SpotAppearance{});
    const SpotDetection d = detector_->Detect(image.view());
    ASSERT_TRUE(d.detected) << "confidence " << d.confidence;
    EXPECT_LT(std::hypot(d.u - centre.x(), d.v - centre.y()), 6.0) << "at (" << d.u << ", " << d.v << ")";
  }
}

TEST_F(LaserPerception, TrackerFollowsTheSpotAndLosesItWhenTheLaserGoesOff) {
  std::mt19937_64 rng(23);
  SpotTrackerParams params;
  params.lost_timeout_s = 0.2;
  SpotTracker tracker(params);
  const Eigen::Vector3d person(0.1, 0.5, 1.4);
  const double dt = 1.0 / 30.0;  // camera rate
  double t = 0;
  Eigen::Vector3d last_hit = Eigen::Vector3d::Zero();
  // The spot sweeps 20 cm across the whiteboard in 0.5 s, then holds for 0.5 s.
  for (int k = 0; k < 30; ++k, t += dt) {
    const double s = std::min(1.0, k / 15.0);
    const auto hit = CastLaser(sim_->model(), sim_->data(), AimLaser(person, Eigen::Vector3d(1.0, 0.1 - 0.2 * s, 1.2)));
    ASSERT_TRUE(hit);
    last_hit = hit->point_W;
    const RgbdFrame frame = Frame(hit, &rng);
    const SpotDetection d = detector_->Detect(RgbImageView{1280, 720, frame.rgb.data()});
    SpotObservation o;
    o.colour_stamp_s = o.depth_stamp_s = t;
    o.detected = d.detected;
    if (d.detected) {
      const auto p_C = SpotPointInCamera(frame.intrinsics, DepthImageView{1280, 720, frame.depth_m.data()}, d.u, d.v);
      o.has_point = p_C.has_value();
      if (p_C) o.p_R = frame.X_WC * *p_C;  // robot frame = world here
    }
    tracker.Update(o);
  }
  ASSERT_TRUE(tracker.estimate().valid);
  EXPECT_LT((tracker.estimate().p_R - last_hit).norm(), 0.01);  // settled on the held spot
  // Laser off: held for the timeout, then lost.
  int valid_frames = 0;
  for (int k = 0; k < 12; ++k, t += dt) {
    const RgbdFrame frame = Frame(std::nullopt, &rng);
    SpotObservation o;
    o.colour_stamp_s = o.depth_stamp_s = t;
    o.detected = detector_->Detect(RgbImageView{1280, 720, frame.rgb.data()}).detected;
    valid_frames += tracker.Update(o).valid;
  }
  EXPECT_FALSE(tracker.estimate().valid);
  EXPECT_GE(valid_frames, 5);  // held about lost_timeout_s (0.2 s at 30 Hz)
  EXPECT_LE(valid_frames, 7);
}

}  // namespace
}  // namespace marionette
