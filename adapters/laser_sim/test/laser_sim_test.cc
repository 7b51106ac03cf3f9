// The simulated laser pointer in the laser lab world: beam casting, the drawn spot, the depth
// noise model, and the 3D spot recovered from a rendered, noisy RGB-D frame.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <set>
#include <string>

#include "marionette/core/laser/spot_appearance.h"
#include "marionette/core/laser/spot_depth.h"
#include "marionette/laser_sim/depth_noise.h"
#include "marionette/laser_sim/laser_pointer.h"
#include "marionette/laser_sim/laser_scene_generator.h"
#include "marionette/laser_sim/laser_spot_drawing.h"
#include "marionette/render/offscreen_renderer.h"

namespace marionette {
namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};


class LaserLab : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string path = std::string(MARIONETTE_TEST_DATA_DIR) + "/worlds/laser_lab.xml";
    char error[1000] = "";
    model_.reset(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
    ASSERT_TRUE(model_) << error;
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
  }
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
};

TEST_F(LaserLab, BeamHitsTheWhiteboardWithItsNormalAndSpotSize) {
  const Eigen::Vector3d from(0.2, 0.3, 1.0), at(1.0, 0.05, 1.15);
  const auto hit = CastLaser(model_.get(), data_.get(), AimLaser(from, at));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR((hit->point_W - at).norm(), 0.0, 1e-6);
  EXPECT_NEAR(hit->distance_m, (at - from).norm(), 1e-6);
  EXPECT_NEAR(hit->normal_W.x(), -1.0, 1e-6);
  EXPECT_NEAR(hit->incidence_cos, (at - from).normalized().x(), 1e-6);
  EXPECT_STREQ(mj_id2name(model_.get(), mjOBJ_GEOM, hit->geom), "whiteboard_geom");
  EXPECT_NEAR(hit->spot_diameter_m, 0.003 + hit->distance_m * 1e-3, 1e-9);
  // Into the sky: no hit.
  EXPECT_FALSE(CastLaser(model_.get(), data_.get(), AimLaser(from, from + Eigen::Vector3d(-1, 0, 5))).has_value());
  // The back of the board is hidden from the camera.
  EXPECT_TRUE(VisibleFrom(model_.get(), data_.get(), Eigen::Vector3d(0.03, 0, 1.2), at));
  EXPECT_FALSE(VisibleFrom(model_.get(), data_.get(), Eigen::Vector3d(0.03, 0, 1.2), Eigen::Vector3d(1.1, 0, 1.1)));
}

TEST_F(LaserLab, DrawnSpotIsARedCoreWhereTheCameraSeesTheHit) {
  OffscreenRenderer renderer(model_.get());
  RgbdFrame frame;
  renderer.RenderCamera(data_.get(), "rgbd", 1280, 720, true, &frame);
  const RgbdFrame clean = frame;
  const auto hit = CastLaser(model_.get(), data_.get(), AimLaser({0.2, 0.3, 1.0}, {1.0, -0.1, 1.05}));
  ASSERT_TRUE(hit.has_value());
  const auto spot = DrawLaserSpot(model_.get(), data_.get(), *hit, {}, {}, &frame);
  ASSERT_TRUE(spot.has_value());
  const int u = static_cast<int>(std::lround(spot->pixel.x())), v = static_cast<int>(std::lround(spot->pixel.y()));
  // Saturated red at the centre, brighter than the board, and nothing changed far away.
  EXPECT_EQ(frame.Rgb(u, v, 0), 255);
  EXPECT_GT(frame.Rgb(u, v, 0) - clean.Rgb(u, v, 0), 10);
  EXPECT_GE(frame.Rgb(u, v, 0), frame.Rgb(u, v, 1));
  EXPECT_EQ(frame.Rgb(u + 60, v, 0), clean.Rgb(u + 60, v, 0));
  EXPECT_EQ(frame.depth_m, clean.depth_m);  // depth sees the surface, not the spot
  // A spot behind the board is not drawn.
  LaserHit hidden = *hit;
  hidden.point_W = Eigen::Vector3d(1.2, 0.0, 1.1);
  EXPECT_FALSE(DrawLaserSpot(model_.get(), data_.get(), hidden, {}, {}, &frame).has_value());
}

TEST_F(LaserLab, FarSpotsAreSmallerAndDimmerOnDarkSurfaces) {
  OffscreenRenderer renderer(model_.get());
  RgbdFrame frame;
  renderer.RenderCamera(data_.get(), "rgbd", 1280, 720, false, &frame);
  const auto white = CastLaser(model_.get(), data_.get(), AimLaser({0.2, 0.0, 1.1}, {1.0, 0.0, 1.1}));
  const auto fabric = CastLaser(model_.get(), data_.get(), AimLaser({0.2, -0.3, 1.1}, {1.29, -0.85, 1.0}));
  ASSERT_TRUE(white && fabric);
  EXPECT_STREQ(mj_id2name(model_.get(), mjOBJ_GEOM, fabric->geom), "fabric_geom");
  SpotAppearance a;
  a.brightness_jitter = 0;
  const auto s_white = DrawLaserSpot(model_.get(), data_.get(), *white, {}, a, &frame);
  const auto s_fabric = DrawLaserSpot(model_.get(), data_.get(), *fabric, {}, a, &frame);
  ASSERT_TRUE(s_white && s_fabric);
  EXPECT_LT(s_fabric->peak, 0.5 * s_white->peak);
  // Move the board to 3 m: a smaller, dimmer spot.
  model_->body_pos[3 * mj_name2id(model_.get(), mjOBJ_BODY, "whiteboard")] = 3.01;
  mj_forward(model_.get(), data_.get());
  const auto far = CastLaser(model_.get(), data_.get(), AimLaser({0.2, 0.0, 1.1}, {3.0, 0.0, 1.1}));
  ASSERT_TRUE(far);
  const auto s_far = DrawLaserSpot(model_.get(), data_.get(), *far, {}, a, &frame);
  ASSERT_TRUE(s_far);
  EXPECT_LT(s_far->peak, s_white->peak);
  EXPECT_LE(s_far->sigma_px, s_white->sigma_px);
}

TEST_F(LaserLab, DepthNoiseFollowsTheStereoModel) {
  OffscreenRendererOptions options;
  options.multisamples = 0;  // exact per-pixel depth
  OffscreenRenderer renderer(model_.get(), options);
  RgbdFrame frame;
  renderer.RenderCamera(data_.get(), "rgbd", 1280, 720, true, &frame);
  const RgbdFrame clean = frame;
  std::mt19937_64 rng(3);
  DepthNoiseParams params;
  ApplyDepthNoise(params, &rng, &frame);
  // Statistics over a board patch around the image centre (the board is at 0.97 m).
  double sum = 0, sum2 = 0;
  int n = 0, holes = 0;
  for (int v = 300; v < 420; ++v)
    for (int u = 560; u < 720; ++u) {
      const double z = frame.Depth(u, v);
      if (z == 0) {
        ++holes;
        continue;
      }
      const double e = z - clean.Depth(u, v);
      sum += e;
      sum2 += e * e;
      ++n;
    }
  const double sigma = std::sqrt(sum2 / n - (sum / n) * (sum / n));
  const double expected = DepthNoiseSigma(params, clean.Depth(640, 360), 1280);
  EXPECT_NEAR(sigma, std::hypot(expected, 0.001 / std::sqrt(12.0)), 0.25 * expected);
  EXPECT_LT(holes, n / 50);
  // Holes along the board's edge (depth jumps to the wall behind).
  int edge_holes = 0, edge_pixels = 0;
  for (int v = 200; v < 500; ++v)
    for (int u = 1; u < 1279; ++u)
      if (clean.Depth(u, v) > 0 && clean.Depth(u + 1, v) > 0 &&
          std::abs(clean.Depth(u + 1, v) - clean.Depth(u, v)) > 0.2) {
        ++edge_pixels;
        edge_holes += frame.Depth(u, v) == 0;
      }
  ASSERT_GT(edge_pixels, 0);
  EXPECT_GT(edge_holes, edge_pixels / 4);
}

TEST_F(LaserLab, SpotIsRecoveredIn3DFromANoisyRgbdFrame) {
  OffscreenRenderer renderer(model_.get());
  std::mt19937_64 rng(11);
  for (const Eigen::Vector3d& at : {Eigen::Vector3d(1.0, 0.2, 1.3), Eigen::Vector3d(1.0, -0.35, 0.95)}) {
    RgbdFrame frame;
    renderer.RenderCamera(data_.get(), "rgbd", 1280, 720, true, &frame);
    const auto hit = CastLaser(model_.get(), data_.get(), AimLaser({0.1, 0.5, 1.4}, at));
    ASSERT_TRUE(hit);
    const auto spot = DrawLaserSpot(model_.get(), data_.get(), *hit, {}, {}, &frame, &rng);
    ASSERT_TRUE(spot);
    ApplyDepthNoise({}, &rng, &frame);
    // The brightest red-excess pixel near the drawn spot (the detectors are tested elsewhere).
    int best_u = 0, best_v = 0, best = -1000;
    const int cu = static_cast<int>(spot->pixel.x()), cv = static_cast<int>(spot->pixel.y());
    for (int v = std::max(0, cv - 20); v < std::min(720, cv + 20); ++v)
      for (int u = std::max(0, cu - 20); u < std::min(1280, cu + 20); ++u) {
        const int score = 2 * frame.Rgb(u, v, 0) - frame.Rgb(u, v, 1) - frame.Rgb(u, v, 2) + frame.Rgb(u, v, 0);
        if (score > best) best = score, best_u = u, best_v = v;
      }
    const CameraIntrinsics& K = frame.intrinsics;
    const auto p_C = SpotPointInCamera(K, DepthImageView{1280, 720, frame.depth_m.data()}, best_u, best_v);
    ASSERT_TRUE(p_C.has_value());
    const Eigen::Vector3d p_W = frame.X_WC * *p_C;
    EXPECT_LT((p_W - hit->point_W).norm(), 0.01) << "spot at " << at.transpose();
  }
}

TEST(LaserSceneGenerator, VariedScenesWithAndWithoutSpotsReproducibleFromTheSeed) {
  LaserSceneParams params;
  params.width = 640;
  params.height = 360;
  params.images_per_scene = 3;
  LaserSceneGenerator a(params, 7), b(params, 7);
  int with_spot = 0, without = 0;
  std::set<std::string> surfaces;
  for (int i = 0; i < 12; ++i) {
    const LaserSample s = a.Next();
    const LaserSample t = b.Next();
    ASSERT_EQ(s.frame.rgb, t.frame.rgb) << "image " << i;  // same seed, same images
    ASSERT_EQ(s.frame.width(), 640);
    if (s.has_spot) {
      ++with_spot;
      surfaces.insert(s.surface);
      EXPECT_GE(s.pixel.x(), -0.5);
      EXPECT_LE(s.pixel.x(), 639.5);
      EXPECT_GT(s.distance_m, 0.1);
      if (s.peak > 1.0) {
        EXPECT_GE(s.frame.Rgb(static_cast<int>(std::lround(s.pixel.x())), static_cast<int>(std::lround(s.pixel.y())), 0), 200);
      }
      // The frame without the spot: the same pixels except around the spot, where it adds light.
      ASSERT_EQ(s.rgb_without_spot.size(), s.frame.rgb.size());
      EXPECT_GE(SpotLightAdded(s.frame.rgb.data(), s.rgb_without_spot.data(), 640, 360, s.pixel, std::max(3.0, 3.0 * s.sigma_px)),
                kMinVisibleSpotContrast);
      const double reach = 12.0 * s.sigma_px + 3.0;
      for (int v = 0; v < 360; v += 2)
        for (int u = 0; u < 640; u += 2) {
          if (std::hypot(u - s.pixel.x(), v - s.pixel.y()) <= reach) continue;
          ASSERT_EQ(s.frame.Rgb(u, v, 0), s.rgb_without_spot[(v * 640 + u) * 3]) << "image " << i << " at " << u << ", " << v;
        }
    } else {
      ++without;
      EXPECT_TRUE(s.rgb_without_spot.empty());
    }
  }
  EXPECT_GE(with_spot, 4);
  EXPECT_GE(without, 1);
  EXPECT_FALSE(a.scene_xml().empty());
}

}  // namespace
}  // namespace marionette
