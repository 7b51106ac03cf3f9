#pragma once
// Removes spot points that lie on the robot's own body (the laser pointed at the robot's arm,
// or the detector firing on a reflection on it): the robot is described by capsules (spheres
// when both ends coincide) fixed to its links; a point within radius + margin of one of them,
// at the current configuration, is on the robot. The shapes come from the robot model (the
// MuJoCo adapter builds them from the robot's collision geoms). No allocation per query.

#include <vector>

#include <Eigen/Core>

#include "marionette/core/kinematics/forward_kinematics.h"

namespace marionette {

struct BodyCapsule {
  int link = -1;                                 // KinematicModel link index
  Eigen::Vector3d a_L = Eigen::Vector3d::Zero();  // segment ends in the link frame
  Eigen::Vector3d b_L = Eigen::Vector3d::Zero();
  double radius = 0.0;                           // m
};

class RobotBodyFilter {
 public:
  // Throws std::invalid_argument for a capsule on a link the model does not have, a negative
  // radius or margin.
  RobotBodyFilter(const KinematicModel& model, std::vector<BodyCapsule> capsules, double margin_m = 0.03);

  // Whether p_R (robot root frame, as the FK of `data`) is on the robot.
  bool OnRobot(const KinematicData& data, const Eigen::Vector3d& p_R) const;
  // Whether the robot's body hides `to_R` from `from_R` (e.g. the arm in front of the spot, seen
  // from the head camera): the segment between them passes through a capsule. The last
  // `end_clearance_m` before `to_R` do not count (the surface the point lies on, or a hand
  // touching it, is not an occluder of the point itself).
  bool HidesPoint(const KinematicData& data, const Eigen::Vector3d& from_R, const Eigen::Vector3d& to_R,
                  double end_clearance_m = 0.01) const;
  // Distance from p_R to the nearest capsule surface (negative inside); +inf without capsules.
  double Distance(const KinematicData& data, const Eigen::Vector3d& p_R) const;

  const std::vector<BodyCapsule>& capsules() const { return capsules_; }
  double margin() const { return margin_; }

 private:
  std::vector<BodyCapsule> capsules_;
  double margin_;
};

}  // namespace marionette
