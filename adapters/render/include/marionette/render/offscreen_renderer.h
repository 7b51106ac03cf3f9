#pragma once
// Headless RGB-D rendering of a MuJoCo scene: named model cameras (sensor images) and a free
// viewpoint (videos), with optional overlay geoms such as arrows for virtual forces.
//
// The renderer owns an EGL context without a window (EGL_PLATFORM_SURFACELESS_MESA, which works
// with Mesa llvmpipe on machines without a GPU or display; falls back to EGL devices and the
// default display) and MuJoCo's offscreen framebuffer. It reads, never owns, the mjModel, which
// must outlive it. Every render makes its GL context current on the calling thread, so several
// renderers may be used from one thread; a single renderer must not be used from two threads at
// once, and `data` must not be stepped by another thread while it is rendered (MuJoCo uses the
// mjData stack as scratch while it builds the scene, which is why the const mjData* is cast).
//
// Images: see RgbdFrame (row 0 = top, depth in metres along the optical axis, 0 = no hit).
// The largest image is the offscreen buffer: the model's <visual><global offwidth offheight/>
// (MuJoCo's default 640 x 480) unless OffscreenRendererOptions asks for more.
//
// Throws std::runtime_error from the constructor when no EGL/OpenGL context can be made (the
// message names the EGL call and error code); render calls throw std::invalid_argument for an
// unknown camera or a size that does not fit the buffer. Rendering allocates only when the
// frame's buffers have to grow (reuse one RgbdFrame to avoid that).

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "marionette/core/geometry/camera_intrinsics.h"
#include "marionette/render/rgbd_frame.h"

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;
typedef struct mjData_ mjData;
struct mjvScene_;
typedef struct mjvScene_ mjvScene;

namespace marionette {

struct OffscreenRendererOptions {
  // Offscreen buffer size, pixels; 0 = the model's vis.global.offwidth / offheight. A non-zero
  // value replaces the model's (e.g. 1280 x 720 for a model with MuJoCo's default 640 x 480),
  // without changing the model.
  int buffer_width = 0;
  int buffer_height = 0;
  // Multisample anti-aliasing of the offscreen buffer; -1 = the model's vis.quality.offsamples
  // (MuJoCo's default 4). With multisampling, colour edges are smooth but each depth pixel is
  // MSAA sample 0, about (-0.125, +0.375) px from the pixel centre (u, v), which biases depth on
  // slanted surfaces by that much; 0 gives exact per-pixel depth and aliased edges.
  int multisamples = -1;
  // Shadows and reflections roughly triple the time per frame with llvmpipe; keep them off
  // for sensor images and turn them on for pretty videos.
  bool shadows = false;
  bool reflections = false;
  // Draw the model's skybox texture, if it has one, behind the scene in colour images (depth
  // stays 0 there; a model with a skybox then costs a second pass per RGB-D frame).
  bool skybox = true;
  // Capacity of the abstract scene: model geoms plus decorations plus overlays.
  int max_geoms = 10000;
  // Overlays (arrows, callback) are drawn in free views; camera images are sensor data and
  // get them only when this is set.
  bool overlays_in_camera_images = false;
};

// An arrow drawn from `from_W` to `to_W` (world frame, metres) with shaft radius `width_m`.
struct OverlayArrow {
  Eigen::Vector3d from_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d to_W = Eigen::Vector3d::Zero();
  std::array<float, 4> rgba = {1.0f, 0.2f, 0.1f, 1.0f};
  double width_m = 0.01;
  std::string label;  // drawn next to the arrow when not empty (at most 99 characters)
};

// An ellipsoid (e.g. a manipulability ellipsoid) centred at `centre_W`, principal axes the
// columns of `axes_W` (a rotation), semi-axis lengths `semi_axes_m`.
struct OverlayEllipsoid {
  Eigen::Vector3d centre_W = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes_W = Eigen::Matrix3d::Identity();
  Eigen::Vector3d semi_axes_m = Eigen::Vector3d::Constant(0.1);
  std::array<float, 4> rgba = {1.0f, 0.85f, 0.0f, 0.35f};
  std::string label;
};

// An axis-aligned box (e.g. an occupied octomap cell) and a line segment (e.g. a planned path's
// piece), drawn as a capsule of radius `width_m`.
struct OverlayBox {
  Eigen::Vector3d centre_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_size_m = Eigen::Vector3d::Constant(0.01);
  std::array<float, 4> rgba = {0.3f, 0.5f, 0.9f, 0.3f};
};
struct OverlaySegment {
  Eigen::Vector3d from_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d to_W = Eigen::Vector3d::Zero();
  double width_m = 0.004;
  std::array<float, 4> rgba = {0.1f, 0.4f, 1.0f, 0.9f};
};

// A free (orbiting) viewpoint, as MuJoCo's interactive camera: it looks at `lookat_W` from
// `distance_m` away; azimuth about world z, elevation above the horizontal (negative = from
// above), degrees.
struct FreeViewpoint {
  Eigen::Vector3d lookat_W = Eigen::Vector3d::Zero();
  double distance_m = 2.0;
  double azimuth_deg = 90.0;
  double elevation_deg = -30.0;
};

// Appends `arrow` as an mjGEOM_ARROW decor geom to `scene`. Returns false (and leaves the scene
// unchanged) when the scene is full or the arrow has zero length. For use in overlay callbacks.
bool AppendArrowGeom(const OverlayArrow& arrow, mjvScene* scene);
// Appends `ellipsoid` as an mjGEOM_ELLIPSOID decor geom; false when the scene is full or a
// semi-axis is not positive (a degenerate ellipsoid is drawn with a 1 mm floor instead of 0).
bool AppendEllipsoidGeom(const OverlayEllipsoid& ellipsoid, mjvScene* scene);
// Appends a box / a segment (a capsule); false when the scene is full or the shape is degenerate.
bool AppendBoxGeom(const OverlayBox& box, mjvScene* scene);
bool AppendSegmentGeom(const OverlaySegment& segment, mjvScene* scene);

class OffscreenRenderer {
 public:
  // Throws std::runtime_error when EGL/OpenGL is unavailable, std::invalid_argument for a
  // null model or negative/oversized options.
  explicit OffscreenRenderer(const mjModel* model, const OffscreenRendererOptions& options = {});
  ~OffscreenRenderer();
  OffscreenRenderer(OffscreenRenderer&&) noexcept;
  OffscreenRenderer& operator=(OffscreenRenderer&&) noexcept;
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Id of the model camera called `camera_name`; throws std::invalid_argument naming it and
  // listing the model's cameras when there is none.
  int CameraId(std::string_view camera_name) const;

  // Renders model camera `camera_name` (or `camera_id`) into `out`: a width x height colour
  // image, and the depth image when `with_depth`. Precondition: mj_forward has run on `data`.
  // Throws std::invalid_argument for an unknown camera or a size that is not positive or larger
  // than buffer_width() x buffer_height().
  void RenderCamera(const mjData* data, std::string_view camera_name, int width, int height,
                    bool with_depth, RgbdFrame* out);
  void RenderCamera(const mjData* data, int camera_id, int width, int height, bool with_depth,
                    RgbdFrame* out);

  // Renders the free viewpoint `view` (intrinsics from vis.global.fovy), with overlays.
  void RenderFreeView(const mjData* data, const FreeViewpoint& view, int width, int height,
                      bool with_depth, RgbdFrame* out);

  // Overlays: arrows replace the previous list; the callback (may be empty) runs after the
  // model's geoms and the arrows were added, and may append more geoms to the scene (check
  // scene->ngeom < scene->maxgeom). Both persist until changed or cleared.
  void SetOverlayArrows(std::vector<OverlayArrow> arrows);
  void SetOverlayCallback(std::function<void(mjvScene*)> callback);
  void ClearOverlays();

  void SetShadows(bool enabled);
  void SetReflections(bool enabled);

  int buffer_width() const;
  int buffer_height() const;
  const mjModel* model() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace marionette
