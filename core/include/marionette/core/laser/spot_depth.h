#pragma once
// From a detected spot pixel to a 3D point with the aligned depth image.
//
// The depth camera sees the surface under the spot, not the spot, but single depth pixels are
// noisy or missing (holes at edges, dark or shiny surfaces). SpotPointInCamera takes the valid
// depths (finite, > 0) in a (2r+1)² window around the pixel, their median, keeps those within
// `relative_tolerance` of it (rejects the background at an edge), and back-projects the pixel
// with their mean. Optical frame C: x right, y down, z forward (OpenCV/ROS convention).
// No allocation: the window is bounded (r <= kMaxRadius).

#include <optional>

#include <Eigen/Core>

#include "marionette/core/geometry/camera_intrinsics.h"

namespace marionette {

// A borrowed row-major depth image in metres (row 0 = top); 0 or non-finite = no depth.
struct DepthImageView {
  int width = 0, height = 0;
  const float* depth_m = nullptr;
  float At(int u, int v) const { return depth_m[static_cast<long>(v) * width + u]; }
};

struct SpotDepthParams {
  int window_radius = 3;             // pixels; clamped to [0, kMaxRadius]
  int min_valid = 3;                 // fewer valid depths in the window: no point
  double relative_tolerance = 0.03;  // of the median depth
  static constexpr int kMaxRadius = 7;
};

// The point seen at (u, v) (sub-pixel allowed) in frame C, or nullopt when the pixel is outside
// the image or too few depths are valid.
std::optional<Eigen::Vector3d> SpotPointInCamera(const CameraIntrinsics& intrinsics, const DepthImageView& depth,
                                                 double u, double v, const SpotDepthParams& params = {});

}  // namespace marionette
