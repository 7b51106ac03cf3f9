#include "marionette/laser_sim/depth_noise.h"

#include <cmath>
#include <numbers>
#include <vector>

namespace marionette {

double DepthNoiseSigma(const DepthNoiseParams& p, double z, int width_px) {
  const double f = 0.5 * width_px / std::tan(0.5 * p.depth_hfov_deg * std::numbers::pi / 180.0);
  return z * z * p.disparity_noise_px / (f * p.baseline_m);
}

void ApplyDepthNoise(const DepthNoiseParams& p, std::mt19937_64* rng, RgbdFrame* frame) {
  if (!frame || !frame->has_depth() || !rng) return;
  const int w = frame->width(), h = frame->height();
  const std::vector<float> clean = frame->depth_m;
  std::normal_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  const double fx = frame->intrinsics.fx;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const double z = clean[i];
      float& out = frame->depth_m[i];
      if (!(z > 0) || z < p.min_range_m || z > p.max_range_m) {
        out = 0.0f;
        continue;
      }
      // Neighbour jumps (edges) and slope (grazing surfaces), from the clean image.
      double max_jump = 0.0, slope = 0.0;
      if (u > 0 && u < w - 1 && v > 0 && v < h - 1) {
        const double zl = clean[i - 1], zr = clean[i + 1], zu = clean[i - w], zd = clean[i + w];
        for (double n : {zl, zr, zu, zd}) max_jump = std::max(max_jump, n > 0 ? std::abs(n - z) : z);
        // Depth change per metre of lateral footprint (footprint of a pixel = z / fx).
        const double footprint = z / fx;
        if (zl > 0 && zr > 0 && zu > 0 && zd > 0)
          slope = std::max(std::abs(zr - zl), std::abs(zd - zu)) / (2.0 * footprint);
      }
      if ((max_jump > p.edge_jump_ratio * z && coin(*rng) < p.edge_hole_probability) ||
          (slope > p.grazing_slope && coin(*rng) < 0.5) || coin(*rng) < p.dropout_probability) {
        out = 0.0f;
        continue;
      }
      const double noisy = z + DepthNoiseSigma(p, z, w) * unit(*rng);
      out = static_cast<float>(std::round(noisy / p.depth_unit_m) * p.depth_unit_m);
    }
  }
}

}  // namespace marionette
