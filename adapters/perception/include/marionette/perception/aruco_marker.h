#pragma once
// ArUco fiducial markers (OpenCV's aruco module inside): the marker image for a texture, and the
// pose of a marker of known size in a colour image from a calibrated pinhole camera.
//
// Marker frame M (OpenCV's): origin at the marker centre, x to the right and y up as the marker
// image is printed, z out of the printed face. Camera optical frame C: x right, y down, z forward
// (core/geometry/camera_intrinsics.h). The pose comes from the four corners with the planar
// square solver (IPPE), refined; images are used as rendered (no distortion).

#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "marionette/core/geometry/camera_intrinsics.h"
#include "marionette/core/laser/spot_detector.h"

namespace marionette {

struct ArucoMarkerParams {
  std::string dictionary = "DICT_4X4_50";  // one of OpenCV's predefined dictionaries
  int id = 7;
  double size_m = 0.10;                    // side of the black square, metres
};

// Throws std::invalid_argument "marker.dictionary: 'X' is not ... (expected DICT_4X4_50, ...)",
// "marker.id: ..." or "marker.size_m: ...".
void ValidateArucoMarkerParams(const ArucoMarkerParams& params);

struct MarkerObservation {
  int id = -1;
  Eigen::Isometry3d X_CM = Eigen::Isometry3d::Identity();
  std::array<Eigen::Vector2d, 4> corners_px;  // as detected: top-left, top-right, bottom-right, bottom-left
  double reprojection_error_px = 0.0;         // RMS over the corners
};

class ArucoMarkerDetector {
 public:
  explicit ArucoMarkerDetector(ArucoMarkerParams params);  // validates
  // The marker with the configured id, if seen. Does not throw on image content.
  std::optional<MarkerObservation> Detect(const RgbImageView& image, const CameraIntrinsics& intrinsics) const;
  const ArucoMarkerParams& params() const { return params_; }

 private:
  ArucoMarkerParams params_;
  int dictionary_ = 0;
};

// Writes the marker as a PNG: `marker_px` square (black border included) inside a white quiet
// zone of `margin_px` on every side; `transposed` writes it mirrored about its diagonal (MuJoCo
// maps a 2D texture onto a box's -z face transposed: such a texture shows the true marker there).
// Throws std::invalid_argument for bad sizes, std::runtime_error when the file cannot be written.
void WriteArucoMarkerPng(const ArucoMarkerParams& params, int marker_px, int margin_px,
                         const std::filesystem::path& path, bool transposed = false);

}  // namespace marionette
