// OccupancyMap: a depth image of a table with a box on it fills the cells the camera sees, not
// the free space in front; a later image without the box clears it (ray casting); the robot's
// own body is filtered out; bad parameters are refused.
#include "marionette/planning/occupancy_map.h"

#include <gtest/gtest.h>

#include "assistive_scene.h"

namespace marionette::planning {
namespace {

constexpr int kW = 320, kH = 240;

CameraIntrinsics Intrinsics() { return {kW, kH, 300.0, 300.0, 160.0, 120.0}; }

// Camera 1.75 m up looking straight down; image up = +y.
Eigen::Isometry3d CameraPose() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  X.translation() = Eigen::Vector3d(0, 0, 1.75);
  return X;
}

// Depth of the table top (z = 0.75) everywhere, and of a box top (z = 0.85) where the pixel sees
// x, y inside [x0, x1] x [y0, y1].
std::vector<float> Depth(bool with_box) {
  std::vector<float> d(kW * kH, 1.0f);
  const CameraIntrinsics K = Intrinsics();
  if (!with_box) return d;
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u) {
      const Eigen::Vector3d p = CameraPose() * BackProjectPixel(K, u, v, 0.9);
      if (p.x() > 0.1 && p.x() < 0.2 && p.y() > -0.05 && p.y() < 0.05) d[v * kW + u] = 0.9f;
    }
  return d;
}

OccupancyMapParams Params() {
  OccupancyMapParams p;
  p.pixel_stride = 2;
  return p;
}

TEST(OccupancyMap, SeesTheTableAndTheBoxAndClearsWhatMoved) {
  OccupancyMap map(Params());
  std::vector<float> box = Depth(true), table = Depth(false);
  for (int k = 0; k < 3; ++k)
    EXPECT_GT(map.Insert(DepthImageView{kW, kH, box.data()}, Intrinsics(), CameraPose()), 1000);
  EXPECT_TRUE(map.IsOccupied({0.15, 0.0, 0.855}));   // the box top
  EXPECT_TRUE(map.IsOccupied({-0.2, 0.1, 0.755}));   // the table top
  EXPECT_FALSE(map.IsOccupied({-0.2, 0.1, 1.2}));    // free air in front of the table
  EXPECT_FALSE(map.IsOccupied({0.15, 0.0, 1.0}));    // above the box
  const long revision = map.revision();
  for (int k = 0; k < 10; ++k) map.Insert(DepthImageView{kW, kH, table.data()}, Intrinsics(), CameraPose());
  EXPECT_GT(map.revision(), revision);
  EXPECT_FALSE(map.IsOccupied({0.15, 0.0, 0.855})) << "the box was taken away";
  EXPECT_TRUE(map.IsOccupied({0.15, 0.0, 0.755})) << "the table under it is seen now";
  map.Clear();
  EXPECT_EQ(map.occupied_leaves(), 0);
}

TEST(OccupancyMap, InvalidDepthAddsAndClearsNothing) {
  OccupancyMap map(Params());
  std::vector<float> box = Depth(true);
  map.Insert(DepthImageView{kW, kH, box.data()}, Intrinsics(), CameraPose());
  const int cells = map.occupied_leaves();
  std::vector<float> invalid(kW * kH, 0.0f);
  for (int i = 0; i < kW * kH; i += 2) invalid[i] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(map.Insert(DepthImageView{kW, kH, invalid.data()}, Intrinsics(), CameraPose()), 0);
  EXPECT_EQ(map.occupied_leaves(), cells);
}

TEST(OccupancyMap, RobotBodyIsFilteredOut) {
  testing::AssistiveScene scene;
  KinematicData data(scene.model);
  ForwardKinematics(scene.model, scene.Home(), &data);
  const RobotBodyFilter filter(scene.model, scene.capsules, 0.03);
  // A depth image that sees the gripper housing: depth of the gripper's point where it projects.
  const Eigen::Vector3d p_W = FramePose(data, scene.tip_link, RigidTransform{Eigen::Matrix3d::Identity(), {0, 0, 0.03}}).translation;
  ASSERT_TRUE(filter.OnRobot(data, p_W));
  Eigen::Isometry3d X_WC = CameraPose();
  const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
  std::vector<float> depth(kW * kH, 1.0f);
  const Eigen::Vector2d uv = ProjectToPixel(Intrinsics(), p_C);
  for (int v = -6; v <= 6; ++v)
    for (int u = -6; u <= 6; ++u) depth[(std::lround(uv.y()) + v) * kW + std::lround(uv.x()) + u] = static_cast<float>(p_C.z());
  OccupancyMap with(Params()), without(Params());
  with.Insert(DepthImageView{kW, kH, depth.data()}, Intrinsics(), X_WC, &filter, &data);
  without.Insert(DepthImageView{kW, kH, depth.data()}, Intrinsics(), X_WC);
  EXPECT_TRUE(without.IsOccupied(p_W));
  EXPECT_FALSE(with.IsOccupied(p_W));
}

TEST(OccupancyMap, BadParametersAreRefused) {
  OccupancyMapParams p;
  p.resolution_m = 0;
  EXPECT_THROW(OccupancyMap{p}, std::invalid_argument);
  p = {};
  p.crop_max_W.z() = p.crop_min_W.z();
  EXPECT_THROW(OccupancyMap{p}, std::invalid_argument);
  p = {};
  p.probability_hit = 0.4;
  EXPECT_THROW(OccupancyMap{p}, std::invalid_argument);
  OccupancyMap map;
  std::vector<float> d(10, 1.0f);
  EXPECT_THROW(map.Insert(DepthImageView{5, 2, d.data()}, Intrinsics(), CameraPose()), std::invalid_argument);
}

}  // namespace
}  // namespace marionette::planning
