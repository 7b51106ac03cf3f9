#include "marionette/mujoco/mujoco_kinematics.h"

#include <cmath>
#include <stdexcept>

namespace marionette {
namespace {

RigidTransform BodyOffset(const mjModel* m, int body) {
  const mjtNum* p = m->body_pos + 3 * body;
  const mjtNum* q = m->body_quat + 4 * body;
  RigidTransform X;
  X.rotation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  X.translation = Eigen::Vector3d(p[0], p[1], p[2]);
  return X;
}

std::string Name(const mjModel* m, int type, int id) {
  const char* name = mj_id2name(m, type, id);
  if (name && *name) return name;
  return std::string(type == mjOBJ_BODY ? "body" : "joint") + std::to_string(id);
}

// Effort limit of the first actuator that drives joint j directly, or +inf.
double EffortLimit(const mjModel* m, int j) {
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != j) continue;
    const double gear = std::abs(m->actuator_gear[6 * a]);
    if (m->actuator_forcelimited[a])
      return std::max(std::abs(m->actuator_forcerange[2 * a]), std::abs(m->actuator_forcerange[2 * a + 1]));
    if (m->actuator_ctrllimited[a] && m->actuator_gaintype[a] == mjGAIN_FIXED &&
        m->actuator_biastype[a] == mjBIAS_NONE)
      return gear * std::max(std::abs(m->actuator_ctrlrange[2 * a]), std::abs(m->actuator_ctrlrange[2 * a + 1]));
  }
  return std::numeric_limits<double>::infinity();
}

// Velocity limit from a custom numeric "vmax_<joint>" (MJCF has no velocity limits), or +inf.
double VelocityLimit(const mjModel* m, const std::string& joint) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, ("vmax_" + joint).c_str());
  if (id < 0 || m->numeric_size[id] < 1) return std::numeric_limits<double>::infinity();
  const double v = m->numeric_data[m->numeric_adr[id]];
  return std::isfinite(v) && v > 0 ? v : std::numeric_limits<double>::infinity();
}

// The body's mass properties in its frame: MuJoCo keeps the principal moments (body_inertia) in
// the inertial frame (body_ipos, body_iquat).
LinkInertia BodyInertia(const mjModel* m, int b) {
  LinkInertia in;
  in.mass = m->body_mass[b];
  in.com_L = Eigen::Vector3d(m->body_ipos[3 * b], m->body_ipos[3 * b + 1], m->body_ipos[3 * b + 2]);
  const mjtNum* iq = m->body_iquat + 4 * b;
  const Eigen::Matrix3d R = Eigen::Quaterniond(iq[0], iq[1], iq[2], iq[3]).normalized().toRotationMatrix();
  const Eigen::Vector3d principal(m->body_inertia[3 * b], m->body_inertia[3 * b + 1], m->body_inertia[3 * b + 2]);
  in.inertia_Cm_L = R * principal.asDiagonal() * R.transpose();
  in.inertia_Cm_L = 0.5 * (in.inertia_Cm_L + in.inertia_Cm_L.transpose()).eval();
  return in;
}

}  // namespace

MujocoKinematics KinematicModelFromMujoco(const mjModel* m, std::string_view root_body) {
  MujocoKinematics out;
  int root = 0;
  if (!root_body.empty()) {
    root = mj_name2id(m, mjOBJ_BODY, std::string(root_body).c_str());
    if (root < 0) throw std::invalid_argument("no body named '" + std::string(root_body) + "' in the MuJoCo model");
  }
  KinematicModelBuilder builder;
  builder.AddLink("world");
  std::vector<std::string> link_of_body(m->nbody);  // empty = not included
  link_of_body[0] = "world";
  std::vector<int> q_joint;  // MuJoCo joint id per added movable joint, in add order
  // Bodies are stored parents-first in MuJoCo, so one forward pass visits the tree in order.
  for (int b = 1; b < m->nbody; ++b) {
    const int parent = m->body_parentid[b];
    bool in_subtree = (b == root) || (root == 0);
    if (!in_subtree) {
      for (int a = parent; a > 0; a = m->body_parentid[a])
        if (a == root) in_subtree = true;
    }
    if (!in_subtree || (b != root && link_of_body[parent].empty())) continue;
    bool unsupported = false;
    for (int k = 0; k < m->body_jntnum[b]; ++k) {
      const int type = m->jnt_type[m->body_jntadr[b] + k];
      if (type == mjJNT_FREE || type == mjJNT_BALL) unsupported = true;
    }
    const std::string body_name = Name(m, mjOBJ_BODY, b);
    if (unsupported) {
      out.warnings.push_back("body '" + body_name + "' has a free or ball joint: skipped with its subtree");
      continue;
    }
    std::string parent_link = (b == root && parent != 0) ? "world" : link_of_body[parent];
    RigidTransform X_PB = BodyOffset(m, b);
    if (b == root && parent != 0) {
      // The subtree root hangs from bodies we leave out: attach it to the world through their
      // offsets (exact when those bodies have no joints, as for a robot placed in a world).
      for (int a = parent; a > 0; a = m->body_parentid[a]) X_PB = BodyOffset(m, a) * X_PB;
    }
    const int njnt = m->body_jntnum[b];
    if (njnt == 0) {
      builder.SetLinkInertia(builder.AddLink(body_name), BodyInertia(m, b));
      Joint fixed;
      fixed.name = body_name + "_fixed";
      fixed.type = JointType::kFixed;
      fixed.X_PJ = X_PB;
      builder.AddJoint(fixed, parent_link, body_name);
    }
    for (int k = 0; k < njnt; ++k) {
      const int j = m->body_jntadr[b] + k;
      const std::string link_name = (k == njnt - 1) ? body_name : body_name + ":" + Name(m, mjOBJ_JOINT, j);
      const int link = builder.AddLink(link_name);
      if (k == njnt - 1) builder.SetLinkInertia(link, BodyInertia(m, b));
      const Eigen::Vector3d anchor(m->jnt_pos[3 * j], m->jnt_pos[3 * j + 1], m->jnt_pos[3 * j + 2]);
      Joint joint;
      joint.name = Name(m, mjOBJ_JOINT, j);
      joint.axis_J = Eigen::Vector3d(m->jnt_axis[3 * j], m->jnt_axis[3 * j + 1], m->jnt_axis[3 * j + 2]);
      const double q0 = m->qpos0[m->jnt_qposadr[j]];
      RigidTransform anchor_in;
      anchor_in.translation = anchor;
      joint.X_PJ = (k == 0 ? X_PB : RigidTransform::Identity()) * anchor_in;
      RigidTransform reference;  // motion by (q − qpos0) = M(q) · M(−qpos0)
      if (m->jnt_type[j] == mjJNT_HINGE) {
        joint.type = m->jnt_limited[j] ? JointType::kRevolute : JointType::kContinuous;
        reference.rotation = RotationAboutAxis(joint.axis_J.normalized(), -q0);
      } else {
        joint.type = JointType::kPrismatic;
        reference.translation = -q0 * joint.axis_J.normalized();
      }
      RigidTransform anchor_out;
      anchor_out.translation = -anchor;
      joint.X_JC = reference * anchor_out;
      if (m->jnt_limited[j]) {
        joint.limits.lower = m->jnt_range[2 * j];
        joint.limits.upper = m->jnt_range[2 * j + 1];
      }
      joint.limits.effort = EffortLimit(m, j);
      joint.limits.velocity = VelocityLimit(m, joint.name);
      joint.armature = m->dof_armature[m->jnt_dofadr[j]];
      builder.AddJoint(std::move(joint), parent_link, link_name);
      q_joint.push_back(j);
      parent_link = link_name;
    }
    link_of_body[b] = body_name;
  }
  out.model = std::move(builder).Build();
  // The builder numbers q in add order, which is the order of q_joint.
  out.mujoco_joint = q_joint;
  return out;
}

void ReadConfiguration(const mjModel* m, const mjData* d, const MujocoKinematics& kinematics,
                       Eigen::Ref<Eigen::VectorXd> q) {
  for (std::size_t i = 0; i < kinematics.mujoco_joint.size(); ++i)
    q[static_cast<Eigen::Index>(i)] = d->qpos[m->jnt_qposadr[kinematics.mujoco_joint[i]]];
}

}  // namespace marionette
