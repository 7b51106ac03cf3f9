#pragma once
// MuJoCo camera conventions turned into ours: pinhole intrinsics and the optical-frame pose of a
// model camera.
//
// MuJoCo cameras are specified by a vertical field of view (mjModel::cam_fovy, degrees; the free
// camera uses mjModel::vis.global.fovy) and render square pixels, so the horizontal field of view
// follows from the image aspect ratio. camera_id -1 means the free camera throughout.

#include <Eigen/Geometry>

#include "marionette/core/geometry/camera_intrinsics.h"

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;
typedef struct mjData_ mjData;

namespace marionette {

// Sentinel camera id for MuJoCo's free (interactive) camera.
inline constexpr int kFreeCameraId = -1;

// Intrinsics of a width x height image from camera `camera_id` (or kFreeCameraId):
//   fy = fx = (height / 2) / tan(fovy / 2),  cx = (width - 1) / 2,  cy = (height - 1) / 2.
// Throws std::invalid_argument when camera_id is not in [-1, ncam) or the size is not positive.
CameraIntrinsics IntrinsicsOf(const mjModel* model, int camera_id, int width, int height);

// X_WC, the optical frame (x right, y down, z forward) of model camera `camera_id` in the world,
// from mjData::cam_xpos / cam_xmat. Precondition: mj_forward (or mj_kinematics + mj_camlight)
// has run on `data`. Throws std::invalid_argument when camera_id is not in [0, ncam).
Eigen::Isometry3d OpticalPoseOf(const mjModel* model, const mjData* data, int camera_id);

}  // namespace marionette
