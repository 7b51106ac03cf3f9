#pragma once
// SimulatedRobot: a robot in a MuJoCo world wired to Marionette's controller stack —
// Simulation, RobotConfig, kinematics of the robot subtree, MujocoRobotIo and a
// WholeBodyController — stepped at the world's timestep (1 kHz control, one physics step per
// control cycle).
//
// Cycle: BeginCycle() reads the robot and updates kinematics; the mission adds IK tasks
// (controller().ik()) and sets gripper fields of command(); EndCycle() solves, writes the
// command and steps physics.

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "marionette/config/robot_config.h"
#include "marionette/core/laser/robot_body_filter.h"
#include "marionette/core/control/whole_body_controller.h"
#include "marionette/mujoco/mujoco_kinematics.h"
#include "marionette/mujoco/mujoco_robot_io.h"
#include "marionette/mujoco/proximity.h"
#include "marionette/mujoco/simulation.h"

namespace marionette {

// A point frame P fixed on a model link L (from an MJCF site).
struct LinkFrame {
  int link = -1;
  RigidTransform X_LP;
};

class SimulatedRobot {
 public:
  SimulatedRobot(const std::filesystem::path& world, const std::filesystem::path& robot_config);

  Simulation& sim() { return sim_; }
  const Simulation& sim() const { return sim_; }
  const RobotConfig& config() const { return config_; }
  const KinematicModel& model() const { return kinematics_.model; }
  const MujocoKinematics& kinematics() const { return kinematics_; }
  MujocoRobotIo& io() { return *io_; }
  WholeBodyController& controller() { return *controller_; }
  const WholeBodyController& controller() const { return *controller_; }
  const RobotState& state() const { return state_; }
  RobotCommand& command() { return command_; }
  double dt() const { return sim_.timestep(); }

  // MuJoCo body of a model link (-1 for intermediate links of multi-joint bodies).
  int BodyOfLink(int link) const { return link >= 0 && link < static_cast<int>(body_of_link_.size()) ? body_of_link_[link] : -1; }
  // Frame of an MJCF site on the robot; throws naming the site if absent or not on the robot.
  LinkFrame SiteFrame(const std::string& site) const;
  // Pose of a frame at the controller's current configuration.
  RigidTransform FramePoseNow(const LinkFrame& frame) const;

  // The model configuration as measured this cycle: RobotIo joints from state(), base from
  // odometry, joints RobotIo does not report from the controller's references. Sized num_q.
  void MeasuredConfiguration(Eigen::VectorXd* q) const;
  // The same for velocities (base: odometry twist in the odometry frame; joints RobotIo does
  // not report: 0) and for the joint torque sensors (RobotIo joints; others 0). Sized num_q.
  void MeasuredVelocity(Eigen::VectorXd* v) const;
  void MeasuredJointTorques(Eigen::VectorXd* tau) const;
  // q indices of the RobotIo joints (those with torque sensors), in RobotIo order.
  const std::vector<int>& sensed_joints() const { return controller_->params().io_joint_q; }
  // Capsules covering the robot's collision geoms, on model links (mujoco/body_capsules.h).
  std::vector<BodyCapsule> BodyCapsules() const;

  // robot.yaml's posture `name` (RobotIo joint order) with the joints named in `joints` set to
  // their values: a mission's start pose. Throws std::invalid_argument naming a joint the robot
  // does not have.
  Eigen::VectorXd Posture(const std::string& name, const std::map<std::string, double>& joints) const;
  // Places the robot in a joint configuration (RobotIo joint order) and resets the controller.
  void SetJointPositions(const Eigen::VectorXd& q);

  // Reads the robot, updates kinematics, and adds the collision-avoidance safety constraints:
  // pairs of robot links, and robot links and static obstacles, closer than
  // self_collision_activation keep at least self_collision_safe_distance apart.
  void BeginCycle();
  long self_collision_constraints() const { return self_collision_constraints_; }
  // Also keep robot links (the gripper jaws included) away from bodies welded to the world
  // (tables, walls); overrides robot.yaml's self_collision.static_obstacles for this world.
  // `touchable` names static bodies the task touches on purpose (a button to press): no
  // avoidance against those. Throws std::invalid_argument naming a body the world lacks.
  void SetStaticObstacleAvoidance(bool on, const std::vector<std::string>& touchable = {});
  IkResult EndCycle();
  // Physics steps with the robot holding its last command (no controller update).
  void StepHolding();

  // Worst joint-limit violation (rad or m, 0 if none) and |q̇|/limit at the current state, over
  // the position-controlled joints and the base.
  // `worst_joint` (optional) receives the name of the joint that sets the value.
  double JointLimitViolation(std::string* worst_joint = nullptr) const;
  // Contacts in which a robot geom touches (contact force possible: dist < includemargin; not
  // proximity reports) a geom of
  // MuJoCo body `body`; with `robot_subtree` >= 0 only robot geoms in that body's subtree (a
  // hand) count.
  int TouchingContactsWith(int body, int robot_subtree = -1) const;
  // Touching contacts between two robot geoms (a self-collision; MuJoCo already leaves out
  // parent-child pairs).
  int SelfContacts() const;
  double JointVelocityRatio(std::string* worst_joint = nullptr) const;

 private:
  Simulation sim_;
  RobotConfig config_;
  MujocoKinematics kinematics_;
  std::unique_ptr<MujocoRobotIo> io_;
  std::unique_ptr<WholeBodyController> controller_;
  RobotState state_;
  RobotCommand command_;
  std::vector<int> limit_qpos_, limit_dof_, limit_joint_;
  std::vector<double> velocity_limit_;
  std::vector<int> link_of_body_;             // per MuJoCo body: model link or -1
  std::vector<int> body_of_link_;             // per model link: MuJoCo body or -1
  std::vector<ProximityPair> proximity_;
  std::vector<char> touchable_body_;         // per MuJoCo body: avoidance skips it
  int root_body_ = -1;                       // MuJoCo body of config_.root_body
  long self_collision_constraints_ = 0;
};

}  // namespace marionette
