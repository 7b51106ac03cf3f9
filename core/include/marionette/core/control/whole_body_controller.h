#pragma once
// WholeBodyController: turns Cartesian/posture velocity tasks into RobotIo commands for a
// mobile manipulator, through the prioritized differential IK.
//
// Per control cycle (period dt):
//   1. Update(state): the model configuration q is the robot's reference q_ref for the joints
//      (integrated here, so references stay inside the limits) and the measured odometry for the
//      planar base joints (x, y, yaw in the world/odometry frame); forward kinematics.
//   2. The caller adds tasks to ik() using data() (poses at q).
//   3. Solve(): joint velocity bounds (position, velocity, acceleration limits), IK, integration
//      q_ref += q̇ dt, and the command: joint references, base twist in the base frame.
// Joints not listed in `driven` (e.g. gripper, head when not used) are held (q̇ = 0).
// Real-time: no allocation, no throw after construction.

#include <array>
#include <vector>

#include "marionette/core/control/differential_ik.h"
#include "marionette/core/control/joint_velocity_bounds.h"
#include "marionette/core/control/robot_io.h"

namespace marionette {

struct WholeBodyParams {
  double dt = 1e-3;                         // control period, s
  std::vector<int> io_joint_q;              // per RobotIo joint: its q index in the model
  std::array<int, 3> base_q{-1, -1, -1};    // q indices of base x, y, yaw (or -1: fixed base)
  Eigen::VectorXd velocity_limit;           // num_q (base joints included), finite
  Eigen::VectorXd acceleration_limit;       // num_q
  std::vector<char> driven;                 // num_q: 1 = the IK may move this joint
  JointBoundsParams bounds;
  DifferentialIkParams ik;
  int max_tasks = 8;
};

class WholeBodyController {
 public:
  // Throws std::invalid_argument on inconsistent sizes or non-finite/negative limits.
  WholeBodyController(const KinematicModel& model, WholeBodyParams params);

  // Starts from the measured state: references = measured joint positions.
  void Reset(const RobotState& state);
  // Step 1: configuration and kinematics for this cycle; also clears the IK tasks.
  void Update(const RobotState& state);
  DifferentialIk& ik() { return ik_; }
  // Step 2 (optional): prescribes this cycle's velocity of one joint (e.g. from a joint-space
  // admittance); the IK treats it as given. It is clamped into the joint's bounds in Solve().
  void PrescribeJointVelocity(int q_index, double qdot);
  const KinematicData& data() const { return data_; }
  const Eigen::VectorXd& q() const { return q_; }
  // Step 3: solves and writes the command (sized for RobotIo), keeping gripper fields as given.
  IkResult Solve(RobotCommand* command);
  // Model joint velocities of the last solution (num_q).
  const Eigen::VectorXd& qdot() const { return qdot_; }

  const KinematicModel& model() const { return model_; }
  const WholeBodyParams& params() const { return params_; }

 private:
  const KinematicModel& model_;
  WholeBodyParams params_;
  DifferentialIk ik_;
  KinematicData data_;
  Eigen::VectorXd q_, q_ref_, qdot_, qdot_previous_, lower_, upper_, q_min_, q_max_;
  Eigen::VectorXd prescribed_qdot_;     // num_q, valid where prescribed_ is set
  std::vector<char> prescribed_;
  double base_yaw_ = 0.0;
};

}  // namespace marionette
