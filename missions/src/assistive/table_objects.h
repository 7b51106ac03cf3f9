#pragma once
// Free objects on the assistive table: placing them from a seed, reading where they are
// (simulator: what the user sees and what the checks judge).
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "marionette/mujoco/simulation.h"

namespace marionette {

constexpr double kAssistiveTableTop = 0.75;

inline void PlaceFreeBody(Simulation& sim, const std::string& joint, const Eigen::Vector3d& p, double yaw) {
  const mjModel* m = sim.model();
  double* q = sim.data()->qpos + m->jnt_qposadr[sim.JointId(joint)];
  q[0] = p.x(), q[1] = p.y(), q[2] = p.z();
  q[3] = std::cos(0.5 * yaw), q[4] = 0.0, q[5] = 0.0, q[6] = std::sin(0.5 * yaw);
}
inline Eigen::Vector3d BodyPosition(const Simulation& sim, int body) {
  return Eigen::Map<const Eigen::Vector3d>(sim.data()->xpos + 3 * body);
}
inline Eigen::Matrix3d BodyRotation(const Simulation& sim, int body) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(sim.data()->xmat + 9 * body);
}
inline double BodyYaw(const Simulation& sim, int body) {
  const Eigen::Matrix3d R = BodyRotation(sim, body);
  return std::atan2(R(1, 0), R(0, 0));
}

// Two places on the table for an object and where it goes: in the arm's reach, clear of its
// base and of the keyboard, `apart` from each other (world x, y).
inline void DrawTwoPlaces(std::mt19937_64* rng, double apart, Eigen::Vector2d* object, Eigen::Vector2d* destination) {
  std::uniform_real_distribution<double> ox(-0.40, -0.05), oy(-0.15, 0.20), dx(-0.45, -0.04), dy(-0.22, 0.22);
  const Eigen::Vector2d base(-0.35, 0.22);
  do {
    *object = {ox(*rng), oy(*rng)};
    *destination = {dx(*rng), dy(*rng)};
  } while ((*object - base).norm() < 0.22 || (*destination - base).norm() < 0.26 || (*object - *destination).norm() < apart);
}

}  // namespace marionette
