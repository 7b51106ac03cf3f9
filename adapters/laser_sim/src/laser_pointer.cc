#include "marionette/laser_sim/laser_pointer.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

namespace marionette {
namespace {

// Distance along `dir` (unit) from `from` to the first geom, or -1.
double Ray(const mjModel* m, const mjData* d, const Eigen::Vector3d& from, const Eigen::Vector3d& dir, int exclude_body,
           int* geom) {
  mjtNum pnt[3] = {from.x(), from.y(), from.z()};
  mjtNum vec[3] = {dir.x(), dir.y(), dir.z()};
  int id = -1;
  const mjtNum dist = mj_ray(m, d, pnt, vec, nullptr, 1, exclude_body, &id);
  if (geom) *geom = id;
  return id >= 0 ? dist : -1.0;
}

}  // namespace

std::optional<LaserHit> CastLaser(const mjModel* m, const mjData* d, const Eigen::Isometry3d& X_WE,
                                  const LaserPointerParams& params, int exclude_body) {
  if (!m || !d || !X_WE.matrix().allFinite()) return std::nullopt;
  const Eigen::Vector3d origin = X_WE.translation();
  const Eigen::Vector3d dir = X_WE.linear().col(2).normalized();
  int geom = -1;
  const double dist = Ray(m, d, origin, dir, exclude_body, &geom);
  if (dist < 0 || dist > params.max_range_m) return std::nullopt;
  LaserHit hit;
  hit.point_W = origin + dist * dir;
  hit.distance_m = dist;
  hit.geom = geom;
  hit.spot_diameter_m = params.aperture_m + dist * params.divergence_rad;
  // Normal from two parallel rays 1 mm beside the beam (on the same geom: a planar patch).
  const Eigen::Vector3d a = X_WE.linear().col(0).normalized(), b = X_WE.linear().col(1).normalized();
  const double h = 1e-3;
  int ga = -1, gb = -1;
  const double da = Ray(m, d, origin + h * a, dir, exclude_body, &ga);
  const double db = Ray(m, d, origin + h * b, dir, exclude_body, &gb);
  Eigen::Vector3d n = -dir;
  if (da > 0 && db > 0 && ga == geom && gb == geom) {
    const Eigen::Vector3d pa = origin + h * a + da * dir, pb = origin + h * b + db * dir;
    const Eigen::Vector3d c = (pa - hit.point_W).cross(pb - hit.point_W);
    if (c.norm() > 1e-12) n = c.normalized();
  }
  if (n.dot(dir) > 0) n = -n;
  hit.normal_W = n;
  hit.incidence_cos = std::clamp(-n.dot(dir), 0.0, 1.0);
  return hit;
}

bool VisibleFrom(const mjModel* m, const mjData* d, const Eigen::Vector3d& camera_W, const Eigen::Vector3d& point_W,
                 double tolerance_m) {
  const Eigen::Vector3d to = point_W - camera_W;
  const double length = to.norm();
  if (!(length > 1e-9)) return false;
  int geom = -1;
  const double dist = Ray(m, d, camera_W, to / length, -1, &geom);
  return dist < 0 || dist >= length - tolerance_m;
}

Eigen::Isometry3d AimLaser(const Eigen::Vector3d& from, const Eigen::Vector3d& at) {
  const Eigen::Vector3d z = (at - from).normalized();
  const Eigen::Vector3d x = z.unitOrthogonal();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << x, z.cross(x), z;
  X.translation() = from;
  return X;
}

}  // namespace marionette
