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

bool RobotBodyFilter::OnRobot(const KinematicData& data, const Eigen::Vector3d& p_R) const {
  return Distance(data, p_R) <= margin_;
}

}  // namespace marionette
