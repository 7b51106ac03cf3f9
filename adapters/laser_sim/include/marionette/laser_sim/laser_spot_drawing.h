#pragma once
// Draws a laser spot into a rendered colour image as a camera sees a red (650 nm) pointer.
//
// Model (per image, the spot at LaserHit seen from the camera at distance z along the optical
// axis):
//   - size: the beam diameter at the surface, projected (f · d / z pixels), blurred by the
//     optics to at least `min_sigma_px`; a spot smaller than a pixel keeps its power, so its
//     peak falls as 1/z² (a small spot far away is dim), a resolved spot keeps its radiance;
//   - brightness: power × surface reflectance (luminance of the hit geom's material colour) ×
//     cos(incidence) × `exposure`; glossy materials (MuJoCo specular/reflectance) scatter less
//     back to a camera off the mirror direction, more on it;
//   - colour: a saturated red core that turns white where the sensor clips (cross-talk into
//     green and blue), inside a wider red halo (lens glare, scattering in the surface);
//   - it is drawn only when the spot is visible from the camera (no occluder on the line of
//     sight) and in front of it.
// Depth images are left alone (the depth sensor sees the surface, not the spot).

#include <cstdint>
#include <optional>
#include <random>

#include <Eigen/Core>

#include "marionette/core/laser/spot_appearance.h"
#include "marionette/laser_sim/laser_pointer.h"
#include "marionette/render/rgbd_frame.h"

namespace marionette {

struct DrawnSpot {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // (u, v) of the spot centre, sub-pixel
  double depth_m = 0.0;                            // along the optical axis
  double peak = 0.0;                               // core intensity, 1 = sensor full scale
  double sigma_px = 0.0;
  int contrast = 0;                                // largest channel increase, levels (spot_appearance.h)
};

// Draws the spot of `hit` into `frame->rgb` (frame->X_WC, intrinsics describe the camera) and
// returns where, or nullopt when it is behind the camera, outside the image or occluded.
std::optional<DrawnSpot> DrawLaserSpot(const mjModel* model, const mjData* data, const LaserHit& hit,
                                       const LaserPointerParams& pointer, const SpotAppearance& appearance,
                                       RgbdFrame* frame, std::mt19937_64* rng = nullptr);

// Reflectance (0..1) and glossiness (0..1) of a geom's surface, from its material or rgba.
struct SurfaceOptics {
  double reflectance = 0.5;
  double gloss = 0.0;
};
SurfaceOptics SurfaceOf(const mjModel* model, int geom);

}  // namespace marionette
