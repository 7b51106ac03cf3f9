#include "marionette/laser_sim/laser_spot_drawing.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "marionette/core/geometry/camera_intrinsics.h"

namespace marionette {
namespace {

constexpr double kReferencePowerMw = 1.0;

}  // namespace

SurfaceOptics SurfaceOf(const mjModel* m, int geom) {
  SurfaceOptics s;
  if (!m || geom < 0 || geom >= m->ngeom) return s;
  const float* rgba = m->geom_rgba + 4 * geom;
  const int mat = m->geom_matid[geom];
  if (mat >= 0) {
    rgba = m->mat_rgba + 4 * mat;
    s.gloss = std::clamp(0.5 * m->mat_specular[mat] + m->mat_reflectance[mat], 0.0, 1.0);
  }
  // A red laser is reflected by what reflects red: weight the red channel most.
  s.reflectance = std::clamp(0.7 * rgba[0] + 0.2 * rgba[1] + 0.1 * rgba[2], 0.02, 1.0);
  return s;
}

std::optional<DrawnSpot> DrawLaserSpot(const mjModel* m, const mjData* d, const LaserHit& hit,
                                       const LaserPointerParams& pointer, const SpotAppearance& a, RgbdFrame* frame,
                                       std::mt19937_64* rng) {
  if (!frame || frame->rgb.empty()) return std::nullopt;
  const CameraIntrinsics& K = frame->intrinsics;
  const Eigen::Vector3d p_C = frame->X_WC.inverse() * hit.point_W;
  if (p_C.z() <= 0.05) return std::nullopt;
  const Eigen::Vector2d uv = ProjectToPixel(K, p_C);
  if (uv.x() < -0.5 || uv.y() < -0.5 || uv.x() > K.width - 0.5 || uv.y() > K.height - 0.5) return std::nullopt;
  if (!VisibleFrom(m, d, frame->X_WC.translation(), hit.point_W)) return std::nullopt;

  // Size: projected beam diameter, at least the optical blur (scaled with image resolution).
  const double scale = K.fx / 1100.0;  // ~1 at 1280x720 with a D435-like 42.5° vertical FOV
  const double radius_px = 0.5 * K.fx * hit.spot_diameter_m / p_C.z();
  const double sigma = std::max(a.min_sigma_px * scale, radius_px / 1.2);
  // Brightness. The spot's radiance is power x reflectance x incidence / spot area: it falls
  // as the beam widens with distance (1 mm/m divergence), not with the camera's distance. An
  // image of the spot smaller than the optical blur spreads its light over the blur, so the
  // peak drops by (image radius / blur)². Normalised so that a 1 mW spot at 1 m on white paper
  // saturates the core about three times over (indoor exposure).
  const SurfaceOptics surface = SurfaceOf(m, hit.geom);
  const Eigen::Vector3d to_camera = (frame->X_WC.translation() - hit.point_W).normalized();
  // Glossy surfaces scatter less diffuse light back; a matte one looks alike from all sides.
  const double view_cos = std::max(0.0, to_camera.dot(hit.normal_W));
  const double diffuse = (1.0 - 0.7 * surface.gloss) * (0.3 + 0.7 * view_cos);
  double flicker = 1.0;
  if (rng && a.brightness_jitter > 0) flicker = std::max(0.2, std::normal_distribution<double>(1.0, a.brightness_jitter)(*rng));
  const double reference_diameter = pointer.aperture_m + pointer.divergence_rad * 1.0;
  const double radiance = (pointer.power_mw / kReferencePowerMw) *
                          std::pow(reference_diameter / std::max(hit.spot_diameter_m, 1e-6), 2.0);
  const double blur = a.min_sigma_px * scale;
  const double resolved = std::min(1.0, std::pow(radius_px / 1.2 / blur, 2.0));
  const double peak = 3.0 * radiance * surface.reflectance * hit.incidence_cos * diffuse * a.exposure * flicker * resolved;
  DrawnSpot out;
  out.contrast = CompositeSpot(frame->rgb.data(), K.width, K.height, uv, sigma, peak, a);
  out.pixel = uv;
  out.depth_m = p_C.z();
  out.peak = peak;
  out.sigma_px = sigma;
  return out;
}

}  // namespace marionette
