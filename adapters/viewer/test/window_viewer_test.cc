// Specification of WindowViewer: errors without a display (always run), and with a display
// (skipped without one; run under `xvfb-run -a`): the window shows the scene from the scene
// camera or the model's centre, with arrows and status text, Sync paces to real time, and
// Sync returns false once the window is closed.

#include "marionette/viewer/window_viewer.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace marionette {
namespace {

// Passes when `text` contains `part`; prints the whole text otherwise.
::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

// A grey floor and a red box seen straight down by `scene_camera`; a falling ball so that
// stepping changes the state.
constexpr char kSceneXml[] = R"(
<mujoco model="viewer_test">
  <visual>
    <headlight ambient="0.5 0.5 0.5" diffuse="0.4 0.4 0.4" specular="0 0 0"/>
  </visual>
  <asset>
    <material name="matte_red" rgba="1 0 0 1" specular="0"/>
    <material name="matte_grey" rgba="0.5 0.5 0.5 1" specular="0"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" size="3 3 0.1" material="matte_grey"/>
    <geom name="red_box" type="box" pos="0 0 0.05" size="0.1 0.1 0.05" material="matte_red"/>
    <camera name="scene_camera" pos="0 0 2" fovy="45"/>
    <body name="ball" pos="1 1 1">
      <freejoint/>
      <geom type="sphere" size="0.05" rgba="0.5 0.5 0.5 1"/>
    </body>
  </worldbody>
</mujoco>
)";

// Only a red box away from the origin, no camera: the free camera must find it.
constexpr char kNoCameraXml[] = R"(
<mujoco model="viewer_test_no_camera">
  <asset>
    <material name="matte_red" rgba="1 0 0 1" specular="0"/>
  </asset>
  <worldbody>
    <light pos="3 3 5" dir="0 0 -1" directional="true"/>
    <geom name="red_box" type="box" pos="2 3 1" size="0.2 0.2 0.2" material="matte_red"/>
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

// An RGB frame from WindowViewer::CaptureFrame.
struct Frame {
  std::vector<unsigned char> rgb;
  int width = 0;
  int height = 0;
  const unsigned char* At(int u, int v) const {
    return rgb.data() + (static_cast<std::size_t>(v) * width + u) * 3;
  }
  // Number of pixels in [u0, u1) x [v0, v1) for which `match(r, g, b)` holds.
  template <typename Match>
  int Count(Match match, int u0, int v0, int u1, int v1) const {
    int count = 0;
    for (int v = v0; v < v1; ++v) {
      for (int u = u0; u < u1; ++u) count += match(At(u, v)[0], At(u, v)[1], At(u, v)[2]);
    }
    return count;
  }
  template <typename Match>
  int Count(Match match) const {
    return Count(match, 0, 0, width, height);
  }
};

Frame Capture(WindowViewer* viewer) {
  Frame frame;
  frame.rgb = viewer->CaptureFrame(&frame.width, &frame.height);
  return frame;
}

bool IsRed(int r, int g, int b) { return r > g + 80 && r > b + 80; }
bool IsGreen(int r, int g, int b) { return g > r + 80 && g > b + 80; }
bool IsWhite(int r, int g, int b) { return r > 200 && g > 200 && b > 200; }

// Sets or unsets an environment variable for the scope, restoring the previous value.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = std::string(old);
    if (value != nullptr) {
      setenv(name, value, 1);
    } else {
      unsetenv(name);
    }
  }
  ~ScopedEnvironment() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// Each test gets the scene model and state and fails on any MuJoCo warning.
class WindowViewerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadModelFromString(kSceneXml);
    ASSERT_NE(model_, nullptr);
    data_.reset(mj_makeData(model_.get()));
    mj_forward(model_.get(), data_.get());
    mujoco_warnings.clear();
    mju_user_warning = RecordWarning;
  }
  void TearDown() override {
    mju_user_warning = nullptr;
    for (const std::string& warning : mujoco_warnings)
      ADD_FAILURE() << "MuJoCo warning: " << warning;
  }

  ModelPtr model_;
  DataPtr data_;
};

// Skips the test, with the reason, where no window can be opened.
#define SKIP_WITHOUT_DISPLAY()                                                            \
  if (!WindowViewer::DisplayAvailable())                                                  \
  GTEST_SKIP() << "no display (DISPLAY/WAYLAND_DISPLAY unset or GLFW cannot start); run " \
                  "under xvfb-run -a to test the window"

TEST_F(WindowViewerTest, WithoutDisplayIsUnavailableAndConstructorSaysWhy) {
  const ScopedEnvironment no_x11("DISPLAY", nullptr);
  const ScopedEnvironment no_wayland("WAYLAND_DISPLAY", nullptr);
  EXPECT_FALSE(WindowViewer::DisplayAvailable());
  try {
    WindowViewer viewer(model_.get(), "no display");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "no display"));
    EXPECT_TRUE(Contains(e.what(), "DISPLAY and WAYLAND_DISPLAY are unset"));
  }
}

TEST_F(WindowViewerTest, RejectsNullModelAndBadSize) {
  try {
    WindowViewer viewer(nullptr, "null");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "model is null"));
  }
  try {
    WindowViewer viewer(model_.get(), "bad size", 0, 720);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "window size 0x720"));
  }
}

TEST_F(WindowViewerTest, OpensSyncsFramesAndReportsClosing) {
  SKIP_WITHOUT_DISPLAY();
  WindowViewer viewer(model_.get(), "viewer test", 640, 480);
  viewer.SetRealTimeFactor(0.0);
  for (int i = 0; i < 5; ++i) {
    mj_step(model_.get(), data_.get());
    EXPECT_TRUE(viewer.Sync(data_.get(), data_->time));
  }
  EXPECT_FALSE(viewer.closed());
  viewer.Close();
  EXPECT_TRUE(viewer.closed());
  EXPECT_FALSE(viewer.Sync(data_.get(), data_->time));
}

TEST_F(WindowViewerTest, StartsFromSceneCamera) {
  // scene_camera looks straight down at the red box: the image centre is red.
  SKIP_WITHOUT_DISPLAY();
  WindowViewer viewer(model_.get(), "scene camera", 640, 480);
  viewer.SetStatusVisible(false);
  ASSERT_TRUE(viewer.Sync(data_.get(), data_->time));
  const Frame frame = Capture(&viewer);
  ASSERT_EQ(frame.width, 640);
  ASSERT_EQ(frame.height, 480);
  const unsigned char* centre = frame.At(320, 240);
  EXPECT_TRUE(IsRed(centre[0], centre[1], centre[2]))
      << "centre pixel " << +centre[0] << " " << +centre[1] << " " << +centre[2];
  // The box (0.2 m wide, 1.9 m away, fovy 45 deg) spans ~0.13 of the image height.
  const int red = frame.Count(IsRed);
  EXPECT_GT(red, 40 * 40);
  EXPECT_LT(red, 90 * 90);
}

TEST_F(WindowViewerTest, WithoutSceneCameraLooksAtModelCentre) {
  SKIP_WITHOUT_DISPLAY();
  const ModelPtr model = LoadModelFromString(kNoCameraXml);
  ASSERT_NE(model, nullptr);
  const DataPtr data(mj_makeData(model.get()));
  mj_forward(model.get(), data.get());
  WindowViewer viewer(model.get(), "no camera", 640, 480);
  viewer.SetStatusVisible(false);
  ASSERT_TRUE(viewer.Sync(data.get(), data->time));
  const Frame frame = Capture(&viewer);
  const unsigned char* centre = frame.At(frame.width / 2, frame.height / 2);
  EXPECT_TRUE(IsRed(centre[0], centre[1], centre[2]))
      << "centre pixel " << +centre[0] << " " << +centre[1] << " " << +centre[2];
}

TEST_F(WindowViewerTest, DrawsOverlayArrows) {
  SKIP_WITHOUT_DISPLAY();
  WindowViewer viewer(model_.get(), "arrows", 640, 480);
  viewer.SetStatusVisible(false);
  ASSERT_TRUE(viewer.Sync(data_.get(), data_->time));
  EXPECT_EQ(Capture(&viewer).Count(IsGreen), 0);

  OverlayArrow arrow;
  arrow.from_W = Eigen::Vector3d(0.2, -0.3, 0.1);
  arrow.to_W = Eigen::Vector3d(0.5, -0.3, 0.1);
  arrow.rgba = {0.0f, 1.0f, 0.0f, 1.0f};
  arrow.width_m = 0.02;
  viewer.SetOverlayArrows({arrow});
  EXPECT_GT(Capture(&viewer).Count(IsGreen), 100);

  viewer.ClearOverlays();
  EXPECT_EQ(Capture(&viewer).Count(IsGreen), 0);
}

TEST_F(WindowViewerTest, StatusTextIsDrawnTopLeftAndCanBeHidden) {
  SKIP_WITHOUT_DISPLAY();
  WindowViewer viewer(model_.get(), "status", 640, 480);
  viewer.SetStatusText("phase: reach\nforce: 3.2 N");
  ASSERT_TRUE(viewer.Sync(data_.get(), data_->time));
  const int shown = Capture(&viewer).Count(IsWhite, 0, 0, 320, 160);
  viewer.SetStatusVisible(false);
  const int hidden = Capture(&viewer).Count(IsWhite, 0, 0, 320, 160);
  EXPECT_GT(shown, 200);
  EXPECT_LT(hidden, shown / 10);
}

TEST_F(WindowViewerTest, SharesTheThreadWithAnOffscreenRenderer) {
  // Alternating EGL contexts on one thread; a GLX window here would abort with BadAccess.
  SKIP_WITHOUT_DISPLAY();
  std::unique_ptr<OffscreenRenderer> renderer;
  try {
    renderer = std::make_unique<OffscreenRenderer>(model_.get());
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << "no headless OpenGL here: " << e.what();
  }
  WindowViewer viewer(model_.get(), "with offscreen renderer", 640, 480);
  EXPECT_EQ(viewer.gl_context_api(), "EGL");
  viewer.SetStatusVisible(false);
  viewer.SetRealTimeFactor(0.0);
  RgbdFrame image;
  for (int i = 0; i < 3; ++i) {
    renderer->RenderCamera(data_.get(), "scene_camera", 320, 240, false, &image);
    ASSERT_TRUE(viewer.Sync(data_.get(), i * 0.1));
  }
  const Frame frame = Capture(&viewer);
  renderer->RenderCamera(data_.get(), "scene_camera", 320, 240, false, &image);
  const unsigned char* window_centre = frame.At(320, 240);
  EXPECT_TRUE(IsRed(window_centre[0], window_centre[1], window_centre[2]));
  EXPECT_TRUE(IsRed(image.Rgb(160, 120, 0), image.Rgb(160, 120, 1), image.Rgb(160, 120, 2)));
}

TEST_F(WindowViewerTest, UnpacedSyncDoesNotWait) {
  SKIP_WITHOUT_DISPLAY();
  WindowViewer viewer(model_.get(), "unpaced", 320, 240);
  viewer.SetRealTimeFactor(0.0);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 200; ++i) ASSERT_TRUE(viewer.Sync(data_.get(), i * 1.0));
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(elapsed_s, 1.0);  // 200 s of simulation time
}

TEST_F(WindowViewerTest, PacedSyncWaitsUntilWallTimeCatchesUp) {
  SKIP_WITHOUT_DISPLAY();
  WindowViewer viewer(model_.get(), "paced", 320, 240);
  EXPECT_EQ(viewer.real_time_factor(), 1.0);
  // The first Sync starts the count, the second returns 0.2 s after it.
  auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(viewer.Sync(data_.get(), 0.0));
  ASSERT_TRUE(viewer.Sync(data_.get(), 0.2));
  double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(elapsed_s, 0.2);
  EXPECT_LT(elapsed_s, 0.4);

  // At 4x, 0.4 s of simulation take 0.1 s.
  viewer.SetRealTimeFactor(4.0);
  start = std::chrono::steady_clock::now();
  ASSERT_TRUE(viewer.Sync(data_.get(), 0.2));
  ASSERT_TRUE(viewer.Sync(data_.get(), 0.6));
  elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_GE(elapsed_s, 0.1);
  EXPECT_LT(elapsed_s, 0.3);
}

TEST_F(WindowViewerTest, RejectsBadRealTimeFactorAndNullData) {
  SKIP_WITHOUT_DISPLAY();
  WindowViewer viewer(model_.get(), "bad arguments", 320, 240);
  try {
    viewer.SetRealTimeFactor(-1.0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "real-time factor -1"));
  }
  EXPECT_THROW(viewer.Sync(nullptr, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace marionette
