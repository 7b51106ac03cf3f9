#pragma once
// An interactive window that shows a running MuJoCo simulation, for use when a display exists
// (X11 through GLFW; Wayland sessions through XWayland). The simulation loop calls Sync after each step; the viewer
//   - renders at most 60 frames per second of wall time, and spends at most about half the
//     wall time drawing when frames are slow (software GL); Sync returns at once in between,
//   - paces the loop to real time: Sync sleeps until wall time has caught up with
//       t_wall = t_wall,0 + (t_sim - t_sim,0) / real_time_factor,
//     and when the simulation falls behind by more than max(0.1 s, twice the last frame's
//     drawing time) it restarts the count from the current step instead of racing to catch
//     up (real_time_factor 0 = no pacing),
//   - handles input like MuJoCo's `simulate`: left drag rotates, right drag moves, scroll
//     zooms (shift: horizontal variants), space pauses (Sync then blocks, still drawing and
//     handling input; right arrow advances one Sync while paused), 'C' switches between the
//     model's `scene_camera` and the free camera,
//   - draws OverlayArrow geoms (as OffscreenRenderer does) and status lines at the top left
//     (simulation time, target and measured real-time factor, user text).
//
// Camera at start: the model camera named `scene_camera` when there is one (dragging or 'C'
// switches to a free camera with the same view), else a free camera looking at the model's
// centre (mjModel::stat.center, distance from stat.extent).
//
// Threads: GLFW requires construction, Sync and destruction on the main thread. The viewer
// reads, never owns, the mjModel, which must outlive it; `data` must not be stepped by another
// thread during Sync (MuJoCo uses the mjData stack as scratch while building the scene). Every
// Sync makes the window's GL context current and releases it before returning. The context is
// made with EGL, as OffscreenRenderer's, so both can share a thread; where EGL cannot make a
// window the viewer falls back to GLX, and then an OffscreenRenderer must not be used on the
// same thread (libglvnd refuses to switch between GLX and EGL: X error BadAccess).
//
// Not real-time safe: Sync sleeps, renders and may block indefinitely while paused.
// Throws std::runtime_error from the constructor when there is no display or GLFW cannot
// open the window (the message says which and why), std::invalid_argument for bad arguments.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "marionette/render/offscreen_renderer.h"

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;
typedef struct mjData_ mjData;
struct mjvScene_;
typedef struct mjvScene_ mjvScene;

namespace marionette {

class WindowViewer {
 public:
  // True when DISPLAY or WAYLAND_DISPLAY is set and GLFW initialises (i.e. a window can be
  // expected to open). Cheap after the first call; safe to call while viewers exist.
  static bool DisplayAvailable();

  // Opens a `width` x `height` window (screen coordinates) called `title`.
  // Throws std::invalid_argument for a null model or a size outside 1..16384, and
  // std::runtime_error when no display is set or GLFW fails (with GLFW's error text).
  WindowViewer(const mjModel* model, std::string title, int width = 1280, int height = 720);
  ~WindowViewer();
  WindowViewer(WindowViewer&&) noexcept;
  WindowViewer& operator=(WindowViewer&&) noexcept;
  WindowViewer(const WindowViewer&) = delete;
  WindowViewer& operator=(const WindowViewer&) = delete;

  // Shows `data` (mj_forward or mj_step has run on it) at simulation time `sim_time_s`, paced
  // as described above. Returns false once the window was closed (by the user or Close()):
  // the caller should stop its loop. Throws std::invalid_argument for a null `data`.
  bool Sync(const mjData* data, double sim_time_s);

  // Simulation seconds per wall second that Sync paces to; 0 = as fast as possible.
  // Throws std::invalid_argument for a negative or non-finite factor.
  void SetRealTimeFactor(double factor);
  double real_time_factor() const;

  // Arrows replace the previous list; the callback (may be empty) runs after the model's geoms
  // and the arrows were added and may append geoms (check scene->ngeom < scene->maxgeom).
  // Both persist until changed or cleared and show from the next rendered frame.
  void SetOverlayArrows(std::vector<OverlayArrow> arrows);
  void SetOverlayCallback(std::function<void(mjvScene*)> callback);
  void ClearOverlays();

  // User lines under the status lines (may hold '\n'; empty = none). The status block is
  // shown unless hidden with SetStatusVisible(false).
  void SetStatusText(std::string text);
  void SetStatusVisible(bool visible);

  // Shadows and reflections (on by default, as in MuJoCo's simulate) make a frame ~3x
  // slower with software GL (llvmpipe, 1280x720: ~170 ms with both, ~60 ms with neither).
  void SetShadows(bool enabled);
  void SetReflections(bool enabled);

  // Pausing as with the space key (Sync blocks while paused until unpaused in the window).
  void SetPaused(bool paused);
  bool paused() const;

  // Closes the window; Sync returns false from then on.
  void Close();
  bool closed() const;

  // Renders the last synced state again and returns the frame as it appears in the window:
  // RGB, 3 bytes per pixel, row 0 = top, size framebuffer width x height (written to the
  // arguments). Empty before the first Sync or after Close. The mjData given to the last Sync
  // must still exist. For tests and screenshots.
  std::vector<unsigned char> CaptureFrame(int* width, int* height);

  // "EGL", or "GLX" where EGL could not make the window (see above).
  const std::string& gl_context_api() const;
  const mjModel* model() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace marionette
