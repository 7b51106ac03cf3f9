#include "marionette/core/geometry/camera_intrinsics.h"

namespace marionette {

Eigen::Vector2d ProjectToPixel(const CameraIntrinsics& intrinsics, const Eigen::Vector3d& p_C) {
  return {intrinsics.fx * p_C.x() / p_C.z() + intrinsics.cx,
          intrinsics.fy * p_C.y() / p_C.z() + intrinsics.cy};
}

Eigen::Vector3d BackProjectPixel(const CameraIntrinsics& intrinsics, double u, double v,
                                 double depth_m) {
  return {(u - intrinsics.cx) / intrinsics.fx * depth_m,
          (v - intrinsics.cy) / intrinsics.fy * depth_m, depth_m};
}

}  // namespace marionette
