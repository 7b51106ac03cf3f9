#include "marionette/core/dynamics/rigid_body_dynamics.h"

#include <cassert>

namespace marionette {
namespace {

// Spatial algebra in the root frame (Featherstone's, with angular parts first).

// (ω1, v1) ×m (ω2, v2) = (ω1 × ω2, ω1 × v2 + v1 × ω2).
SpatialVector CrossMotion(const SpatialVector& a, const SpatialVector& b) {
  return {a.angular.cross(b.angular), a.angular.cross(b.linear) + a.linear.cross(b.angular)};
}

// (ω, v) ×f (n, f) = (ω × n + v × f, ω × f).
SpatialVector CrossForce(const SpatialVector& m, const SpatialVector& f) {
  return {m.angular.cross(f.angular) + m.linear.cross(f.linear), m.angular.cross(f.linear)};
}

// I · (ω, v) = (Ī ω + h × v, m v − h × ω).
SpatialVector Apply(const SpatialInertia& I, const SpatialVector& m) {
  return {I.rotational * m.angular + I.first_moment.cross(m.linear),
          I.mass * m.linear - I.first_moment.cross(m.angular)};
}

double Dot(const SpatialVector& motion, const SpatialVector& force) {
  return motion.angular.dot(force.angular) + motion.linear.dot(force.linear);
}

void AddTo(const SpatialInertia& from, SpatialInertia* to) {
  to->mass += from.mass;
  to->first_moment += from.first_moment;
  to->rotational += from.rotational;
}

void AddTo(const SpatialVector& from, SpatialVector* to) {
  to->angular += from.angular;
  to->linear += from.linear;
}

// Forward kinematics, each joint's motion subspace and each link's inertia, all in R.
void UpdateGeometry(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q, DynamicsData* data) {
  ForwardKinematics(model, q, &data->kinematics);
  const std::vector<Joint>& joints = model.joints();
  for (int j = 0; j < model.num_joints(); ++j) {
    SpatialVector& S = data->joint_motion[j];
    const Eigen::Vector3d& axis = data->kinematics.joint_axis_R[j];
    switch (joints[j].type) {
      case JointType::kFixed:
        break;
      case JointType::kRevolute:
      case JointType::kContinuous:
        // Rotation about the axis through the joint origin o_j: the point at R's origin moves
        // with ω × (0 − o_j) = o_j × ω.
        S.angular = axis;
        S.linear = data->kinematics.joint_origin_R[j].cross(axis);
        break;
      case JointType::kPrismatic:
        S.angular.setZero();
        S.linear = axis;
        break;
    }
  }
  const std::vector<Link>& links = model.links();
  for (int l = 0; l < model.num_links(); ++l) {
    const LinkInertia& body = links[l].inertia;
    SpatialInertia& I = data->inertia[l];
    if (body.mass == 0.0 && !links[l].has_inertia) {
      I = SpatialInertia{};
      continue;
    }
    const RigidTransform& X_RL = data->kinematics.X_RL[l];
    const Eigen::Vector3d c = X_RL * body.com_L;
    I.mass = body.mass;
    I.first_moment = body.mass * c;
    // Parallel axis: about R's origin, Ī = R I_cm Rᵀ + m (|c|² 1 − c cᵀ).
    I.rotational.noalias() = X_RL.rotation * body.inertia_Cm_L * X_RL.rotation.transpose();
    I.rotational.diagonal().array() += body.mass * c.squaredNorm();
    I.rotational.noalias() -= body.mass * c * c.transpose();
  }
}

// The Newton–Euler passes after UpdateGeometry. kVelocity: q̇ terms present; kAcceleration: q̈.
template <bool kVelocity, bool kAcceleration>
void NewtonEuler(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& v,
                 const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Vector3d& gravity_R, DynamicsData* data,
                 Eigen::Ref<Eigen::VectorXd> tau) {
  const std::vector<Joint>& joints = model.joints();
  const int root = model.root_link();
  data->velocity[root] = SpatialVector{};
  // Gravity as an upward acceleration of the base: every body then "falls" against it.
  data->acceleration[root] = SpatialVector{Eigen::Vector3d::Zero(), -gravity_R};
  data->force[root] = SpatialVector{};
  for (int j : model.topological_joints()) {
    const Joint& joint = joints[j];
    const int p = joint.parent_link, c = joint.child_link;
    SpatialVector& vel = data->velocity[c];
    SpatialVector& acc = data->acceleration[c];
    vel = data->velocity[p];
    acc = data->acceleration[p];
    if (joint.is_movable()) {
      const SpatialVector& S = data->joint_motion[j];
      if constexpr (kVelocity) {
        const double qd = v[joint.q_index];
        vel.angular += S.angular * qd;
        vel.linear += S.linear * qd;
        const SpatialVector dS = CrossMotion(vel, S);  // Ṡ q̇
        acc.angular += dS.angular * qd;
        acc.linear += dS.linear * qd;
      }
      if constexpr (kAcceleration) {
        const double qdd = a[joint.q_index];
        acc.angular += S.angular * qdd;
        acc.linear += S.linear * qdd;
      }
    }
    const SpatialInertia& I = data->inertia[c];
    SpatialVector& f = data->force[c];
    f = Apply(I, acc);
    if constexpr (kVelocity) AddTo(CrossForce(vel, Apply(I, vel)), &f);
  }
  const std::vector<int>& order = model.topological_joints();
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const Joint& joint = joints[*it];
    const SpatialVector& f = data->force[joint.child_link];
    if (joint.is_movable()) {
      double t = Dot(data->joint_motion[*it], f);
      if constexpr (kAcceleration) t += joint.armature * a[joint.q_index];
      tau[joint.q_index] = t;
    }
    AddTo(f, &data->force[joint.parent_link]);
  }
}

}  // namespace

DynamicsData::DynamicsData(const KinematicModel& model)
    : kinematics(model),
      joint_motion(model.num_joints()),
      inertia(model.num_links()),
      composite(model.num_links()),
      velocity(model.num_links()),
      acceleration(model.num_links()),
      force(model.num_links()),
      momentum(model.num_links()),
      parent_movable(model.num_q(), -1) {
  for (int qi = 0; qi < model.num_q(); ++qi) {
    int link = model.joint(model.movable_joints()[qi]).parent_link;
    while (link >= 0 && model.link(link).parent_joint >= 0) {
      const Joint& up = model.joint(model.link(link).parent_joint);
      if (up.is_movable()) {
        parent_movable[qi] = up.q_index;
        break;
      }
      link = up.parent_link;
    }
  }
}

void InverseDynamics(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& a,
                     const Eigen::Vector3d& gravity_R, DynamicsData* data, Eigen::Ref<Eigen::VectorXd> tau) {
  assert(q.size() == model.num_q() && v.size() == model.num_q() && a.size() == model.num_q() &&
         tau.size() == model.num_q());
  UpdateGeometry(model, q, data);
  NewtonEuler<true, true>(model, v, a, gravity_R, data, tau);
}

void NonlinearEffects(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Vector3d& gravity_R,
                      DynamicsData* data, Eigen::Ref<Eigen::VectorXd> tau) {
  assert(q.size() == model.num_q() && v.size() == model.num_q() && tau.size() == model.num_q());
  UpdateGeometry(model, q, data);
  NewtonEuler<true, false>(model, v, v, gravity_R, data, tau);
}

void GravityTorques(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Vector3d& gravity_R, DynamicsData* data, Eigen::Ref<Eigen::VectorXd> tau) {
  assert(q.size() == model.num_q() && tau.size() == model.num_q());
  UpdateGeometry(model, q, data);
  NewtonEuler<false, false>(model, q, q, gravity_R, data, tau);
}

void MassMatrix(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q, DynamicsData* data,
                Eigen::Ref<Eigen::MatrixXd> M) {
  assert(q.size() == model.num_q() && M.rows() == model.num_q() && M.cols() == model.num_q());
  UpdateGeometry(model, q, data);
  const std::vector<Joint>& joints = model.joints();
  for (int l = 0; l < model.num_links(); ++l) data->composite[l] = data->inertia[l];
  const std::vector<int>& order = model.topological_joints();
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    AddTo(data->composite[joints[*it].child_link], &data->composite[joints[*it].parent_link]);
  M.setZero();
  const std::vector<int>& movable = model.movable_joints();
  for (int i = 0; i < model.num_q(); ++i) {
    const int j = movable[i];
    // The force that accelerating joint i alone needs from the subtree it moves; every joint
    // above it feels it through its own motion subspace (all in R, so no transforms).
    const SpatialVector F = Apply(data->composite[joints[j].child_link], data->joint_motion[j]);
    M(i, i) = Dot(data->joint_motion[j], F) + joints[j].armature;
    for (int k = data->parent_movable[i]; k >= 0; k = data->parent_movable[k]) {
      const double m_ik = Dot(data->joint_motion[movable[k]], F);
      M(i, k) = m_ik;
      M(k, i) = m_ik;
    }
  }
}

void GeneralizedMomentum(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& v, DynamicsData* data,
                         Eigen::Ref<Eigen::VectorXd> p, Eigen::Ref<Eigen::VectorXd> coriolis_transpose_v) {
  assert(q.size() == model.num_q() && v.size() == model.num_q() && p.size() == model.num_q() &&
         coriolis_transpose_v.size() == model.num_q());
  UpdateGeometry(model, q, data);
  const std::vector<Joint>& joints = model.joints();
  const int root = model.root_link();
  data->velocity[root] = SpatialVector{};
  data->momentum[root] = SpatialVector{};
  for (int j : model.topological_joints()) {
    const Joint& joint = joints[j];
    SpatialVector& vel = data->velocity[joint.child_link];
    vel = data->velocity[joint.parent_link];
    if (joint.is_movable()) {
      const double qd = v[joint.q_index];
      vel.angular += data->joint_motion[j].angular * qd;
      vel.linear += data->joint_motion[j].linear * qd;
    }
    data->momentum[joint.child_link] = Apply(data->inertia[joint.child_link], vel);
  }
  const std::vector<int>& order = model.topological_joints();
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const Joint& joint = joints[*it];
    const SpatialVector& h = data->momentum[joint.child_link];
    if (joint.is_movable()) {
      const SpatialVector& S = data->joint_motion[*it];
      p[joint.q_index] = Dot(S, h) + joint.armature * v[joint.q_index];
      coriolis_transpose_v[joint.q_index] = Dot(CrossMotion(data->velocity[joint.child_link], S), h);
    }
    AddTo(h, &data->momentum[joint.parent_link]);
  }
}

}  // namespace marionette
