#pragma once
// One rendered colour + depth image with the camera that saw it.
//
// Images are row-major with row 0 at the TOP of the image (as seen by a person looking through
// the camera) and column 0 at the left; pixel (u, v) = (column, row) is at index v * width + u.
// X_WC is the pose of the optical frame C in the world W: x right, y down, z forward (the
// convention of CameraIntrinsics, OpenCV and ROS optical frames; MuJoCo's own camera frame is
// x right, y up, looking along -z, i.e. R_WC = R_W,mujoco_camera * diag(1, -1, -1)).

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "marionette/core/geometry/camera_intrinsics.h"

namespace marionette {

struct RgbdFrame {
  CameraIntrinsics intrinsics;
  std::vector<std::uint8_t> rgb;  // colour, 8 bits per channel, R G B interleaved
                                  // (width * height * 3)
  std::vector<float> depth_m;     // depth along the optical axis (z in C), metres; 0 where no
                                  // geometry was hit before the far clipping plane
                                  // (width * height; empty when depth was not requested)
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  // optical frame C in world W
  double stamp_s = 0.0;  // simulation time of the rendered mjData (mjData::time)

  int width() const { return intrinsics.width; }
  int height() const { return intrinsics.height; }
  bool has_depth() const { return !depth_m.empty(); }
  // Colour channel c (0 = R, 1 = G, 2 = B) of pixel (u, v) = (column, row from top).
  std::uint8_t Rgb(int u, int v, int c) const {
    return rgb[(static_cast<std::size_t>(v) * intrinsics.width + u) * 3 + c];
  }
  // Depth of pixel (u, v), metres; 0 = nothing hit. Precondition: has_depth().
  float Depth(int u, int v) const {
    return depth_m[static_cast<std::size_t>(v) * intrinsics.width + u];
  }
};

}  // namespace marionette
