#include "marionette/core/dynamics/rigid_body_dynamics.h"

#include <cassert>
#include <cmath>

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

// A motion vector in R (about R's origin) seen in link frame L (about L's origin), and a force
// the other way: the links' inertias stay constant in their own frames, so the Newton–Euler
// products cost two rotations each instead of rotating every inertia into R.
SpatialVector MotionToLink(const RigidTransform& X_RL, const SpatialVector& m) {
  return {X_RL.rotation.transpose() * m.angular,
          X_RL.rotation.transpose() * (m.linear + m.angular.cross(X_RL.translation))};
}
SpatialVector ForceToRoot(const RigidTransform& X_RL, const SpatialVector& f_L) {
  const Eigen::Vector3d f = X_RL.rotation * f_L.linear;
  return {X_RL.rotation * f_L.angular + X_RL.translation.cross(f), f};
}

// Forward kinematics and each joint's motion subspace in R.
void UpdateMotion(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q, DynamicsData* data) {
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
}

// Each link's inertia about R's origin, in R (for the composite inertias of the CRBA).
void UpdateRootInertias(const KinematicModel& model, DynamicsData* data) {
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

// Gravity alone, after UpdateMotion, in R: each link's force is I·(0, −g) = (g × h, −m g), which
// needs only its first moment h in R.
void GravityPass(const KinematicModel& model, const Eigen::Vector3d& gravity_R, DynamicsData* data,
                 Eigen::Ref<Eigen::VectorXd> tau) {
  const std::vector<Joint>& joints = model.joints();
  data->force[model.root_link()] = SpatialVector{};
  for (int j : model.topological_joints()) {
    const int c = joints[j].child_link;
    const SpatialInertia& I_L = data->inertia_L[c];
    const RigidTransform& X_RL = data->kinematics.X_RL[c];
    const Eigen::Vector3d h = I_L.mass * X_RL.translation + X_RL.rotation * I_L.first_moment;
    data->force[c] = {gravity_R.cross(h), -I_L.mass * gravity_R};  // h × (−g) = g × h
  }
  const std::vector<int>& order = model.topological_joints();
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const Joint& joint = joints[*it];
    const SpatialVector& f = data->force[joint.child_link];
    if (joint.is_movable()) tau[joint.q_index] = Dot(data->joint_motion[*it], f);
    AddTo(f, &data->force[joint.parent_link]);
  }
}

// The pose of each joint's child link in its parent link, X_PC(q) = X_PJ · M(q) · X_JC.
void ParentToChild(const Joint& joint, double q, RigidTransform* X_PC) {
  switch (joint.type) {
    case JointType::kFixed:
      *X_PC = joint.has_child_offset ? joint.X_PJ * joint.X_JC : joint.X_PJ;
      return;
    case JointType::kPrismatic:
      X_PC->rotation = joint.X_PJ.rotation;
      X_PC->translation = joint.X_PJ.translation + joint.X_PJ.rotation * (joint.axis_J * q);
      break;
    case JointType::kRevolute:
    case JointType::kContinuous:
      if (joint.aligned_axis >= 0) {
        const int k = joint.aligned_axis, k1 = (k + 1) % 3, k2 = (k + 2) % 3;
        const double angle = joint.axis_J[k] * q;
        const double c = std::cos(angle), s = std::sin(angle);
        const Eigen::Matrix3d& R = joint.X_PJ.rotation;
        X_PC->rotation.col(k) = R.col(k);
        X_PC->rotation.col(k1) = c * R.col(k1) + s * R.col(k2);
        X_PC->rotation.col(k2) = c * R.col(k2) - s * R.col(k1);
      } else {
        X_PC->rotation = joint.X_PJ.rotation * RotationAboutAxis(joint.axis_J, q);
      }
      X_PC->translation = joint.X_PJ.translation;
      break;
  }
  if (joint.has_child_offset) *X_PC = *X_PC * joint.X_JC;
}

// Recursive Newton–Euler in the links' own frames (Featherstone's form): each joint's motion
// subspace and each link's inertia are constants there, and one parent-to-child transform per
// joint replaces the root-frame kinematics. kVelocity: q̇ terms; kAcceleration: q̈ terms.
template <bool kVelocity, bool kAcceleration>
void LocalNewtonEuler(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& a,
                      const Eigen::Vector3d& gravity_R, DynamicsData* data, Eigen::Ref<Eigen::VectorXd> tau) {
  const std::vector<Joint>& joints = model.joints();
  const int root = model.root_link();
  data->velocity_L[root] = SpatialVector{};
  data->acceleration_L[root] = SpatialVector{Eigen::Vector3d::Zero(), -gravity_R};
  data->force_L[root] = SpatialVector{};
  for (int j : model.topological_joints()) {
    const Joint& joint = joints[j];
    const int p = joint.parent_link, c = joint.child_link;
    RigidTransform& X = data->X_PC[j];
    ParentToChild(joint, joint.is_movable() ? q[joint.q_index] : 0.0, &X);
    const Eigen::Matrix3d& R = X.rotation;
    SpatialVector& vel = data->velocity_L[c];
    SpatialVector& acc = data->acceleration_L[c];
    const SpatialVector& vel_p = data->velocity_L[p];
    const SpatialVector& acc_p = data->acceleration_L[p];
    // Motion vectors from P's origin to C's: ω_C = Rᵀ ω, v_C = Rᵀ (v + ω × p).
    if constexpr (kVelocity) {
      vel.angular.noalias() = R.transpose() * vel_p.angular;
      vel.linear.noalias() = R.transpose() * (vel_p.linear + vel_p.angular.cross(X.translation));
    }
    acc.angular.noalias() = R.transpose() * acc_p.angular;
    acc.linear.noalias() = R.transpose() * (acc_p.linear + acc_p.angular.cross(X.translation));
    if (joint.is_movable()) {
      const SpatialVector& S = data->joint_motion_C[j];
      if constexpr (kVelocity) {
        const double qd = v[joint.q_index];
        vel.angular += S.angular * qd;
        vel.linear += S.linear * qd;
        const SpatialVector dS = CrossMotion(vel, S);
        acc.angular += dS.angular * qd;
        acc.linear += dS.linear * qd;
      }
      if constexpr (kAcceleration) {
        const double qdd = a[joint.q_index];
        acc.angular += S.angular * qdd;
        acc.linear += S.linear * qdd;
      }
    }
    const SpatialInertia& I = data->inertia_L[c];
    SpatialVector& f = data->force_L[c];
    if (I.mass == 0.0) {
      f = SpatialVector{};
      continue;
    }
    f = Apply(I, acc);
    if constexpr (kVelocity) AddTo(CrossForce(vel, Apply(I, vel)), &f);
  }
  const std::vector<int>& order = model.topological_joints();
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const Joint& joint = joints[*it];
    const SpatialVector& f = data->force_L[joint.child_link];
    if (joint.is_movable()) {
      double t = Dot(data->joint_motion_C[*it], f);
      if constexpr (kAcceleration) t += joint.armature * a[joint.q_index];
      tau[joint.q_index] = t;
    }
    // Forces from C's origin to P's: f_P = R f, n_P = R n + p × f_P.
    const RigidTransform& X = data->X_PC[*it];
    SpatialVector& f_p = data->force_L[joint.parent_link];
    const Eigen::Vector3d linear = X.rotation * f.linear;
    f_p.linear += linear;
    f_p.angular.noalias() += X.rotation * f.angular;
    f_p.angular += X.translation.cross(linear);
  }
}

}  // namespace

DynamicsData::DynamicsData(const KinematicModel& model)
    : kinematics(model),
      joint_motion(model.num_joints()),
      inertia(model.num_links()),
      composite(model.num_links()),
      velocity(model.num_links()),
      force(model.num_links()),
      momentum(model.num_links()),
      parent_movable(model.num_q(), -1),
      inertia_L(model.num_links()),
      joint_motion_C(model.num_joints()),
      X_PC(model.num_joints()),
      velocity_L(model.num_links()),
      acceleration_L(model.num_links()),
      force_L(model.num_links()) {
  for (int j = 0; j < model.num_joints(); ++j) {
    // The joint's motion in its child frame C: a constant. The axis through the joint origin,
    // which sits at −R_JCᵀ p_JC in C.
    const Joint& joint = model.joint(j);
    const Eigen::Matrix3d R_CJ = joint.X_JC.rotation.transpose();
    const Eigen::Vector3d axis_C = R_CJ * joint.axis_J;
    const Eigen::Vector3d origin_C = -(R_CJ * joint.X_JC.translation);
    SpatialVector& S = joint_motion_C[j];
    if (joint.type == JointType::kRevolute || joint.type == JointType::kContinuous) {
      S.angular = axis_C;
      S.linear = origin_C.cross(axis_C);
    } else if (joint.type == JointType::kPrismatic) {
      S.linear = axis_C;
    }
  }
  for (int l = 0; l < model.num_links(); ++l) {
    // About the link origin, in L: Ī = I_cm + m (|c|² 1 − c cᵀ).
    const LinkInertia& body = model.link(l).inertia;
    SpatialInertia& I = inertia_L[l];
    I.mass = body.mass;
    I.first_moment = body.mass * body.com_L;
    I.rotational = body.inertia_Cm_L;
    I.rotational.diagonal().array() += body.mass * body.com_L.squaredNorm();
    I.rotational -= body.mass * body.com_L * body.com_L.transpose();
  }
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
  LocalNewtonEuler<true, true>(model, q, v, a, gravity_R, data, tau);
}

void NonlinearEffects(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Vector3d& gravity_R,
                      DynamicsData* data, Eigen::Ref<Eigen::VectorXd> tau) {
  assert(q.size() == model.num_q() && v.size() == model.num_q() && tau.size() == model.num_q());
  LocalNewtonEuler<true, false>(model, q, v, v, gravity_R, data, tau);
}

void GravityTorques(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Vector3d& gravity_R, DynamicsData* data, Eigen::Ref<Eigen::VectorXd> tau) {
  assert(q.size() == model.num_q() && tau.size() == model.num_q());
  UpdateMotion(model, q, data);
  GravityPass(model, gravity_R, data, tau);
}

void MassMatrix(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q, DynamicsData* data,
                Eigen::Ref<Eigen::MatrixXd> M) {
  assert(q.size() == model.num_q() && M.rows() == model.num_q() && M.cols() == model.num_q());
  UpdateMotion(model, q, data);
  UpdateRootInertias(model, data);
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
  UpdateMotion(model, q, data);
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
    const SpatialInertia& I_L = data->inertia_L[joint.child_link];
    const RigidTransform& X_RL = data->kinematics.X_RL[joint.child_link];
    data->momentum[joint.child_link] =
        I_L.mass == 0.0 ? SpatialVector{} : ForceToRoot(X_RL, Apply(I_L, MotionToLink(X_RL, vel)));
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
