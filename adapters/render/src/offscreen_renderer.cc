#include "marionette/render/offscreen_renderer.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "egl_context.h"
#include "marionette/render/mujoco_camera.h"

namespace marionette {
namespace {

std::string CameraNames(const mjModel* model) {
  if (model->ncam == 0) return "(the model has no cameras)";
  std::string names;
  for (int i = 0; i < model->ncam; ++i) {
    names += (i == 0 ? "'" : ", '");
    names += model->names + model->name_camadr[i];
    names += "'";
  }
  return names;
}

// The fields every overlay geom shares: decoration, no model object, transparency, the camera
// distance the sorter for transparent geoms needs (mjv_updateScene set it for the model's
// geoms), the label; then counts it in.
void FinishOverlayGeom(mjvGeom* geom, const Eigen::Vector3d& centre_W, const std::string& label, mjvScene* scene) {
  geom->category = mjCAT_DECOR;
  geom->objtype = mjOBJ_UNKNOWN;
  geom->objid = -1;
  geom->segid = -1;
  geom->transparent = geom->rgba[3] < 1.0f;
  mjtNum head[3], forward[3], up[3];
  mjv_cameraInModel(head, forward, up, scene);
  geom->camdist = static_cast<float>((centre_W - Eigen::Vector3d(head[0], head[1], head[2])).norm());
  std::strncpy(geom->label, label.c_str(), sizeof(geom->label) - 1);
  geom->label[sizeof(geom->label) - 1] = '\0';
  ++scene->ngeom;
}

}  // namespace

bool AppendArrowGeom(const OverlayArrow& arrow, mjvScene* scene) {
  if (scene->ngeom >= scene->maxgeom) return false;
  if ((arrow.to_W - arrow.from_W).norm() <= 1e-12) return false;
  mjvGeom* geom = scene->geoms + scene->ngeom;
  mjv_initGeom(geom, mjGEOM_ARROW, nullptr, nullptr, nullptr, arrow.rgba.data());
  mjv_makeConnector(geom, mjGEOM_ARROW, arrow.width_m, arrow.from_W.x(), arrow.from_W.y(),
                    arrow.from_W.z(), arrow.to_W.x(), arrow.to_W.y(), arrow.to_W.z());
  // mjv_makeConnector sets size[2] to the full length, but MuJoCo 2.2's renderer draws an
  // mjGEOM_ARROW only size[2] / 2 long (measured; see the overlay test), so double it.
  geom->size[2] = 2.0f * static_cast<float>((arrow.to_W - arrow.from_W).norm());
  FinishOverlayGeom(geom, 0.5 * (arrow.from_W + arrow.to_W), arrow.label, scene);
  return true;
}

bool AppendBoxGeom(const OverlayBox& box, mjvScene* scene) {
  if (scene->ngeom >= scene->maxgeom) return false;
  if (!box.centre_W.allFinite() || !box.half_size_m.allFinite() || (box.half_size_m.array() <= 0).any()) return false;
  mjtNum pos[3] = {box.centre_W.x(), box.centre_W.y(), box.centre_W.z()};
  mjtNum half[3] = {box.half_size_m.x(), box.half_size_m.y(), box.half_size_m.z()};
  mjvGeom* geom = scene->geoms + scene->ngeom;
  mjv_initGeom(geom, mjGEOM_BOX, half, pos, nullptr, box.rgba.data());
  FinishOverlayGeom(geom, box.centre_W, "", scene);
  return true;
}

bool AppendSegmentGeom(const OverlaySegment& s, mjvScene* scene) {
  if (scene->ngeom >= scene->maxgeom) return false;
  if (!s.from_W.allFinite() || !s.to_W.allFinite() || (s.to_W - s.from_W).norm() <= 1e-9 || !(s.width_m > 0)) return false;
  mjvGeom* geom = scene->geoms + scene->ngeom;
  mjv_initGeom(geom, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, s.rgba.data());
  mjv_makeConnector(geom, mjGEOM_CAPSULE, s.width_m, s.from_W.x(), s.from_W.y(), s.from_W.z(), s.to_W.x(), s.to_W.y(),
                    s.to_W.z());
  FinishOverlayGeom(geom, 0.5 * (s.from_W + s.to_W), "", scene);
  return true;
}

bool AppendEllipsoidGeom(const OverlayEllipsoid& e, mjvScene* scene) {
  if (scene->ngeom >= scene->maxgeom) return false;
  if (!e.centre_W.allFinite() || !e.axes_W.allFinite() || !e.semi_axes_m.allFinite() || (e.semi_axes_m.array() < 0).any())
    return false;
  const Eigen::Vector3d size = e.semi_axes_m.cwiseMax(Eigen::Vector3d::Constant(1e-3));
  mjtNum pos[3] = {e.centre_W.x(), e.centre_W.y(), e.centre_W.z()};
  mjtNum half[3] = {size.x(), size.y(), size.z()};
  // mjvGeom wants a right-handed frame, row-major.
  Eigen::Matrix3d R = e.axes_W;
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  mjtNum mat[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) mat[3 * r + c] = R(r, c);
  mjvGeom* geom = scene->geoms + scene->ngeom;
  mjv_initGeom(geom, mjGEOM_ELLIPSOID, half, pos, mat, e.rgba.data());
  FinishOverlayGeom(geom, e.centre_W, e.label, scene);
  return true;
}

struct OffscreenRenderer::Impl {
  const mjModel* model;
  OffscreenRendererOptions options;
  internal::EglContext egl;  // constructed before, destroyed after the MuJoCo context
  mjvScene scene;
  mjvOption option;
  mjrContext context;
  bool model_has_skybox = false;
  std::vector<OverlayArrow> arrows;
  std::function<void(mjvScene*)> overlay_callback;
  std::vector<unsigned char> rgb_bottom_up;  // mjr_readPixels output (buffer size x 3)
  std::vector<float> depth_bottom_up;        // mjr_readPixels output, [0, 1] (buffer size)

  Impl(const mjModel* m, const OffscreenRendererOptions& o) : model(m), options(o) {
    // The buffer size comes from the model; to override it without touching the caller's
    // model, give mjr_makeContext a shallow copy that differs only in vis.global.off*
    // (mjr_makeContext only reads the model and keeps no pointer to it).
    mjModel sized = *model;
    if (options.buffer_width > 0) sized.vis.global.offwidth = options.buffer_width;
    if (options.buffer_height > 0) sized.vis.global.offheight = options.buffer_height;
    if (options.multisamples >= 0) sized.vis.quality.offsamples = options.multisamples;

    mjv_defaultScene(&scene);
    mjv_makeScene(model, &scene, options.max_geoms);
    mjv_defaultOption(&option);
    mjr_defaultContext(&context);
    mjr_makeContext(&sized, &context, mjFONTSCALE_150);
    mjr_setBuffer(mjFB_OFFSCREEN, &context);
    if (context.currentBuffer != mjFB_OFFSCREEN || context.offWidth <= 0) {
      mjr_freeContext(&context);
      mjv_freeScene(&scene);
      throw std::runtime_error("OffscreenRenderer: MuJoCo could not create its " +
                               std::to_string(sized.vis.global.offwidth) + "x" +
                               std::to_string(sized.vis.global.offheight) +
                               " offscreen framebuffer with GL renderer '" + egl.gl_renderer() +
                               "'");
    }
    for (int i = 0; i < model->ntex; ++i) {
      if (model->tex_type[i] == mjTEXTURE_SKYBOX) model_has_skybox = true;
    }
    const std::size_t pixels = static_cast<std::size_t>(context.offWidth) * context.offHeight;
    rgb_bottom_up.resize(pixels * 3);
    depth_bottom_up.resize(pixels);
  }

  ~Impl() {
    try {
      egl.MakeCurrent();
    } catch (const std::runtime_error&) {
      // Freeing needs the context current; without it the GL objects go with the context.
    }
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
  }

  void CheckSize(int width, int height, const std::string& what) const {
    if (width <= 0 || height <= 0 || width > context.offWidth || height > context.offHeight) {
      throw std::invalid_argument(
          "OffscreenRenderer: " + what + ": image size " + std::to_string(width) + "x" +
          std::to_string(height) + " must be positive and at most the offscreen buffer " +
          std::to_string(context.offWidth) + "x" + std::to_string(context.offHeight) +
          "; enlarge it with <visual><global offwidth=\"..\" offheight=\"..\"/> in the MJCF or "
          "OffscreenRendererOptions::buffer_width/buffer_height");
    }
  }

  // Builds the scene seen by `camera`, renders it and converts the pixels into `out`.
  void Render(const mjData* data, mjvCamera* camera, int camera_id, int width, int height,
              bool with_depth, bool with_overlays, RgbdFrame* out) {
    egl.MakeCurrent();

    // Abstract scene from the model state, then the overlays on top.
    mjv_updateScene(model, const_cast<mjData*>(data), &option, nullptr, camera, mjCAT_ALL, &scene);
    if (with_overlays) {
      for (const OverlayArrow& arrow : arrows) AppendArrowGeom(arrow, &scene);
      if (overlay_callback) overlay_callback(&scene);
    }
    scene.flags[mjRND_SHADOW] = options.shadows;
    scene.flags[mjRND_REFLECTION] = options.reflections;

    // Render offscreen and read back (bottom-up rows, depth buffer values in [0, 1]). The
    // skybox is a large sphere that writes depth, so when it is drawn the depth comes from a
    // first pass without it.
    const mjrRect viewport = {0, 0, width, height};
    mjr_setBuffer(mjFB_OFFSCREEN, &context);
    const bool draws_skybox = options.skybox && model_has_skybox;
    if (with_depth && draws_skybox) {
      scene.flags[mjRND_SKYBOX] = 0;
      mjr_render(viewport, &scene, &context);
      mjr_readPixels(nullptr, depth_bottom_up.data(), viewport, &context);
    }
    scene.flags[mjRND_SKYBOX] = options.skybox;
    mjr_render(viewport, &scene, &context);
    mjr_readPixels(rgb_bottom_up.data(),
                   with_depth && !draws_skybox ? depth_bottom_up.data() : nullptr, viewport,
                   &context);

    // Colour: flip rows so that row 0 is the top of the image.
    const std::size_t row_bytes = static_cast<std::size_t>(width) * 3;
    out->rgb.resize(row_bytes * height);
    for (int v = 0; v < height; ++v) {
      std::memcpy(out->rgb.data() + row_bytes * v,
                  rgb_bottom_up.data() + row_bytes * (height - 1 - v), row_bytes);
    }

    // Depth: flip rows and undo the perspective depth mapping,
    //   d = near / (1 - z (1 - near / far)),  z = 1 (far plane or nothing drawn) -> 0.
    if (with_depth) {
      const double near = scene.camera[0].frustum_near;
      const double far = scene.camera[0].frustum_far;
      const double k = 1.0 - near / far;
      out->depth_m.resize(static_cast<std::size_t>(width) * height);
      for (int v = 0; v < height; ++v) {
        const float* src =
            depth_bottom_up.data() + static_cast<std::size_t>(width) * (height - 1 - v);
        float* dst = out->depth_m.data() + static_cast<std::size_t>(width) * v;
        for (int u = 0; u < width; ++u) {
          const double z = src[u];
          dst[u] = z >= 1.0 ? 0.0f : static_cast<float>(near / (1.0 - z * k));
        }
      }
    } else {
      out->depth_m.clear();
    }

    // Camera pose in optical axes: a model camera's from mjData (double precision); the free
    // camera's from the scene (mean of the two stereo eyes, as MuJoCo renders mono).
    if (camera_id != kFreeCameraId) {
      out->X_WC = OpticalPoseOf(model, data, camera_id);
    } else {
      mjtNum head[3], forward[3], up[3];
      mjv_cameraInModel(head, forward, up, &scene);
      const Eigen::Vector3d z_axis =
          Eigen::Vector3d(forward[0], forward[1], forward[2]).normalized();
      const Eigen::Vector3d x_axis =
          z_axis.cross(Eigen::Vector3d(up[0], up[1], up[2])).normalized();
      out->X_WC = Eigen::Isometry3d::Identity();
      out->X_WC.linear().col(0) = x_axis;
      out->X_WC.linear().col(1) = z_axis.cross(x_axis);
      out->X_WC.linear().col(2) = z_axis;
      out->X_WC.translation() = Eigen::Vector3d(head[0], head[1], head[2]);
    }
    out->intrinsics = IntrinsicsOf(model, camera_id, width, height);
    out->stamp_s = data->time;
  }
};

OffscreenRenderer::OffscreenRenderer(const mjModel* model,
                                     const OffscreenRendererOptions& options) {
  if (model == nullptr) throw std::invalid_argument("OffscreenRenderer: model is null");
  if (options.buffer_width < 0 || options.buffer_height < 0 || options.buffer_width > 16384 ||
      options.buffer_height > 16384) {
    throw std::invalid_argument(
        "OffscreenRenderer: buffer size " + std::to_string(options.buffer_width) + "x" +
        std::to_string(options.buffer_height) + " out of range; expected 0 (model's) .. 16384");
  }
  if (options.max_geoms < model->ngeom) {
    throw std::invalid_argument("OffscreenRenderer: max_geoms " +
                                std::to_string(options.max_geoms) + " is less than the model's " +
                                std::to_string(model->ngeom) + " geoms");
  }
  impl_ = std::make_unique<Impl>(model, options);
}

OffscreenRenderer::~OffscreenRenderer() = default;
OffscreenRenderer::OffscreenRenderer(OffscreenRenderer&&) noexcept = default;
OffscreenRenderer& OffscreenRenderer::operator=(OffscreenRenderer&&) noexcept = default;

int OffscreenRenderer::CameraId(std::string_view camera_name) const {
  const std::string name(camera_name);
  const int id = mj_name2id(impl_->model, mjOBJ_CAMERA, name.c_str());
  if (id < 0) {
    throw std::invalid_argument("OffscreenRenderer: no camera named '" + name +
                                "' in the model; its cameras are " + CameraNames(impl_->model));
  }
  return id;
}

void OffscreenRenderer::RenderCamera(const mjData* data, std::string_view camera_name, int width,
                                     int height, bool with_depth, RgbdFrame* out) {
  RenderCamera(data, CameraId(camera_name), width, height, with_depth, out);
}

void OffscreenRenderer::RenderCamera(const mjData* data, int camera_id, int width, int height,
                                     bool with_depth, RgbdFrame* out) {
  if (camera_id < 0 || camera_id >= impl_->model->ncam) {
    throw std::invalid_argument("OffscreenRenderer: camera id " + std::to_string(camera_id) +
                                " out of range; the model's cameras are " +
                                CameraNames(impl_->model));
  }
  const char* name = impl_->model->names + impl_->model->name_camadr[camera_id];
  impl_->CheckSize(width, height, std::string("camera '") + name + "'");
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FIXED;
  camera.fixedcamid = camera_id;
  impl_->Render(data, &camera, camera_id, width, height, with_depth,
                impl_->options.overlays_in_camera_images, out);
}

void OffscreenRenderer::RenderFreeView(const mjData* data, const FreeViewpoint& view, int width,
                                       int height, bool with_depth, RgbdFrame* out) {
  impl_->CheckSize(width, height, "free view");
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) camera.lookat[i] = view.lookat_W[i];
  camera.distance = view.distance_m;
  camera.azimuth = view.azimuth_deg;
  camera.elevation = view.elevation_deg;
  impl_->Render(data, &camera, kFreeCameraId, width, height, with_depth, true, out);
}

void OffscreenRenderer::SetOverlayArrows(std::vector<OverlayArrow> arrows) {
  impl_->arrows = std::move(arrows);
}

void OffscreenRenderer::SetOverlayCallback(std::function<void(mjvScene*)> callback) {
  impl_->overlay_callback = std::move(callback);
}

void OffscreenRenderer::ClearOverlays() {
  impl_->arrows.clear();
  impl_->overlay_callback = nullptr;
}

void OffscreenRenderer::SetShadows(bool enabled) { impl_->options.shadows = enabled; }
void OffscreenRenderer::SetReflections(bool enabled) { impl_->options.reflections = enabled; }
int OffscreenRenderer::buffer_width() const { return impl_->context.offWidth; }
int OffscreenRenderer::buffer_height() const { return impl_->context.offHeight; }
const mjModel* OffscreenRenderer::model() const { return impl_->model; }

}  // namespace marionette
