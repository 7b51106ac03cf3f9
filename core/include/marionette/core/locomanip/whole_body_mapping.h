#pragma once
// The Robot Interface of the laser-guided interface (thesis §7.4): this cycle's capability
// commands (capability_controller.h) as whole-body IK tasks.
//
//   - base planar / base yaw twist (base frame B)  -> prescribed velocities of the planar base
//     joints (odometry frame), zero when neither is active (the base holds its position);
//   - squat rate -> prescribed pelvis-height joint velocity (zero when inactive);
//   - gaze rate  -> prescribed head-pitch velocity (zero when inactive);
//   - an active arm -> a Cartesian task on its end-effector: the commanded twist (B axes, rows
//     that are free get weight 0) plus the motion the prescribed joints already give the
//     end-effector, so the arm moves relative to the base as commanded while the base drives or
//     squats; an inactive arm's joints are held (it rides along rigidly);
//   - every other joint in `held_q` (e.g. the torso) is held.
// Real-time: no allocation or throw after construction.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "marionette/core/control/whole_body_controller.h"
#include "marionette/core/locomanip/capability_controller.h"

namespace marionette::locomanip {

struct WholeBodyMap {
  std::array<int, 3> base_q{-1, -1, -1};  // model q of base x, y, yaw (odometry frame)
  int pelvis_q = -1;                      // squat joint (vertical slide), -1: none
  int head_pitch_q = -1;                  // gaze joint, -1: none
  std::array<std::vector<int>, 2> arm_q;  // left, right arm joints
  std::array<int, 2> ee_link{-1, -1};     // end-effector links
  std::array<Eigen::Vector3d, 2> p_LE{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // EE points on them
  std::vector<int> held_q;                // held unless a capability drives them
  int arm_task_priority = 1;
};

class WholeBodyMapping {
 public:
  // Throws std::invalid_argument for indices outside the model.
  WholeBodyMapping(const KinematicModel& model, WholeBodyMap map);

  // Adds this cycle's tasks to `wbc` (after wbc->Update()). `base_yaw` is the measured heading.
  void Apply(const CapabilityController& controller, double base_yaw, WholeBodyController* wbc);
  const WholeBodyMap& map() const { return map_; }

 private:
  const KinematicModel& model_;
  WholeBodyMap map_;
  Eigen::VectorXd prescribed_qdot_;  // num_q
  Eigen::MatrixXd J_;                // 6 x num_q
};

}  // namespace marionette::locomanip
