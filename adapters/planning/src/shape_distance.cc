#include "marionette/planning/shape_distance.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

namespace marionette::planning {

struct ShapeDistance::Impl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> a, b;
  std::vector<double> ra, rb;  // bounding-sphere radii about the shapes' centres
};

namespace {

double BoundingRadius(const Shape& s) {
  switch (s.type) {
    case Shape::Type::kSphere: return s.size[0];
    case Shape::Type::kCapsule: return s.size[0] + s.size[1];
    case Shape::Type::kCylinder: return std::hypot(s.size[0], s.size[1]);
    case Shape::Type::kBox: return s.size.norm();
  }
  return 0.0;
}

std::unique_ptr<fcl::CollisionObjectd> Make(const Shape& s) {
  if (!((s.size.array() > 0) || (s.size.array() == 0)).all()) throw std::invalid_argument("ShapeDistance: negative size");
  std::shared_ptr<fcl::CollisionGeometryd> g;
  switch (s.type) {
    case Shape::Type::kSphere:
      if (!(s.size[0] > 0)) throw std::invalid_argument("ShapeDistance: sphere radius > 0 expected");
      g = std::make_shared<fcl::Sphered>(s.size[0]);
      break;
    case Shape::Type::kCapsule:
    case Shape::Type::kCylinder:
      if (!(s.size[0] > 0) || !(s.size[1] > 0)) throw std::invalid_argument("ShapeDistance: radius and half length > 0 expected");
      if (s.type == Shape::Type::kCapsule) g = std::make_shared<fcl::Capsuled>(s.size[0], 2 * s.size[1]);
      else g = std::make_shared<fcl::Cylinderd>(s.size[0], 2 * s.size[1]);
      break;
    case Shape::Type::kBox:
      if (!(s.size.array() > 0).all()) throw std::invalid_argument("ShapeDistance: box half sizes > 0 expected");
      g = std::make_shared<fcl::Boxd>(2 * s.size);
      break;
  }
  return std::make_unique<fcl::CollisionObjectd>(g);
}

}  // namespace

ShapeDistance::ShapeDistance(const std::vector<Shape>& a, const std::vector<Shape>& b) : impl_(std::make_unique<Impl>()) {
  for (const Shape& s : a) impl_->a.push_back(Make(s)), impl_->ra.push_back(BoundingRadius(s));
  for (const Shape& s : b) impl_->b.push_back(Make(s)), impl_->rb.push_back(BoundingRadius(s));
}

ShapeDistance::~ShapeDistance() = default;

double ShapeDistance::Min(const std::vector<Eigen::Isometry3d>& X_Wa, const std::vector<Eigen::Isometry3d>& X_Wb) const {
  if (X_Wa.size() != impl_->a.size() || X_Wb.size() != impl_->b.size())
    throw std::invalid_argument("ShapeDistance::Min: one pose per shape expected");
  for (std::size_t i = 0; i < X_Wa.size(); ++i) impl_->a[i]->setTransform(X_Wa[i]);
  for (std::size_t j = 0; j < X_Wb.size(); ++j) impl_->b[j]->setTransform(X_Wb[j]);
  double best = std::numeric_limits<double>::infinity();
  fcl::DistanceRequestd request;
  request.enable_signed_distance = true;
  for (std::size_t i = 0; i < X_Wa.size(); ++i)
    for (std::size_t j = 0; j < X_Wb.size(); ++j) {
      // Bounding spheres farther apart than the best so far cannot give a smaller distance.
      if ((X_Wa[i].translation() - X_Wb[j].translation()).norm() - impl_->ra[i] - impl_->rb[j] > best) continue;
      fcl::DistanceResultd result;
      fcl::distance(impl_->a[i].get(), impl_->b[j].get(), request, result);
      best = std::min(best, result.min_distance);
    }
  return best;
}

}  // namespace marionette::planning
