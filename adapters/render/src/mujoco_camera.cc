#include "marionette/render/mujoco_camera.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace marionette {

CameraIntrinsics IntrinsicsOf(const mjModel* model, int camera_id, int width, int height) {
  if (model == nullptr) throw std::invalid_argument("IntrinsicsOf: model is null");
  if (camera_id < kFreeCameraId || camera_id >= model->ncam) {
    throw std::invalid_argument("IntrinsicsOf: camera_id " + std::to_string(camera_id) +
                                " out of range; expected -1 (free camera) .. " +
                                std::to_string(model->ncam - 1));
  }
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("IntrinsicsOf: image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " must be positive");
  }
  const double fovy_deg =
      camera_id == kFreeCameraId ? model->vis.global.fovy : model->cam_fovy[camera_id];
  const double f = 0.5 * height / std::tan(0.5 * fovy_deg * std::numbers::pi / 180.0);
  CameraIntrinsics intrinsics;
  intrinsics.width = width;
  intrinsics.height = height;
  intrinsics.fx = f;
  intrinsics.fy = f;
  intrinsics.cx = 0.5 * (width - 1);
  intrinsics.cy = 0.5 * (height - 1);
  return intrinsics;
}

Eigen::Isometry3d OpticalPoseOf(const mjModel* model, const mjData* data, int camera_id) {
  if (model == nullptr || data == nullptr) {
    throw std::invalid_argument("OpticalPoseOf: model or data is null");
  }
  if (camera_id < 0 || camera_id >= model->ncam) {
    throw std::invalid_argument("OpticalPoseOf: camera_id " + std::to_string(camera_id) +
                                " out of range; expected 0 .. " + std::to_string(model->ncam - 1));
  }
  // MuJoCo camera frame: x right, y up, looking along -z. Optical: flip y and z.
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_WM(data->cam_xmat +
                                                                            9 * camera_id);
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = R_WM * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  X_WC.translation() = Eigen::Map<const Eigen::Vector3d>(data->cam_xpos + 3 * camera_id);
  return X_WC;
}

}  // namespace marionette
