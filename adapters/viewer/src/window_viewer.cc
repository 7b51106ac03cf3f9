#include "marionette/viewer/window_viewer.h"

#include <GLFW/glfw3.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "marionette/viewer/real_time_pacer.h"

namespace marionette {
namespace {

using Clock = RealTimePacer::Clock;

constexpr char kSceneCameraName[] = "scene_camera";
constexpr auto kFramePeriod = std::chrono::microseconds(16667);  // at most 60 frames per second
constexpr double kMeasurePeriodS = 0.5;  // window of the measured real-time factor
constexpr double kMinMaxLagS = 0.1;  // the simulation may fall this far behind and catch up
constexpr double kPausedRedrawPeriodS = 0.1;  // redraw while paused without input

// GLFW is initialised once per process while viewers exist; glfwTerminate would destroy every
// window, so it runs only when the last viewer goes.
std::mutex glfw_mutex;
int live_viewers = 0;

bool EnvironmentHasDisplay() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 != nullptr && x11[0] != '\0') || (wayland != nullptr && wayland[0] != '\0');
}

// GLFW's description of its last error, or "unknown error".
std::string GlfwError() {
  const char* description = nullptr;
  const int code = glfwGetError(&description);
  if (code == GLFW_NO_ERROR || description == nullptr) return "unknown error";
  return std::string(description) + " (GLFW error 0x" + [code] {
    char hex[16];
    std::snprintf(hex, sizeof(hex), "%X", code);
    return std::string(hex);
  }() + ")";
}

std::string DisplayName() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  std::string name = "DISPLAY=";
  name += x11 != nullptr ? x11 : "(unset)";
  name += ", WAYLAND_DISPLAY=";
  name += wayland != nullptr ? wayland : "(unset)";
  return name;
}

// mjr_overlay copies at most mjMAXOVERLAY - 1 characters.
std::string Truncated(std::string text) {
  if (text.size() >= mjMAXOVERLAY) text.resize(mjMAXOVERLAY - 1);
  return text;
}

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

// Holds GLFW initialised for the lifetime of one viewer. Throws std::runtime_error naming
// the display and GLFW's error when there is no display or GLFW cannot start.
class GlfwSession {
 public:
  explicit GlfwSession(const std::string& title) {
    if (!EnvironmentHasDisplay()) {
      throw std::runtime_error("WindowViewer: cannot open window '" + title +
                               "': no display (DISPLAY and WAYLAND_DISPLAY are unset); run "
                               "headless or under xvfb-run");
    }
    const std::lock_guard<std::mutex> lock(glfw_mutex);
    if (glfwInit() != GLFW_TRUE) {
      throw std::runtime_error("WindowViewer: cannot open window '" + title +
                               "': GLFW failed to initialise on " + DisplayName() + ": " +
                               GlfwError());
    }
    ++live_viewers;
  }
  ~GlfwSession() {
    const std::lock_guard<std::mutex> lock(glfw_mutex);
    if (--live_viewers == 0) glfwTerminate();
  }
  GlfwSession(const GlfwSession&) = delete;
  GlfwSession& operator=(const GlfwSession&) = delete;
};

}  // namespace

struct WindowViewer::Impl {
  GlfwSession glfw;  // first member: initialised before and terminated after the window
  const mjModel* model;
  GLFWwindow* window = nullptr;
  mjvCamera camera;
  mjvOption option;
  mjvScene scene;
  mjrContext context;
  int scene_camera_id = -1;  // model camera `scene_camera`, -1 = none
  std::string context_api = "EGL";  // how the window's GL context was made

  RealTimePacer pacer;
  bool paused = false;
  bool step_once = false;  // right arrow while paused: let one Sync through
  bool closed = false;

  std::vector<OverlayArrow> arrows;
  std::function<void(mjvScene*)> overlay_callback;
  std::string status_text;
  bool status_visible = true;
  bool shadows = true;
  bool reflections = true;

  const mjData* last_data = nullptr;  // state shown by the last Sync
  double last_sim_time_s = 0.0;
  Clock::time_point next_frame{};

  // Measured real-time factor over about kMeasurePeriodS of wall time; NaN = not yet known.
  Clock::time_point measure_wall{};
  double measure_sim_s = 0.0;
  bool measuring = false;
  double measured_factor = std::numeric_limits<double>::quiet_NaN();

  // Mouse state, as in MuJoCo's simulate.
  bool button_left = false;
  bool button_middle = false;
  bool button_right = false;
  double last_x = 0.0;  // cursor position of the last event, screen coordinates
  double last_y = 0.0;
  bool cursor_known = false;

  Impl(const mjModel* m, const std::string& title, int width, int height)
      : glfw(title), model(m) {
    // Window with a compatibility-profile context (MuJoCo 2.2 draws with legacy GL), made
    // with EGL like OffscreenRenderer's: with libglvnd a thread cannot switch between a GLX
    // and an EGL context (glXMakeCurrent fails with X error BadAccess, which kills the
    // process), so GLX is only the fallback where EGL cannot make a window. No vsync, since
    // the 60 Hz limit paces frames and a blocking swap would slow the simulation.
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_SAMPLES, 4);
    glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_EGL_CONTEXT_API);
    window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (window == nullptr) {
      const std::string egl_error = GlfwError();
      glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_NATIVE_CONTEXT_API);
      window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
      if (window == nullptr) {
        throw std::runtime_error("WindowViewer: cannot open a " + std::to_string(width) + "x" +
                                 std::to_string(height) + " window '" + title + "' on " +
                                 DisplayName() + ": with EGL: " + egl_error +
                                 "; with GLX: " + GlfwError());
      }
      context_api = "GLX";
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(0);

    // MuJoCo's abstract scene and GL context (window framebuffer plus offscreen buffer).
    mjv_defaultCamera(&camera);
    mjv_defaultOption(&option);
    mjv_defaultScene(&scene);
    mjr_defaultContext(&context);
    mjv_makeScene(model, &scene, 10000);
    mjr_makeContext(model, &context, mjFONTSCALE_150);
    if (!context.windowAvailable) {
      mjr_freeContext(&context);
      mjv_freeScene(&scene);
      glfwMakeContextCurrent(nullptr);
      glfwDestroyWindow(window);
      throw std::runtime_error("WindowViewer: MuJoCo found no window framebuffer in the GL "
                               "context of window '" + title + "' on " + DisplayName());
    }
    mjr_setBuffer(mjFB_WINDOW, &context);
    glfwMakeContextCurrent(nullptr);

    // Start from the scene camera when the model has one, else look at the model's centre.
    scene_camera_id = mj_name2id(model, mjOBJ_CAMERA, kSceneCameraName);
    mjv_defaultFreeCamera(model, &camera);
    if (scene_camera_id >= 0) {
      camera.type = mjCAMERA_FIXED;
      camera.fixedcamid = scene_camera_id;
    }

    glfwSetWindowUserPointer(window, this);
    glfwSetKeyCallback(window, &Impl::OnKey);
    glfwSetMouseButtonCallback(window, &Impl::OnMouseButton);
    glfwSetCursorPosCallback(window, &Impl::OnCursorPos);
    glfwSetScrollCallback(window, &Impl::OnScroll);
  }

  ~Impl() {
    if (window == nullptr) return;
    glfwMakeContextCurrent(window);
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
    glfwMakeContextCurrent(nullptr);
    glfwDestroyWindow(window);
  }

  static Impl* From(GLFWwindow* window) {
    return static_cast<Impl*>(glfwGetWindowUserPointer(window));
  }

  bool ShouldClose() const { return closed || glfwWindowShouldClose(window); }

  // A free camera with the view of the fixed scene camera: same eye and direction, looking at
  // the point on the view axis nearest to the model's centre.
  void SwitchToFreeCamera() {
    if (camera.type == mjCAMERA_FREE) return;
    camera.type = mjCAMERA_FREE;
    if (last_data == nullptr || scene_camera_id < 0) return;
    const mjtNum* eye = last_data->cam_xpos + 3 * scene_camera_id;
    const mjtNum* xmat = last_data->cam_xmat + 9 * scene_camera_id;
    // MuJoCo cameras look along their -z axis (third column of the row-major xmat).
    const mjtNum forward[3] = {-xmat[2], -xmat[5], -xmat[8]};
    mjtNum to_centre[3];
    mju_sub3(to_centre, model->stat.center, eye);
    const mjtNum distance = std::max(mju_dot3(to_centre, forward), 0.1 * model->stat.extent);
    for (int i = 0; i < 3; ++i) camera.lookat[i] = eye[i] + distance * forward[i];
    camera.distance = distance;
    camera.azimuth = std::atan2(forward[1], forward[0]) * 180.0 / mjPI;
    camera.elevation = std::asin(std::clamp(forward[2], -1.0, 1.0)) * 180.0 / mjPI;
  }

  void ToggleCamera() {
    if (camera.type == mjCAMERA_FIXED) {
      SwitchToFreeCamera();
    } else if (scene_camera_id >= 0) {
      camera.type = mjCAMERA_FIXED;
      camera.fixedcamid = scene_camera_id;
    }
  }

  void SetPaused(bool pause) {
    paused = pause;
    step_once = false;
    pacer.Restart();
    measuring = false;
    measured_factor = std::numeric_limits<double>::quiet_NaN();
  }

  static void OnKey(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
    Impl* self = From(window);
    if (action == GLFW_RELEASE) return;
    if (key == GLFW_KEY_SPACE && action == GLFW_PRESS) {
      self->SetPaused(!self->paused);
    } else if (key == GLFW_KEY_C && action == GLFW_PRESS) {
      self->ToggleCamera();
    } else if (key == GLFW_KEY_RIGHT && self->paused) {
      self->step_once = true;
    }
  }

  static void OnMouseButton(GLFWwindow* window, int /*button*/, int /*action*/, int /*mods*/) {
    Impl* self = From(window);
    self->button_left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    self->button_middle = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
    self->button_right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    // The drag starts from the last cursor event, not from glfwGetCursorPos: on X11 that
    // queries the pointer now, ahead of the motion events still queued behind this one.
    if (!self->cursor_known) {
      glfwGetCursorPos(window, &self->last_x, &self->last_y);
      self->cursor_known = true;
    }
  }

  // Drags move the free camera as in MuJoCo's simulate, scaled by the window height.
  static void OnCursorPos(GLFWwindow* window, double x, double y) {
    Impl* self = From(window);
    const double dx = x - self->last_x;
    const double dy = y - self->last_y;
    self->last_x = x;
    self->last_y = y;
    self->cursor_known = true;
    if (!self->button_left && !self->button_middle && !self->button_right) return;
    int width = 0, height = 0;
    glfwGetWindowSize(window, &width, &height);
    if (height <= 0) return;
    const bool shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                       glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    int action = mjMOUSE_ZOOM;
    if (self->button_right) {
      action = shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
    } else if (self->button_left) {
      action = shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
    }
    self->SwitchToFreeCamera();
    mjv_moveCamera(self->model, action, dx / height, dy / height, &self->scene, &self->camera);
  }

  static void OnScroll(GLFWwindow* window, double /*x_offset*/, double y_offset) {
    Impl* self = From(window);
    self->SwitchToFreeCamera();
    mjv_moveCamera(self->model, mjMOUSE_ZOOM, 0.0, -0.05 * y_offset, &self->scene,
                   &self->camera);
  }

  // Updates the measured real-time factor with the state shown at wall time `now`.
  void Measure(double sim_time_s, Clock::time_point now) {
    if (!measuring || sim_time_s < measure_sim_s) {
      measuring = true;
      measure_wall = now;
      measure_sim_s = sim_time_s;
      return;
    }
    const double wall_s = std::chrono::duration<double>(now - measure_wall).count();
    if (wall_s < kMeasurePeriodS) return;
    measured_factor = (sim_time_s - measure_sim_s) / wall_s;
    measure_wall = now;
    measure_sim_s = sim_time_s;
  }

  void DrawStatus(const mjrRect& viewport) {
    std::string titles = "Time\nSpeed";
    std::string values = Format("%.3f s", last_sim_time_s) + "\n";
    const double target = pacer.factor();
    const std::string measured =
        std::isnan(measured_factor) ? std::string("-") : Format("%.2fx", measured_factor);
    values += measured + (target > 0.0 ? Format(" (target %gx)", target) : " (unpaced)");
    titles += "\nCamera";
    values += camera.type == mjCAMERA_FIXED ? std::string("\n") + kSceneCameraName
                                            : std::string("\nfree");
    if (paused) {
      titles += "\nPAUSED";
      values += "\nspace: resume, right: step";
    }
    if (!status_text.empty()) {
      // First user line under the title "Status", the others under blank titles.
      titles += "\nStatus";
      values += "\n";
      for (char c : status_text) {
        if (c == '\n') titles += "\n";
        values += c;
      }
    }
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, Truncated(titles).c_str(),
                Truncated(values).c_str(), &context);
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport,
                "left drag: rotate   right drag: move   scroll: zoom   space: pause   C: camera",
                nullptr, &context);
  }

  // Draws the last synced state into the back buffer; returns the viewport drawn.
  mjrRect Render() {
    glfwMakeContextCurrent(window);
    mjv_updateScene(model, const_cast<mjData*>(last_data), &option, nullptr, &camera, mjCAT_ALL,
                    &scene);
    for (const OverlayArrow& arrow : arrows) AppendArrowGeom(arrow, &scene);
    if (overlay_callback) overlay_callback(&scene);
    scene.flags[mjRND_SHADOW] = shadows;
    scene.flags[mjRND_REFLECTION] = reflections;

    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    const mjrRect viewport = {0, 0, width, height};
    mjr_setBuffer(mjFB_WINDOW, &context);
    mjr_render(viewport, &scene, &context);
    if (status_visible) DrawStatus(viewport);
    return viewport;
  }

  // Renders and shows a frame, then handles the input that arrived. The next frame is due
  // after 1/60 s, and no sooner than the time this one took, so that drawing takes at most
  // half the wall time when rendering is slow (software GL).
  void Frame() {
    const Clock::time_point start = Clock::now();
    if (!paused) Measure(last_sim_time_s, start);
    Render();
    glfwSwapBuffers(window);
    glfwMakeContextCurrent(nullptr);
    glfwPollEvents();
    const Clock::time_point end = Clock::now();
    next_frame = std::max(start + kFramePeriod, end + (end - start));
    // Let the simulation catch up with the time spent drawing, not lose it.
    const double frame_s = std::chrono::duration<double>(end - start).count();
    pacer.SetMaxLag(std::max(kMinMaxLagS, 2.0 * frame_s));
  }

  bool Sync(const mjData* data, double sim_time_s) {
    if (ShouldClose()) return false;
    last_data = data;
    last_sim_time_s = sim_time_s;
    Clock::time_point now = Clock::now();
    if (sim_time_s < measure_sim_s) measuring = false;  // reset: restart the measurement
    const Clock::time_point due = pacer.DueTime(sim_time_s, now);

    // Draw when a frame is due; sleep until the step is due in wall time, drawing on the way
    // when it is long.
    for (;;) {
      if (now >= next_frame) {
        Frame();
        if (ShouldClose()) return false;
      }
      // While paused, keep drawing and handling input until resumed or one step is asked for.
      if (paused) {
        while (paused && !step_once) {
          glfwWaitEventsTimeout(kPausedRedrawPeriodS);  // wakes at once on input
          if (ShouldClose()) return false;
          Frame();
          if (ShouldClose()) return false;
        }
        step_once = false;
        pacer.Restart();
        return true;
      }
      if (now >= due) return true;
      std::this_thread::sleep_until(std::min(due, next_frame));
      now = Clock::now();
    }
  }
};

bool WindowViewer::DisplayAvailable() {
  if (!EnvironmentHasDisplay()) return false;
  const std::lock_guard<std::mutex> lock(glfw_mutex);
  // glfwInit is a no-op when GLFW is initialised; GLFW stays initialised for later viewers.
  if (glfwInit() == GLFW_TRUE) return true;
  glfwGetError(nullptr);  // clear the error
  return false;
}

WindowViewer::WindowViewer(const mjModel* model, std::string title, int width, int height) {
  if (model == nullptr) throw std::invalid_argument("WindowViewer: model is null");
  if (width < 1 || height < 1 || width > 16384 || height > 16384) {
    throw std::invalid_argument("WindowViewer: window size " + std::to_string(width) + "x" +
                                std::to_string(height) + " out of range; expected 1..16384");
  }
  impl_ = std::make_unique<Impl>(model, title, width, height);
}

WindowViewer::~WindowViewer() = default;
WindowViewer::WindowViewer(WindowViewer&&) noexcept = default;
WindowViewer& WindowViewer::operator=(WindowViewer&&) noexcept = default;

bool WindowViewer::Sync(const mjData* data, double sim_time_s) {
  if (data == nullptr) throw std::invalid_argument("WindowViewer::Sync: data is null");
  return impl_->Sync(data, sim_time_s);
}

void WindowViewer::SetRealTimeFactor(double factor) {
  if (!std::isfinite(factor) || factor < 0.0) {
    throw std::invalid_argument("WindowViewer: real-time factor " + std::to_string(factor) +
                                " invalid; expected a finite value >= 0 (0 = unpaced)");
  }
  impl_->pacer.SetFactor(factor);
  impl_->measuring = false;
}

double WindowViewer::real_time_factor() const { return impl_->pacer.factor(); }

void WindowViewer::SetOverlayArrows(std::vector<OverlayArrow> arrows) {
  impl_->arrows = std::move(arrows);
}

void WindowViewer::SetOverlayCallback(std::function<void(mjvScene*)> callback) {
  impl_->overlay_callback = std::move(callback);
}

void WindowViewer::ClearOverlays() {
  impl_->arrows.clear();
  impl_->overlay_callback = nullptr;
}

void WindowViewer::SetShadows(bool enabled) { impl_->shadows = enabled; }
void WindowViewer::SetReflections(bool enabled) { impl_->reflections = enabled; }

void WindowViewer::SetStatusText(std::string text) { impl_->status_text = std::move(text); }
void WindowViewer::SetStatusVisible(bool visible) { impl_->status_visible = visible; }
void WindowViewer::SetPaused(bool paused) { impl_->SetPaused(paused); }
bool WindowViewer::paused() const { return impl_->paused; }

void WindowViewer::Close() {
  impl_->closed = true;
  glfwHideWindow(impl_->window);
}

bool WindowViewer::closed() const { return impl_->ShouldClose(); }

std::vector<unsigned char> WindowViewer::CaptureFrame(int* width, int* height) {
  *width = 0;
  *height = 0;
  if (impl_->last_data == nullptr || impl_->ShouldClose()) return {};
  const mjrRect viewport = impl_->Render();
  std::vector<unsigned char> bottom_up(static_cast<std::size_t>(viewport.width) *
                                       viewport.height * 3);
  mjr_readPixels(bottom_up.data(), nullptr, viewport, &impl_->context);
  glfwSwapBuffers(impl_->window);
  glfwMakeContextCurrent(nullptr);

  // Flip rows so that row 0 is the top of the image.
  const std::size_t row_bytes = static_cast<std::size_t>(viewport.width) * 3;
  std::vector<unsigned char> rgb(bottom_up.size());
  for (int v = 0; v < viewport.height; ++v) {
    std::memcpy(rgb.data() + row_bytes * v,
                bottom_up.data() + row_bytes * (viewport.height - 1 - v), row_bytes);
  }
  *width = viewport.width;
  *height = viewport.height;
  return rgb;
}

const std::string& WindowViewer::gl_context_api() const { return impl_->context_api; }
const mjModel* WindowViewer::model() const { return impl_->model; }

}  // namespace marionette
