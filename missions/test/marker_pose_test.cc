// The block's ArUco marker seen by the robot's head camera (rendered), its pose from OpenCV's
// aruco module and the camera pose from the robot's own kinematics, against the simulator's
// marker pose (which only this test reads).
#include <gtest/gtest.h>

#include <filesystem>

#include "marionette/missions/simulated_robot.h"
#include "marionette/mujoco/camera_frame.h"
#include "marionette/perception/aruco_marker.h"
#include "marionette/render/offscreen_renderer.h"

namespace marionette {
namespace {

TEST(MarkerPose, TheHeadCameraFindsTheBlockWithinACentimetre) {
  SimulatedRobot robot(std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "worlds/bimanual_lab.xml",
                       std::filesystem::path(MARIONETTE_TEST_DATA_DIR) / "robots/centauro_like/robot.yaml");
  robot.SetJointPositions(robot.Posture("home", {{"head_pitch", -0.3}}));
  robot.sim().Forward();
  OffscreenRenderer renderer(robot.sim().model());
  RgbdFrame frame;
  renderer.RenderCamera(robot.sim().data(), "head_camera", 1280, 720, false, &frame);
  ArucoMarkerDetector detector(ArucoMarkerParams{});
  const auto seen = detector.Detect(RgbImageView{frame.width(), frame.height(), frame.rgb.data()}, frame.intrinsics);
  ASSERT_TRUE(seen.has_value()) << "marker not found";
  EXPECT_LT(seen->reprojection_error_px, 1.0);
  const LinkFrame camera = robot.SiteFrame("head_camera_site");
  const Eigen::Isometry3d X_WC = OpticalFromMujocoCamera(ToIsometry(robot.FramePoseNow(camera)));
  const Eigen::Isometry3d X_WM = X_WC * seen->X_CM;
  // Truth: the marker plate's top face.
  const mjModel* m = robot.sim().model();
  const mjData* d = robot.sim().data();
  const int plate = robot.sim().GeomId("block_marker");
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * plate);
  // The plate's own z is its printed face's normal (turned to face -x of the block).
  const Eigen::Vector3d centre = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * plate) +
                                 -R.col(2) * m->geom_size[3 * plate + 2];
  EXPECT_LT((X_WM.translation() - centre).norm(), 0.01) << X_WM.translation().transpose() << " vs " << centre.transpose();
  EXPECT_GT(X_WM.linear().col(2).dot(-R.col(2)), 0.995);  // the printed face is the plate's -z one
  // The marker's x axis lies along one of the face's edges (0 or 90 degrees, either sign).
  const double c = std::abs(X_WM.linear().col(0).dot(R.col(0)));
  EXPECT_TRUE(c > 0.995 || c < 0.1) << c;
  // The marker's x axis is horizontal: the grasp axis the missions take from it.
  EXPECT_LT(std::abs(X_WM.linear().col(0).z()), 0.01);
}

}  // namespace
}  // namespace marionette
