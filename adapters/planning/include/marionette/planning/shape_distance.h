#pragma once
// ShapeDistance: the smallest distance between two groups of primitive shapes (spheres, capsules,
// cylinders, boxes — MuJoCo's geom types, sizes as MuJoCo gives them) at given poses, with FCL.
// Missions use it to judge from the simulator how close the executed arm came to the user.

#include <memory>
#include <vector>

#include <Eigen/Geometry>

namespace marionette::planning {

struct Shape {
  enum class Type { kSphere, kCapsule, kCylinder, kBox };
  Type type = Type::kSphere;
  // MuJoCo's geom_size: sphere (r), capsule/cylinder (r, half length along z), box (half sizes).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

class ShapeDistance {
 public:
  // Throws std::invalid_argument for a non-positive size.
  ShapeDistance(const std::vector<Shape>& a, const std::vector<Shape>& b);
  ~ShapeDistance();
  // Poses of every shape of a and b (same order); negative when they overlap (a lower bound of
  // the penetration, FCL's signed distance).
  double Min(const std::vector<Eigen::Isometry3d>& X_Wa, const std::vector<Eigen::Isometry3d>& X_Wb) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace marionette::planning
