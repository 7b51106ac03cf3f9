#pragma once
// HealthyHand: the simulated user's healthy hand in the assistive missions (thesis §8.3.1–2: a
// person with one impaired arm works together with the robot). A mocap body moved along smooth
// (minimum-jerk) paths; it holds an object through a weld equality, activated at the pose the
// object has in the hand when it closes (a compliant grip: the weld's solref). Step() every
// simulation step.
#include <string>

#include <Eigen/Geometry>

#include "marionette/mujoco/simulation.h"

namespace marionette {

class HealthyHand {
 public:
  // `mocap_body`: the hand; `grip_weld`: a weld from the hand (body1) to the object it holds.
  HealthyHand(Simulation* sim, const std::string& mocap_body, const std::string& grip_weld);

  void Step(double t);
  // Starts a motion to `X_WH` taking `duration_s` from `t`.
  void MoveTo(const Eigen::Isometry3d& X_WH, double duration_s, double t);
  bool moving(double t) const { return t < end_s_; }
  Eigen::Isometry3d pose() const;
  // Closes on the object (where it is now) / lets it go.
  void Grasp();
  void Release();
  bool holding() const;
  // The object's pose in the hand while holding (as grasped).
  Eigen::Isometry3d object_in_hand() const { return X_HO_; }
  // The hand's pose that puts the held object at `X_WO`.
  Eigen::Isometry3d HandFor(const Eigen::Isometry3d& X_WO) const { return X_WO * X_HO_.inverse(); }

 private:
  Simulation* sim_;
  int body_ = -1, mocap_ = -1, weld_ = -1, object_ = -1;
  Eigen::Isometry3d from_ = Eigen::Isometry3d::Identity(), to_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_HO_ = Eigen::Isometry3d::Identity();
  double start_s_ = 0.0, end_s_ = -1.0;
};

}  // namespace marionette
