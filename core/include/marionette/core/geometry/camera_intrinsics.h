#pragma once
// Pinhole camera intrinsics of an image, in pixels, and the projection they define.
//
// Pixel convention (as OpenCV): u runs right along a row, v runs down the image (row 0 = top),
// and integer (u, v) is the centre of pixel (column u, row v). A point p_C in the optical frame C
// (x right, y down, z forward, metres) with p_C.z() > 0 lands at
//   u = fx * x / z + cx,   v = fy * y / z + cy.
// Square pixels (fx == fy) for every image the renderer adapter makes. Shared by rendering,
// the laser-spot depth lookup (laser/spot_depth.h) and the simulator's spot drawing.

#include <Eigen/Core>

namespace marionette {

struct CameraIntrinsics {
  int width = 0;    // pixels
  int height = 0;   // pixels
  double fx = 0.0;  // focal length, pixels
  double fy = 0.0;  // focal length, pixels
  double cx = 0.0;  // principal point, pixels
  double cy = 0.0;  // principal point, pixels
};

// Pixel (u, v) of p_C (optical frame, metres). Precondition: p_C.z() > 0; the result is not
// clipped to the image.
Eigen::Vector2d ProjectToPixel(const CameraIntrinsics& intrinsics, const Eigen::Vector3d& p_C);

// The point in the optical frame that is seen at pixel (u, v) with depth `depth_m` along the
// optical axis (z), i.e. the inverse of ProjectToPixel for that depth.
Eigen::Vector3d BackProjectPixel(const CameraIntrinsics& intrinsics, double u, double v,
                                 double depth_m);

}  // namespace marionette
