#pragma once
// A simulated laser pointer in a MuJoCo world: the beam is cast from the emitter pose into the
// scene (mj_ray) and the spot is drawn into rendered colour images the way a camera sees a
// 650 nm pointer (laser_spot_drawing.h). Depth images see the surface, not the spot.
//
// Emitter frame E: the beam leaves the origin along +z_E. The emitter may be held in a hand,
// worn on a head, scripted or streamed; tremor is the caller's pose jitter.

#include <optional>

#include <Eigen/Geometry>

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;
typedef struct mjData_ mjData;

namespace marionette {

struct LaserPointerParams {
  double power_mw = 1.0;           // class 2 pointer: < 1 mW
  double aperture_m = 0.003;       // beam diameter at the exit
  double divergence_rad = 1.0e-3;  // full angle
  double max_range_m = 20.0;
};

struct LaserHit {
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_W = Eigen::Vector3d::UnitZ();  // surface normal, towards the emitter
  double distance_m = 0.0;                              // emitter to spot
  int geom = -1;                                        // MuJoCo geom hit
  double spot_diameter_m = 0.0;                         // beam diameter at the surface
  double incidence_cos = 1.0;                           // cos(angle between beam and normal)
};

// Casts the beam; nullopt when it hits nothing within max_range_m. `exclude_body` (e.g. the hand
// holding the pointer) is ignored by the ray (-1: none). The normal is estimated from two
// neighbouring rays (MuJoCo 2.2's mj_ray returns no normal).
std::optional<LaserHit> CastLaser(const mjModel* model, const mjData* data, const Eigen::Isometry3d& X_WE,
                                  const LaserPointerParams& params = {}, int exclude_body = -1);

// The pose of a pointer held at `from` and aimed at `at` (beam along +z; x, y any
// perpendicular pair). Precondition: from != at.
Eigen::Isometry3d AimLaser(const Eigen::Vector3d& from, const Eigen::Vector3d& at);

// Whether point_W is visible from camera position `camera_W` (nothing closer on the line of
// sight than `tolerance_m` before it).
bool VisibleFrom(const mjModel* model, const mjData* data, const Eigen::Vector3d& camera_W,
                 const Eigen::Vector3d& point_W, double tolerance_m = 0.005);

}  // namespace marionette
