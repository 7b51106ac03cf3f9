#include "marionette/core/laser/spot_depth.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace marionette {

std::optional<Eigen::Vector3d> SpotPointInCamera(const CameraIntrinsics& K, const DepthImageView& depth, double u,
                                                 double v, const SpotDepthParams& params) {
  if (!depth.depth_m || depth.width <= 0 || depth.height <= 0 || !std::isfinite(u) || !std::isfinite(v) ||
      !(K.fx > 0) || !(K.fy > 0))
    return std::nullopt;
  const int uc = static_cast<int>(std::lround(u)), vc = static_cast<int>(std::lround(v));
  if (uc < 0 || vc < 0 || uc >= depth.width || vc >= depth.height) return std::nullopt;
  const int r = std::clamp(params.window_radius, 0, SpotDepthParams::kMaxRadius);
  constexpr int kMax = (2 * SpotDepthParams::kMaxRadius + 1) * (2 * SpotDepthParams::kMaxRadius + 1);
  std::array<float, kMax> values;
  int n = 0;
  for (int y = std::max(0, vc - r); y <= std::min(depth.height - 1, vc + r); ++y)
    for (int x = std::max(0, uc - r); x <= std::min(depth.width - 1, uc + r); ++x) {
      const float d = depth.At(x, y);
      if (std::isfinite(d) && d > 0) values[n++] = d;
    }
  if (n < std::max(1, params.min_valid)) return std::nullopt;
  std::nth_element(values.begin(), values.begin() + n / 2, values.begin() + n);
  const double median = values[n / 2];
  double sum = 0;
  int kept = 0;
  for (int i = 0; i < n; ++i)
    if (std::abs(values[i] - median) <= params.relative_tolerance * median) {
      sum += values[i];
      ++kept;
    }
  const double z = kept > 0 ? sum / kept : median;
  return BackProjectPixel(K, u, v, z);
}

}  // namespace marionette
