// Specification of OffscreenRenderer: geometry of the depth image, orientation of the colour
// image, intrinsics and pose consistent with what is drawn, sizes, overlays and errors.

#include "marionette/render/offscreen_renderer.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "marionette/render/mujoco_camera.h"

namespace marionette {
namespace {

// Passes when `text` contains `part`; prints the whole text otherwise.
::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

// A floor, a red box on the left (-x), a green marker towards +y (the top of the "down"
// camera's image), a blue ball for projection checks, and cameras:
//   down   1 m above the floor looking straight down (image right = +x, image top = +y),
//   tilted at (1, -1, 1) looking at the origin,
//   sky    looking straight up at nothing.
constexpr char kSceneXml[] = R"(
<mujoco model="render_test">
  <visual>
    <global offwidth="1280" offheight="720"/>
    <headlight ambient="0.5 0.5 0.5" diffuse="0.4 0.4 0.4" specular="0 0 0"/>
  </visual>
  <asset>
    <material name="matte_red" rgba="1 0 0 1" specular="0"/>
    <material name="matte_green" rgba="0 1 0 1" specular="0"/>
    <material name="matte_blue" rgba="0 0 1 1" specular="0"/>
    <material name="matte_grey" rgba="0.7 0.7 0.7 1" specular="0"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true" diffuse="0.3 0.3 0.3"/>
    <geom name="floor" type="plane" size="3 3 0.1" material="matte_grey"/>
    <geom name="red_box" type="box" pos="-0.3 0 0.05" size="0.05 0.05 0.05" material="matte_red"/>
    <geom name="green_marker" type="box" pos="0 0.25 0.005" size="0.04 0.04 0.005"
          material="matte_green"/>
    <geom name="blue_ball" type="sphere" pos="0.2 0.15 0.3" size="0.015" material="matte_blue"/>
    <camera name="down" pos="0 0 1" fovy="60"/>
    <camera name="tilted" pos="1 -1 1" xyaxes="1 1 0 -1 1 2" fovy="45"/>
    <camera name="sky" pos="0 0 0.5" xyaxes="1 0 0 0 -1 0"/>
  </worldbody>
</mujoco>
)";

// The same floor without the larger buffer: MuJoCo's default 640 x 480.
constexpr char kDefaultBufferXml[] = R"(
<mujoco>
  <worldbody>
    <geom type="plane" size="3 3 0.1"/>
    <camera name="down" pos="0 0 1"/>
  </worldbody>
</mujoco>
)";

// A camera 1 m above a floor looking horizontally along +y under a skybox: sky above the
// horizon, floor below.
constexpr char kSkyboxXml[] = R"(
<mujoco>
  <asset>
    <texture type="skybox" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0.1 0.2 0.3" width="64"
             height="64"/>
  </asset>
  <worldbody>
    <geom type="plane" size="50 50 0.1"/>
    <camera name="horizon" pos="0 0 1" xyaxes="1 0 0 0 0 1"/>
  </worldbody>
</mujoco>
)";

std::vector<std::string> mujoco_warnings;
void RecordWarning(const char* message) { mujoco_warnings.emplace_back(message); }

struct ModelDeleter {
  void operator()(mjModel* model) const { mj_deleteModel(model); }
};
struct DataDeleter {
  void operator()(mjData* data) const { mj_deleteData(data); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

ModelPtr LoadModelFromString(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), "scene.xml", static_cast<int>(xml.size())) != 0) {
    ADD_FAILURE() << "mj_makeEmptyFileVFS failed";
    return nullptr;
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "scene.xml")], xml.data(), xml.size());
  char error[1000] = "";
  ModelPtr model(mj_loadXML("scene.xml", vfs.get(), error, sizeof(error)));
  mj_deleteVFS(vfs.get());
  if (!model) ADD_FAILURE() << "mj_loadXML: " << error;
  return model;
}

// Centroid (u, v) of the pixels for which `match(r, g, b)` holds; count in `*count`.
template <typename Match>
Eigen::Vector2d Centroid(const RgbdFrame& frame, Match match, int* count) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  *count = 0;
  for (int v = 0; v < frame.height(); ++v) {
    for (int u = 0; u < frame.width(); ++u) {
      if (match(frame.Rgb(u, v, 0), frame.Rgb(u, v, 1), frame.Rgb(u, v, 2))) {
        sum += Eigen::Vector2d(u, v);
        ++*count;
      }
    }
  }
  return *count > 0 ? Eigen::Vector2d(sum / *count) : Eigen::Vector2d(-1, -1);
}

bool IsRed(int r, int g, int b) { return r > g + 80 && r > b + 80; }
bool IsGreen(int r, int g, int b) { return g > r + 80 && g > b + 80; }
bool IsBlue(int r, int g, int b) { return b > r + 80 && b > g + 80; }
bool IsMagenta(int r, int g, int b) { return r > g + 80 && b > g + 80; }

// One model, state and renderer for the suite (making a GL context takes ~0.2 s); each test
// starts without overlays and fails on any MuJoCo warning.
class OffscreenRendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = LoadModelFromString(kSceneXml).release();
    if (model_ == nullptr) return;
    data_ = mj_makeData(model_);
    mj_forward(model_, data_);
    try {
      renderer_ = new OffscreenRenderer(model_);
    } catch (const std::runtime_error& e) {
      skip_reason_ = e.what();
    }
  }
  static void TearDownTestSuite() {
    delete renderer_;
    renderer_ = nullptr;
    if (data_ != nullptr) mj_deleteData(data_);
    if (model_ != nullptr) mj_deleteModel(model_);
    data_ = nullptr;
    model_ = nullptr;
  }
  void SetUp() override {
    ASSERT_NE(model_, nullptr);
    if (renderer_ == nullptr) GTEST_SKIP() << "no headless OpenGL here: " << skip_reason_;
    renderer_->ClearOverlays();
    mujoco_warnings.clear();
    mju_user_warning = RecordWarning;
  }
  void TearDown() override {
    mju_user_warning = nullptr;
    for (const std::string& warning : mujoco_warnings)
      ADD_FAILURE() << "MuJoCo warning: " << warning;
  }

  static inline mjModel* model_ = nullptr;
  static inline mjData* data_ = nullptr;
  static inline OffscreenRenderer* renderer_ = nullptr;
  static inline std::string skip_reason_;
};

TEST_F(OffscreenRendererTest, DepthAtImageCentreIsDistanceToFloor) {
  RgbdFrame frame;
  renderer_->RenderCamera(data_, "down", 640, 480, true, &frame);
  ASSERT_EQ(frame.depth_m.size(), 640u * 480u);
  EXPECT_NEAR(frame.Depth(320, 240), 1.0, 1e-3);
  EXPECT_NEAR(frame.Depth(319, 239), 1.0, 1e-3);
}

TEST_F(OffscreenRendererTest, DepthIsAlongOpticalAxisNotAlongRay) {
  // At the image edge the ray to the floor is ~1.2 m long, its z component still 1 m.
  RgbdFrame frame;
  renderer_->RenderCamera(data_, "down", 640, 480, true, &frame);
  EXPECT_NEAR(frame.Depth(5, 240), 1.0, 1e-3);
  EXPECT_NEAR(frame.Depth(630, 470), 1.0, 1e-3);
}

TEST_F(OffscreenRendererTest, DepthOfBoxTopMatchesGeometry) {
  // The red box's top face is 0.1 m above the floor, seen 0.9 m away.
  RgbdFrame frame;
  renderer_->RenderCamera(data_, "down", 640, 480, true, &frame);
  const Eigen::Vector2d uv = ProjectToPixel(frame.intrinsics, Eigen::Vector3d(-0.3, 0.0, 0.9));
  EXPECT_NEAR(
      frame.Depth(static_cast<int>(std::round(uv.x())), static_cast<int>(std::round(uv.y()))), 0.9,
      1e-3);
}

TEST_F(OffscreenRendererTest, DepthIsZeroWhereNothingIsHit) {
  RgbdFrame frame;
  renderer_->RenderCamera(data_, "sky", 320, 240, true, &frame);
  for (float d : frame.depth_m) ASSERT_EQ(d, 0.0f);
}

// Depth of the floor seen by the "horizon" camera at row v: z = 1 m * fy / (v - cy).
double HorizonFloorDepth(const CameraIntrinsics& k, double v) { return k.fy / (v - k.cy); }

TEST_F(OffscreenRendererTest, SkyboxIsDrawnButHasNoDepth) {
  ModelPtr model = LoadModelFromString(kSkyboxXml);
  ASSERT_TRUE(model);
  DataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  OffscreenRenderer renderer(model.get());
  RgbdFrame frame;
  renderer.RenderCamera(data.get(), "horizon", 320, 240, true, &frame);
  EXPECT_EQ(frame.Depth(160, 10), 0.0f);
  EXPECT_GT(frame.Rgb(160, 10, 2), 40);
  EXPECT_GT(frame.Depth(160, 200), 0.0f);
}

TEST_F(OffscreenRendererTest, WithoutMultisamplingDepthIsExactOnSlantedSurfaces) {
  ModelPtr model = LoadModelFromString(kSkyboxXml);
  ASSERT_TRUE(model);
  DataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  OffscreenRendererOptions options;
  options.multisamples = 0;
  OffscreenRenderer renderer(model.get(), options);
  RgbdFrame frame;
  renderer.RenderCamera(data.get(), "horizon", 320, 240, true, &frame);
  for (int v : {150, 200, 239}) {
    const double expected = HorizonFloorDepth(frame.intrinsics, v);
    EXPECT_NEAR(frame.Depth(160, v), expected, 1e-3 * expected) << "row " << v;
  }
}

TEST_F(OffscreenRendererTest, MultisampledDepthIsSampledBelowPixelCentre) {
  // MuJoCo's default 4x MSAA: depth comes from sample 0, 0.375 px below the pixel centre.
  ModelPtr model = LoadModelFromString(kSkyboxXml);
  ASSERT_TRUE(model);
  ASSERT_EQ(model->vis.quality.offsamples, 4);
  DataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  OffscreenRenderer renderer(model.get());
  RgbdFrame frame;
  renderer.RenderCamera(data.get(), "horizon", 320, 240, true, &frame);
  for (int v : {150, 200, 239}) {
    const double expected = HorizonFloorDepth(frame.intrinsics, v + 0.375);
    EXPECT_NEAR(frame.Depth(160, v), expected, 1e-3 * expected) << "row " << v;
  }
}

TEST_F(OffscreenRendererTest, ImageIsRightSideUp) {
  RgbdFrame frame;
  renderer_->RenderCamera(data_, "down", 640, 480, false, &frame);
  EXPECT_TRUE(frame.depth_m.empty());
  int red_count = 0, green_count = 0;
  const Eigen::Vector2d red = Centroid(frame, IsRed, &red_count);
  const Eigen::Vector2d green = Centroid(frame, IsGreen, &green_count);
  ASSERT_GT(red_count, 100);
  ASSERT_GT(green_count, 100);
  // The box at -x is on the left; the marker at +y in the top rows, horizontally centred.
  EXPECT_LT(red.x(), 640 / 3);
  EXPECT_NEAR(red.y(), 239.5, 3.0);
  EXPECT_LT(green.y(), 480 / 3);
  EXPECT_NEAR(green.x(), 319.5, 3.0);
}

TEST_F(OffscreenRendererTest, IntrinsicsAndPoseProjectPointWhereItsColourAppears) {
  for (const auto& [width, height] : {std::pair{640, 480}, {1280, 720}, {321, 241}}) {
    for (const char* camera : {"down", "tilted"}) {
      SCOPED_TRACE(std::string(camera) + " " + std::to_string(width) + "x" +
                   std::to_string(height));
      RgbdFrame frame;
      renderer_->RenderCamera(data_, camera, width, height, true, &frame);
      const Eigen::Vector3d p_W(0.2, 0.15, 0.3);  // blue ball centre
      const Eigen::Vector3d p_C = frame.X_WC.inverse() * p_W;
      const Eigen::Vector2d expected = ProjectToPixel(frame.intrinsics, p_C);
      int count = 0;
      const Eigen::Vector2d seen = Centroid(frame, IsBlue, &count);
      ASSERT_GT(count, 10);
      EXPECT_NEAR(seen.x(), expected.x(), 2.0);
      EXPECT_NEAR(seen.y(), expected.y(), 2.0);
      // The depth there is the ball's near surface (radius 15 mm in front of its centre).
      const float depth = frame.Depth(static_cast<int>(std::round(seen.x())),
                                      static_cast<int>(std::round(seen.y())));
      EXPECT_NEAR(depth, p_C.z() - 0.015, 3e-3);
    }
  }
}

TEST_F(OffscreenRendererTest, PoseMatchesModelCameraPose) {
  const int id = renderer_->CameraId("tilted");
  RgbdFrame frame;
  renderer_->RenderCamera(data_, id, 64, 48, false, &frame);
  const Eigen::Isometry3d X_WC = OpticalPoseOf(model_, data_, id);
  EXPECT_TRUE(frame.X_WC.isApprox(X_WC, 1e-12)) << frame.X_WC.matrix() << "\n" << X_WC.matrix();
  // Optical z looks towards the origin from (1, -1, 1).
  EXPECT_TRUE(X_WC.linear().col(2).isApprox(Eigen::Vector3d(-1, 1, -1).normalized(), 1e-6));
  EXPECT_DOUBLE_EQ(frame.stamp_s, data_->time);
}

TEST_F(OffscreenRendererTest, IntrinsicsFollowVerticalFieldOfView) {
  const CameraIntrinsics intrinsics = IntrinsicsOf(model_, renderer_->CameraId("down"), 640, 480);
  EXPECT_NEAR(intrinsics.fy, 240.0 / std::tan(std::numbers::pi / 6.0), 1e-9);
  EXPECT_DOUBLE_EQ(intrinsics.fx, intrinsics.fy);
  EXPECT_DOUBLE_EQ(intrinsics.cx, 319.5);
  EXPECT_DOUBLE_EQ(intrinsics.cy, 239.5);
  const Eigen::Vector3d p_C = BackProjectPixel(intrinsics, 100.0, 50.0, 2.0);
  EXPECT_TRUE(ProjectToPixel(intrinsics, p_C).isApprox(Eigen::Vector2d(100.0, 50.0)));
  EXPECT_THROW(IntrinsicsOf(model_, 3, 640, 480), std::invalid_argument);
}

TEST_F(OffscreenRendererTest, RendersBufferSizedImages) {
  RgbdFrame frame;
  renderer_->RenderCamera(data_, "down", 640, 480, true, &frame);
  EXPECT_EQ(frame.width(), 640);
  EXPECT_EQ(frame.rgb.size(), 640u * 480u * 3u);
  renderer_->RenderCamera(data_, "down", 1280, 720, true, &frame);
  EXPECT_EQ(frame.height(), 720);
  EXPECT_EQ(frame.depth_m.size(), 1280u * 720u);
  EXPECT_NEAR(frame.Depth(640, 360), 1.0, 1e-3);
}

TEST_F(OffscreenRendererTest, RejectsImageLargerThanBuffer) {
  RgbdFrame frame;
  try {
    renderer_->RenderCamera(data_, "down", 1920, 1080, false, &frame);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "1920x1080"));
    EXPECT_TRUE(Contains(e.what(), "1280x720"));
    EXPECT_TRUE(Contains(e.what(), "offwidth"));
  }
}

TEST_F(OffscreenRendererTest, OptionsEnlargeTheModelsDefaultBuffer) {
  ModelPtr model = LoadModelFromString(kDefaultBufferXml);
  ASSERT_TRUE(model);
  DataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  OffscreenRenderer small(model.get());
  EXPECT_EQ(small.buffer_width(), 640);
  EXPECT_EQ(small.buffer_height(), 480);
  RgbdFrame frame;
  EXPECT_THROW(small.RenderCamera(data.get(), "down", 1280, 720, false, &frame),
               std::invalid_argument);
  OffscreenRendererOptions options;
  options.buffer_width = 1280;
  options.buffer_height = 720;
  OffscreenRenderer large(model.get(), options);
  large.RenderCamera(data.get(), "down", 1280, 720, true, &frame);
  EXPECT_NEAR(frame.Depth(640, 360), 1.0, 1e-3);
  EXPECT_EQ(model->vis.global.offwidth, 640);  // the caller's model is untouched
  // The first renderer still works after the second one made its context current.
  small.RenderCamera(data.get(), "down", 640, 480, true, &frame);
  EXPECT_NEAR(frame.Depth(320, 240), 1.0, 1e-3);
}

TEST_F(OffscreenRendererTest, UnknownCameraErrorListsCameras) {
  RgbdFrame frame;
  try {
    renderer_->RenderCamera(data_, "nope", 64, 48, false, &frame);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "'nope'"));
    EXPECT_TRUE(Contains(e.what(), "'down', 'tilted', 'sky'"));
  }
}

TEST_F(OffscreenRendererTest, FreeViewDrawsOverlayArrowsCameraImagesDoNot) {
  const FreeViewpoint view{Eigen::Vector3d(0, 0, 0.2), 2.0, 90.0, -30.0};
  RgbdFrame frame;
  int count = 0;
  renderer_->RenderFreeView(data_, view, 640, 480, false, &frame);
  Centroid(frame, IsMagenta, &count);
  EXPECT_EQ(count, 0);

  OverlayArrow arrow;
  arrow.from_W = Eigen::Vector3d(0.0, 0.0, 0.3);
  arrow.to_W = Eigen::Vector3d(0.0, 0.0, 0.8);
  arrow.rgba = {1.0f, 0.0f, 1.0f, 1.0f};
  arrow.width_m = 0.02;
  renderer_->SetOverlayArrows({arrow});
  int callback_calls = 0;
  renderer_->SetOverlayCallback([&](mjvScene* scene) {
    ++callback_calls;
    EXPECT_GT(scene->ngeom, 0);
  });
  renderer_->RenderFreeView(data_, view, 640, 480, true, &frame);
  const Eigen::Vector2d arrow_centre = Centroid(frame, IsMagenta, &count);
  EXPECT_GT(count, 200);
  EXPECT_EQ(callback_calls, 1);
  // The arrow points up: it sits above the image centre (which looks at z = 0.2).
  EXPECT_LT(arrow_centre.y(), 240);
  // The arrow spans from `from_W` to `to_W`: its magenta rows run between their projections
  // (this also checks the free view's pose and intrinsics).
  int top_row = frame.height(), bottom_row = -1;
  for (int v = 0; v < frame.height(); ++v) {
    for (int u = 0; u < frame.width(); ++u) {
      if (IsMagenta(frame.Rgb(u, v, 0), frame.Rgb(u, v, 1), frame.Rgb(u, v, 2))) {
        top_row = std::min(top_row, v);
        bottom_row = std::max(bottom_row, v);
      }
    }
  }
  const Eigen::Isometry3d X_CW = frame.X_WC.inverse();
  EXPECT_NEAR(top_row, ProjectToPixel(frame.intrinsics, X_CW * arrow.to_W).y(), 3.0);
  EXPECT_NEAR(bottom_row, ProjectToPixel(frame.intrinsics, X_CW * arrow.from_W).y(), 3.0);
  EXPECT_NEAR(arrow_centre.x(), ProjectToPixel(frame.intrinsics, X_CW * arrow.to_W).x(), 2.0);

  renderer_->RenderCamera(data_, "down", 640, 480, false, &frame);
  Centroid(frame, IsMagenta, &count);
  EXPECT_EQ(count, 0);
  EXPECT_EQ(callback_calls, 1);

  renderer_->ClearOverlays();
  renderer_->RenderFreeView(data_, view, 640, 480, false, &frame);
  Centroid(frame, IsMagenta, &count);
  EXPECT_EQ(count, 0);
}

TEST_F(OffscreenRendererTest, OverlayBoxesAndSegmentsAreDrawnWhereTheyAre) {
  const FreeViewpoint view{Eigen::Vector3d(0, 0, 0.2), 2.0, 90.0, -30.0};
  RgbdFrame frame;
  OverlayBox box;
  box.centre_W = Eigen::Vector3d(0.3, 0.0, 0.5);
  box.half_size_m = Eigen::Vector3d::Constant(0.04);
  box.rgba = {1.0f, 0.0f, 1.0f, 1.0f};
  OverlaySegment segment;
  segment.from_W = Eigen::Vector3d(-0.5, 0.0, 0.5);
  segment.to_W = Eigen::Vector3d(-0.2, 0.0, 0.5);
  segment.width_m = 0.015;
  segment.rgba = {1.0f, 0.0f, 1.0f, 1.0f};
  OverlayBox flat = box;
  flat.half_size_m.z() = 0.0;
  renderer_->SetOverlayCallback([&](mjvScene* scene) {
    EXPECT_TRUE(AppendBoxGeom(box, scene));
    EXPECT_TRUE(AppendSegmentGeom(segment, scene));
    EXPECT_FALSE(AppendBoxGeom(flat, scene));  // degenerate: refused
    OverlaySegment point = segment;
    point.to_W = point.from_W;
    EXPECT_FALSE(AppendSegmentGeom(point, scene));
  });
  renderer_->RenderFreeView(data_, view, 640, 480, false, &frame);
  const Eigen::Isometry3d X_CW = frame.X_WC.inverse();
  const auto magenta_near = [&](const Eigen::Vector3d& p_W) {
    const Eigen::Vector2d uv = ProjectToPixel(frame.intrinsics, X_CW * p_W);
    const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
    return IsMagenta(frame.Rgb(u, v, 0), frame.Rgb(u, v, 1), frame.Rgb(u, v, 2));
  };
  EXPECT_TRUE(magenta_near(box.centre_W));
  EXPECT_TRUE(magenta_near(0.5 * (segment.from_W + segment.to_W)));
  EXPECT_FALSE(magenta_near(Eigen::Vector3d(0.05, 0.0, 0.5)));  // between them
}

TEST_F(OffscreenRendererTest, ReportsFrameTime) {
  RgbdFrame frame;
  for (int multisamples : {4, 0}) {
    OffscreenRendererOptions options;
    options.multisamples = multisamples;
    OffscreenRenderer renderer(model_, options);
    for (const auto& [width, height] : {std::pair{640, 480}, {1280, 720}}) {
      for (bool pretty : {false, true}) {
        renderer.SetShadows(pretty);
        renderer.SetReflections(pretty);
        renderer.RenderCamera(data_, "tilted", width, height, true, &frame);  // warm up
        constexpr int kFrames = 10;
        const auto start = std::chrono::steady_clock::now();
        for (int i = 0; i < kFrames; ++i) {
          renderer.RenderCamera(data_, "tilted", width, height, true, &frame);
        }
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count() /
            kFrames;
        std::printf("[ timing ] %4dx%-4d RGB+depth, %d samples, shadows+reflections %s: %5.1f ms\n",
                    width, height, multisamples, pretty ? "on " : "off", ms);
      }
    }
  }
}

}  // namespace
}  // namespace marionette
