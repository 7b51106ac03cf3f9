#include "marionette/missions/simulated_robot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "marionette/mujoco/body_capsules.h"
#include "marionette/mujoco/contacts.h"

namespace marionette {

SimulatedRobot::SimulatedRobot(const std::filesystem::path& world, const std::filesystem::path& robot_config)
    : sim_(Simulation::LoadFile(world)), config_(LoadRobotConfig(robot_config)) {
  kinematics_ = KinematicModelFromMujoco(sim_.model(), config_.root_body);
  root_body_ = sim_.BodyId(config_.root_body);
  const KinematicModel& model = kinematics_.model;
  const mjModel* m = sim_.model();

  // Low-level joint controllers of the simulated robot.
  MujocoRobotIoParams io_params;
  for (const JointConfig& j : config_.joints) {
    if (model.FindJoint(j.name) < 0)
      throw std::invalid_argument(config_.source.string() + ": joints: '" + j.name + "' is not a joint of body '" +
                                  config_.root_body + "' in " + world.string());
    io_params.joints.push_back(j.name);
    io_params.gains.push_back({j.kp, j.kd});
  }
  io_params.base_joints = config_.base_joints;
  io_params.gripper_joint = config_.gripper_joint;
  io_params.gripper_closed = config_.gripper_closed;
  io_params.gripper_open = config_.gripper_open;
  io_params.torque_sensor = {config_.torque_sensor_noise_std, config_.torque_sensor_bias_max,
                             config_.torque_sensor_resolution, 1};
  io_ = std::make_unique<MujocoRobotIo>(&sim_, io_params);

  // Whole-body controller over the full model (base joints included).
  WholeBodyParams wb;
  wb.dt = sim_.timestep();
  const int n = model.num_q();
  wb.velocity_limit = Eigen::VectorXd::Constant(n, 1.0);
  wb.acceleration_limit = Eigen::VectorXd::Constant(n, 10.0);
  wb.driven.assign(n, 0);
  for (const JointConfig& j : config_.joints) {
    const int qi = model.QIndex(j.name);
    wb.io_joint_q.push_back(qi);
    wb.velocity_limit[qi] = std::min(j.velocity, model.joint(model.movable_joints()[qi]).limits.velocity);
    wb.acceleration_limit[qi] = j.acceleration;
    wb.driven[qi] = j.ik ? 1 : 0;
  }
  if (!config_.base_joints[0].empty()) {
    for (int k = 0; k < 3; ++k) {
      const int qi = model.QIndex(config_.base_joints[k]);
      wb.base_q[k] = qi;
      wb.velocity_limit[qi] = config_.base_velocity[k];
      wb.acceleration_limit[qi] = config_.base_acceleration[k];
      wb.driven[qi] = 1;
    }
  }
  wb.bounds.position_margin = config_.position_margin;
  // Metrics below judge against the full limits; the IK plans with headroom for tracking.
  const Eigen::VectorXd full_velocity_limit = wb.velocity_limit;
  wb.velocity_limit *= config_.velocity_fraction;
  wb.ik.damping = config_.ik_damping;
  wb.ik.singular_threshold = config_.ik_singular_threshold;
  controller_ = std::make_unique<WholeBodyController>(kinematics_.model, wb);

  // Joints whose limits the run-time metrics watch.
  for (const JointConfig& j : config_.joints) {
    const int id = sim_.JointId(j.name);
    limit_joint_.push_back(id);
    limit_qpos_.push_back(m->jnt_qposadr[id]);
    limit_dof_.push_back(m->jnt_dofadr[id]);
    velocity_limit_.push_back(full_velocity_limit[model.QIndex(j.name)]);
  }
  if (!config_.base_joints[0].empty()) {
    for (int k = 0; k < 3; ++k) {
      const int id = sim_.JointId(config_.base_joints[k]);
      limit_joint_.push_back(id);
      limit_qpos_.push_back(m->jnt_qposadr[id]);
      limit_dof_.push_back(m->jnt_dofadr[id]);
      velocity_limit_.push_back(config_.base_velocity[k]);
    }
  }
  link_of_body_.assign(m->nbody, -1);
  body_of_link_.assign(kinematics_.model.num_links(), -1);
  for (int b = 0; b < m->nbody; ++b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    if (name) link_of_body_[b] = kinematics_.model.FindLink(name);
    if (link_of_body_[b] >= 0) body_of_link_[link_of_body_[b]] = b;
  }
  proximity_.reserve(256);
  io_->Read(&state_);
  command_ = io_->HoldCommand(state_);
  controller_->Reset(state_);
}

LinkFrame SimulatedRobot::SiteFrame(const std::string& site) const {
  const mjModel* m = sim_.model();
  const int id = sim_.SiteId(site);
  const char* body = mj_id2name(m, mjOBJ_BODY, m->site_bodyid[id]);
  const int link = body ? kinematics_.model.FindLink(body) : -1;
  if (link < 0)
    throw std::invalid_argument(sim_.source().string() + ": site '" + site + "' is not on the robot '" +
                                config_.root_body + "'");
  LinkFrame frame;
  frame.link = link;
  frame.X_LP.translation = Eigen::Vector3d(m->site_pos[3 * id], m->site_pos[3 * id + 1], m->site_pos[3 * id + 2]);
  const mjtNum* q = m->site_quat + 4 * id;
  frame.X_LP.rotation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  return frame;
}

RigidTransform SimulatedRobot::FramePoseNow(const LinkFrame& frame) const {
  return FramePose(controller_->data(), frame.link, frame.X_LP);
}

void SimulatedRobot::MeasuredConfiguration(Eigen::VectorXd* q) const {
  *q = controller_->q();
  const std::vector<int>& io_q = controller_->params().io_joint_q;
  for (std::size_t i = 0; i < io_q.size() && static_cast<Eigen::Index>(i) < state_.q.size(); ++i)
    (*q)[io_q[i]] = state_.q[static_cast<Eigen::Index>(i)];
  const std::array<int, 3>& base = controller_->params().base_q;
  for (int k = 0; k < 3; ++k)
    if (base[k] >= 0) (*q)[base[k]] = state_.base_pose[k];
}

void SimulatedRobot::MeasuredVelocity(Eigen::VectorXd* v) const {
  v->setZero(model().num_q());
  const std::vector<int>& io_q = controller_->params().io_joint_q;
  for (std::size_t i = 0; i < io_q.size() && static_cast<Eigen::Index>(i) < state_.qdot.size(); ++i)
    (*v)[io_q[i]] = state_.qdot[static_cast<Eigen::Index>(i)];
  const std::array<int, 3>& base = controller_->params().base_q;
  if (base[0] >= 0 && base[1] >= 0 && base[2] >= 0) {
    // Base twist (base frame) -> slide and yaw rates (odometry frame).
    const double yaw = state_.base_pose.z(), c = std::cos(yaw), s = std::sin(yaw);
    (*v)[base[0]] = c * state_.base_twist.x() - s * state_.base_twist.y();
    (*v)[base[1]] = s * state_.base_twist.x() + c * state_.base_twist.y();
    (*v)[base[2]] = state_.base_twist.z();
  }
}

void SimulatedRobot::MeasuredJointTorques(Eigen::VectorXd* tau) const {
  tau->setZero(model().num_q());
  const std::vector<int>& io_q = controller_->params().io_joint_q;
  for (std::size_t i = 0; i < io_q.size() && static_cast<Eigen::Index>(i) < state_.tau.size(); ++i)
    (*tau)[io_q[i]] = state_.tau[static_cast<Eigen::Index>(i)];
}

std::vector<BodyCapsule> SimulatedRobot::BodyCapsules() const {
  return marionette::BodyCapsules(sim_.model(), kinematics_.model, root_body_);
}

Eigen::VectorXd SimulatedRobot::Posture(const std::string& name, const std::map<std::string, double>& joints) const {
  Eigen::VectorXd q = config_.Posture(name);
  const std::vector<std::string>& names = io_->joint_names();
  for (const auto& [joint, value] : joints) {
    const auto it = std::find(names.begin(), names.end(), joint);
    if (it == names.end())
      throw std::invalid_argument("posture '" + name + "': the robot has no joint '" + joint + "' (" + sim_.source().string() + ")");
    q[it - names.begin()] = value;
  }
  return q;
}

void SimulatedRobot::SetJointPositions(const Eigen::VectorXd& q) {
  io_->SetJointPositions(q);
  io_->Read(&state_);
  command_ = io_->HoldCommand(state_);
  controller_->Reset(state_);
}

void SimulatedRobot::SetStaticObstacleAvoidance(bool on, const std::vector<std::string>& touchable) {
  config_.avoid_static_obstacles = on;
  touchable_body_.assign(sim_.model()->nbody, 0);
  for (const std::string& name : touchable) touchable_body_[sim_.BodyId(name)] = 1;
}

void SimulatedRobot::BeginCycle() {
  io_->Read(&state_);
  controller_->Update(state_);
  // Collision avoidance: MuJoCo's proximity pairs of robot geoms become distance constraints
  // at the top priority of the IK.
  proximity_.clear();
  CollectSelfProximity(sim_.model(), sim_.data(), root_body_, config_.self_collision_activation,
                       &proximity_);
  // Static obstacles (bodies welded to the world: tables, walls, bricks) likewise, against the
  // robot geoms with a proximity margin (the jaws through their proximity shells), except the
  // bodies the task touches on purpose (SetStaticObstacleAvoidance).
  const std::size_t num_self = proximity_.size();
  if (config_.avoid_static_obstacles)
    CollectObstacleProximity(sim_.model(), sim_.data(), root_body_,
                             config_.self_collision_activation, &proximity_);
  for (std::size_t i = 0; i < proximity_.size(); ++i) {
    const ProximityPair& p = proximity_[i];
    const bool obstacle = i >= num_self;
    const int a = link_of_body_[p.body_a], b = obstacle ? -1 : link_of_body_[p.body_b];
    if (a < 0 || (!obstacle && b < 0)) continue;
    if (obstacle && !touchable_body_.empty() && touchable_body_[p.body_b]) continue;
    if (controller_->AddDistanceConstraint(a, p.p_a, b, p.p_b, p.n_ab, p.distance, config_.self_collision_safe_distance,
                                           config_.self_collision_gain))
      ++self_collision_constraints_;
  }
}

IkResult SimulatedRobot::EndCycle() {
  const IkResult result = controller_->Solve(&command_);
  io_->Write(command_);
  io_->ApplyControls();
  sim_.Step();
  return result;
}

void SimulatedRobot::StepHolding() {
  io_->ApplyControls();
  sim_.Step();
}

double SimulatedRobot::JointLimitViolation(std::string* worst_joint) const {
  const mjModel* m = sim_.model();
  const mjData* d = sim_.data();
  double worst = 0.0;
  for (std::size_t i = 0; i < limit_joint_.size(); ++i) {
    const int j = limit_joint_[i];
    if (!m->jnt_limited[j]) continue;
    const double q = d->qpos[limit_qpos_[i]];
    const double violation = std::max(q - m->jnt_range[2 * j + 1], m->jnt_range[2 * j] - q);
    if (violation > worst) {
      worst = violation;
      if (worst_joint) *worst_joint = mj_id2name(m, mjOBJ_JOINT, j);
    }
  }
  return worst;
}

int SimulatedRobot::TouchingContactsWith(int body, int robot_subtree) const {
  const mjModel* m = sim_.model();
  const int root = root_body_;
  auto on_robot = [&](int b) {
    return m->body_rootid[b] == root && (robot_subtree < 0 || InSubtree(m, b, robot_subtree));
  };
  return CountTouchingContacts(m, sim_.data(), [&](int b1, int b2) {
    return (b1 == body && on_robot(b2)) || (b2 == body && on_robot(b1));
  });
}

int SimulatedRobot::SelfContacts() const {
  const mjModel* m = sim_.model();
  const int root = root_body_;
  return CountTouchingContacts(m, sim_.data(),
                               [&](int b1, int b2) { return m->body_rootid[b1] == root && m->body_rootid[b2] == root; });
}

double SimulatedRobot::JointVelocityRatio(std::string* worst_joint) const {
  const mjModel* m = sim_.model();
  const mjData* d = sim_.data();
  double worst = 0.0;
  for (std::size_t i = 0; i < limit_dof_.size(); ++i) {
    const double ratio = std::abs(d->qvel[limit_dof_[i]]) / velocity_limit_[i];
    if (ratio > worst) {
      worst = ratio;
      if (worst_joint) *worst_joint = mj_id2name(m, mjOBJ_JOINT, limit_joint_[i]);
    }
  }
  return worst;
}

}  // namespace marionette
