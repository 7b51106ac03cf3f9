#include "marionette/core/laser/robot_body_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace marionette {

RobotBodyFilter::RobotBodyFilter(const KinematicModel& model, std::vector<BodyCapsule> capsules, double margin_m)
    : capsules_(std::move(capsules)), margin_(margin_m) {
  if (!(margin_m >= 0) || !std::isfinite(margin_m)) throw std::invalid_argument("robot body filter: margin must be >= 0");
  for (std::size_t i = 0; i < capsules_.size(); ++i) {
    const BodyCapsule& c = capsules_[i];
    if (c.link < 0 || c.link >= model.num_links())
      throw std::invalid_argument("robot body filter: capsule " + std::to_string(i) + " is on link " +
                                  std::to_string(c.link) + ", the model has " + std::to_string(model.num_links()));
    if (!(c.radius >= 0) || !c.a_L.allFinite() || !c.b_L.allFinite())
      throw std::invalid_argument("robot body filter: capsule " + std::to_string(i) + " needs finite ends and radius >= 0");
  }
}

double RobotBodyFilter::Distance(const KinematicData& data, const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const BodyCapsule& c : capsules_) {
    const RigidTransform& X = data.X_RL[c.link];
    const Eigen::Vector3d a = X * c.a_L, b = X * c.b_L;
    const Eigen::Vector3d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + s * ab)).norm() - c.radius);
  }
  return best;
}

namespace {

// Squared distance between segments [p1, q1] and [p2, q2] (closest points clamped to both).
double SegmentSegmentDistance2(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                               const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kTiny = 1e-12;
  double s = 0.0, t = 0.0;
  if (a <= kTiny && e <= kTiny) return r.squaredNorm();
  if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kTiny ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + s * d1) - (p2 + t * d2)).squaredNorm();
}

}  // namespace

bool RobotBodyFilter::HidesPoint(const KinematicData& data, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                 double end_clearance_m) const {
  const Eigen::Vector3d ray = to - from;
  const double length = ray.norm();
  if (!(length > end_clearance_m)) return false;
  const Eigen::Vector3d end = from + ray * ((length - end_clearance_m) / length);
  for (const BodyCapsule& c : capsules_) {
    const RigidTransform& X = data.X_RL[c.link];
    if (SegmentSegmentDistance2(from, end, X * c.a_L, X * c.b_L) < c.radius * c.radius) return true;
  }
  return false;
}

bool RobotBodyFilter::OnRobot(const KinematicData& data, const Eigen::Vector3d& p_R) const {
  return Distance(data, p_R) <= margin_;
}

}  // namespace marionette
