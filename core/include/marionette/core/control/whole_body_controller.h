#pragma once
// WholeBodyController: turns Cartesian/posture velocity tasks into RobotIo commands for a
// mobile manipulator, through the prioritized differential IK.
//
// Per control cycle (period dt):
//   1. Update(state): the model configuration q is the robot's reference q_ref for the joints
//      (integrated here, so references stay inside the limits, and kept within
//      max_reference_lead of the measured joints) and the measured odometry for the planar base
//      joints (x, y, yaw in the world/odometry frame); forward kinematics.
//   2. The caller adds tasks to ik() using data() (poses at q).
//   3. Solve(): joint velocity bounds (position, velocity, acceleration limits), IK, integration
//      q_ref += q̇ dt, and the command: joint references, base twist in the base frame.
// The planar base is a velocity servo on the robot (wheels, odometry), so the position of each
// base axis the IK keeps still is held here: its reference stays where it was (within
// max_base_lead of the odometry) and the twist adds base_hold_gain · (reference − odometry),
// rate-limited by the axis' acceleration limit. Pushes on the robot (squeezing a box, a rope
// pulling an arm) then do not make a still base creep; a moving axis follows its odometry, so
// the hold never pushes against whatever stops the base.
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
  // The joint references may lead the measured joints by at most this (rad or m): a joint held
  // back by a contact does not wind its reference up and then jump when released.
  double max_reference_lead = 0.05;
  // Distance constraints: approach speed limited to sqrt(2 a d) with this a (m/s²).
  double max_approach_deceleration = 2.0;
  double max_separation_speed = 0.1;  // m/s, push-apart speed when inside the safe distance
  // Base position hold (see above): gain (1/s, 0 = off) and the most the base reference may
  // lead the odometry (m for x/y, rad for yaw).
  double base_hold_gain = 5.0;
  double max_base_lead = 0.05;
  // Brake(): once a braked joint's command is at rest, its reference follows the measured joint
  // until the joint is slower than this (rad/s or m/s), then holds.
  double stop_settle_speed = 0.02;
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
  // admittance): a joint-velocity task just below the safety constraints, above every
  // Cartesian task, so it is met exactly unless a safety constraint (or a hard bound) needs
  // otherwise.
  void PrescribeJointVelocity(int q_index, double qdot);
  // Step 2 (optional): keeps two links apart (self-collision, obstacles). Points p_a on link a
  // and p_b on link b (root frame) are `distance` apart along the unit normal n (from a to b);
  // adds the safety inequality (highest priority) that they do not approach faster than
  //   −d/dt distance <= min(gain · g, sqrt(2 a g)),  g = distance − safe_distance,
  // so the gap closes no faster than it can be braked (a = max_approach_deceleration) and
  // shrinks exponentially towards safe_distance, never below it.
  // link_b = -1 means a fixed obstacle. Returns false when the IK's row storage is full.
  // Step 2 (optional): makes a joint's reference its measured position (a stop that holds the
  // joint where it is rather than where its reference had got to). For a base joint, the base
  // position hold then holds the base where it is measured.
  void HoldMeasured(int q_index);
  // Step 2 (optional): a stop. The joint's velocity ramps down to rest within `time_to_rest`
  // seconds from now (as hard as that needs, never more gently than its acceleration limit
  // allows), whatever the tasks ask; once at rest it is held where it settles (the reference
  // follows the measured joint until it is slower than stop_settle_speed). Call every cycle of
  // the stop with the time left.
  void Brake(int q_index, double time_to_rest);
  bool AddDistanceConstraint(int link_a, const Eigen::Vector3d& p_a, int link_b, const Eigen::Vector3d& p_b,
                             const Eigen::Vector3d& n_ab, double distance, double safe_distance, double gain);
  const KinematicData& data() const { return data_; }
  const Eigen::VectorXd& q() const { return q_; }
  // Step 3: solves and writes the command (sized for RobotIo), keeping gripper fields as given.
  IkResult Solve(RobotCommand* command);
  // Model joint velocities of the last solution (num_q).
  const Eigen::VectorXd& qdot() const { return qdot_; }

  const KinematicModel& model() const { return model_; }
  const WholeBodyParams& params() const { return params_; }

 private:
  void HoldBaseAxisMeasured(int q_index);

  const KinematicModel& model_;
  WholeBodyParams params_;
  DifferentialIk ik_;
  KinematicData data_;
  Eigen::VectorXd q_, q_ref_, qdot_, qdot_previous_, lower_, upper_, q_min_, q_max_;
  Eigen::VectorXd prescribed_qdot_;     // num_q, valid where prescribed_ is set
  Eigen::VectorXd q_measured_;          // num_q, measured joints (model order), NaN if unknown
  Eigen::VectorXd qdot_measured_;       // num_q, their measured velocities, NaN if unknown
  std::vector<char> prescribed_;
  Eigen::VectorXd brake_time_;          // num_q, time to rest of a braking joint (NaN: not braking)
  Eigen::MatrixXd J_a_, J_b_;           // 3 x num_q scratch
  Eigen::RowVectorXd distance_row_;     // num_q scratch
  double base_yaw_ = 0.0;
  Eigen::Vector3d base_ref_ = Eigen::Vector3d::Zero();       // x, y, yaw: held base position
  Eigen::Vector3d base_measured_ = Eigen::Vector3d::Zero();  // odometry of this cycle
  Eigen::Vector3d base_correction_ = Eigen::Vector3d::Zero();  // last hold correction, m/s, rad/s
};

}  // namespace marionette
