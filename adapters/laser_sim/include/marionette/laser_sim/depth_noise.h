#pragma once
// A RealSense-D435-like depth noise model for rendered depth images (stereo depth):
//   - axial noise grows with the square of the distance: σ_z = z² σ_d / (f_d b), with the
//     subpixel disparity noise σ_d (0.08 px), the depth imager focal length f_d in pixels at
//     the image's resolution and the stereo baseline b (50 mm): 1280x720 and 1 m -> ~1.7 mm;
//   - quantisation to the depth unit (1 mm);
//   - holes: no depth closer than min_range or beyond max_range, at depth discontinuities
//     (stereo occlusion shadows and edge "flying pixels" removed by the camera's filters), on
//     surfaces seen at grazing angles, and a small rate of random dropouts.
// Operates in place on RgbdFrame::depth_m (0 = no depth).

#include <random>

#include "marionette/render/rgbd_frame.h"

namespace marionette {

struct DepthNoiseParams {
  double baseline_m = 0.050;
  double disparity_noise_px = 0.08;
  double depth_hfov_deg = 87.0;   // the depth imagers' horizontal field of view
  double depth_unit_m = 0.001;
  double min_range_m = 0.28;
  double max_range_m = 10.0;
  double edge_jump_ratio = 0.04;  // neighbour depth differs by more than this fraction: edge
  double edge_hole_probability = 0.6;
  double grazing_slope = 4.0;     // |dz/dx| per pixel footprint above this: grazing, a hole
  double dropout_probability = 0.002;
};

void ApplyDepthNoise(const DepthNoiseParams& params, std::mt19937_64* rng, RgbdFrame* frame);

// The model's axial standard deviation at depth z for an image `width_px` wide.
double DepthNoiseSigma(const DepthNoiseParams& params, double z_m, int width_px);

}  // namespace marionette
