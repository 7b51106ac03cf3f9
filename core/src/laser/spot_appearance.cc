#include "marionette/core/laser/spot_appearance.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace marionette {

SpotAppearance RandomSpotAppearance(std::mt19937_64& rng) {
  auto U = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  SpotAppearance a;
  a.halo_scale = U(1.8, 3.2);
  a.halo_fraction = U(0.1, 0.35);
  a.halo_green = U(0.0, 0.2);
  a.whitening = U(0.3, 1.0);
  return a;
}

int CompositeSpot(std::uint8_t* rgb, int width, int height, const Eigen::Vector2d& uv, double sigma, double peak,
                  const SpotAppearance& a) {
  if (!rgb || width <= 0 || height <= 0 || !(sigma > 0) || !(peak > 0) || !uv.allFinite()) return 0;
  const double halo_sigma = std::max(1.0, a.halo_scale) * sigma;
  const int reach = static_cast<int>(std::ceil(3.0 * halo_sigma)) + 1;
  const int u0 = std::max(0, static_cast<int>(std::floor(uv.x())) - reach);
  const int u1 = std::min(width - 1, static_cast<int>(std::ceil(uv.x())) + reach);
  const int v0 = std::max(0, static_cast<int>(std::floor(uv.y())) - reach);
  const int v1 = std::min(height - 1, static_cast<int>(std::ceil(uv.y())) + reach);
  int contrast = 0;
  auto add = [&contrast](std::uint8_t* c, double light) {
    const int before = *c;
    *c = static_cast<std::uint8_t>(std::clamp(before + 255.0 * light, 0.0, 255.0));
    contrast = std::max(contrast, *c - before);
  };
  for (int v = v0; v <= v1; ++v) {
    for (int u = u0; u <= u1; ++u) {
      const double r2 = (u - uv.x()) * (u - uv.x()) + (v - uv.y()) * (v - uv.y());
      const double core = peak * std::exp(-0.5 * r2 / (sigma * sigma));
      const double halo = a.halo_fraction * std::min(peak, 3.0) * std::exp(-0.5 * r2 / (halo_sigma * halo_sigma));
      const double spill = a.whitening * std::max(0.0, core - 1.0) + 0.12 * core;
      std::uint8_t* px = rgb + (static_cast<std::size_t>(v) * width + u) * 3;
      add(px + 0, core + halo);
      add(px + 1, spill + a.halo_green * halo);
      add(px + 2, spill * 0.9 + 0.03 * halo);
    }
  }
  return contrast;
}

int LocalSpotContrast(const std::uint8_t* rgb, int width, int height, const Eigen::Vector2d& uv, double sigma_px) {
  const double u = uv.x(), v = uv.y();
  const double r_in = std::max(2.0, 2.0 * sigma_px), r_out = r_in + 6.0;
  int best = 0;
  std::vector<int> ring;
  for (int c = 0; c < 3; ++c) {
    int peak = 0;
    ring.clear();
    for (int y = static_cast<int>(v - r_out); y <= static_cast<int>(v + r_out) + 1; ++y)
      for (int x = static_cast<int>(u - r_out); x <= static_cast<int>(u + r_out) + 1; ++x) {
        if (x < 0 || y < 0 || x >= width || y >= height) continue;
        const double r = std::hypot(x - u, y - v);
        const int value = rgb[(static_cast<std::size_t>(y) * width + x) * 3 + c];
        if (r <= r_in) peak = std::max(peak, value);
        else if (r > r_in + 2.0 && r <= r_out) ring.push_back(value);
      }
    if (ring.empty()) continue;
    std::nth_element(ring.begin(), ring.begin() + static_cast<long>(ring.size() / 2), ring.end());
    best = std::max(best, peak - ring[ring.size() / 2]);
  }
  return best;
}

int SpotLightAdded(const std::uint8_t* with_spot, const std::uint8_t* without_spot, int width, int height,
                   const Eigen::Vector2d& uv, double radius_px) {
  if (!with_spot || !without_spot || width <= 0 || height <= 0 || !uv.allFinite() || !(radius_px >= 0)) return 0;
  const int u0 = std::max(0, static_cast<int>(std::floor(uv.x() - radius_px)));
  const int u1 = std::min(width - 1, static_cast<int>(std::ceil(uv.x() + radius_px)));
  const int v0 = std::max(0, static_cast<int>(std::floor(uv.y() - radius_px)));
  const int v1 = std::min(height - 1, static_cast<int>(std::ceil(uv.y() + radius_px)));
  int best = 0;
  for (int v = v0; v <= v1; ++v)
    for (int u = u0; u <= u1; ++u) {
      if ((u - uv.x()) * (u - uv.x()) + (v - uv.y()) * (v - uv.y()) > radius_px * radius_px) continue;
      const std::size_t i = (static_cast<std::size_t>(v) * width + u) * 3;
      for (int c = 0; c < 3; ++c) best = std::max(best, with_spot[i + c] - without_spot[i + c]);
    }
  return best;
}

}  // namespace marionette
