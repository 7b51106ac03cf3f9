#include "marionette/core/dynamics/rigid_body_dynamics.h"

#include "marionette/core/kinematics/axis_rotation.h"

#include <cassert>
#include <cmath>

namespace marionette {
namespace {

// Spatial algebra in the root frame (Featherstone's, with angular parts first).

// (ω1, v1) ×m (ω2, v2) = (ω1 × ω2, ω1 × v2 + v1 × ω2).
SpatialVector CrossMotion(const SpatialVector& a, const SpatialVector& b) {
  return {a.angular.cross(b.angular), a.angular.cross(b.linear) + a.linear.cross(b.angular)};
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
// the other way (GeneralizedMomentum: a link's momentum from its constant inertia in L).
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

// Each link's inertia about R's origin, in R, into `composite` (the CRBA then adds the subtrees).
void UpdateRootInertias(const KinematicModel& model, DynamicsData* data) {
  const std::vector<Link>& links = model.links();
  for (int l = 0; l < model.num_links(); ++l) {
    const LinkInertia& body = links[l].inertia;
    SpatialInertia& I = data->composite[l];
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

// Recursive Newton–Euler in its classical form (Luh, Walker and Paul) over the moving bodies: one
// per movable joint, in the joint's frame, with every link rigidly attached below it folded in at
// construction. Each body tracks ω, α and the classical acceleration of its origin a_o (gravity as
// an upward acceleration of the root); linear velocities are never needed. kVelocity: q̇ terms;
// kAcceleration: q̈ terms.
template <bool kVelocity, bool kAcceleration>
void BodyNewtonEuler(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v,
                     const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Vector3d& gravity_R, DynamicsData* data,
                     Eigen::Ref<Eigen::VectorXd> tau) {
  const std::vector<DynamicsBody>& bodies = data->bodies;
  std::vector<DynamicsBodyState>& state = data->body_state;
  const int n = static_cast<int>(bodies.size());
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero(), root_acceleration = -gravity_R;
  for (int i = 0; i < n; ++i) {
    const DynamicsBody& b = bodies[i];
    DynamicsBodyState& s = state[i];
    const double qi = q[b.q_index];
    // Pose in the parent body: R = R0 · Rot(axis, q) (revolute) or a translation along the axis.
    const Eigen::Matrix3d& R0 = b.X_parent_joint.rotation;
    if (b.prismatic) {
      s.R = R0;
      s.p = b.X_parent_joint.translation + R0 * (b.axis * qi);
    } else {
      if (b.aligned_axis >= 0) {
        RotateAboutAlignedAxis(R0, b.aligned_axis, b.axis[b.aligned_axis] * qi, &s.R);
      } else {
        s.R.noalias() = R0 * RotationAboutAxis(b.axis, qi);
      }
      s.p = b.X_parent_joint.translation;
    }
    const bool at_root = b.parent < 0;
    const Eigen::Vector3d& w_p = at_root ? zero : state[b.parent].omega;
    const Eigen::Vector3d& dw_p = at_root ? zero : state[b.parent].alpha;
    const Eigen::Vector3d& a_p = at_root ? root_acceleration : state[b.parent].acceleration;
    // a_o = Rᵀ (a_o,parent + α_p × p + ω_p × (ω_p × p)), then the joint's own terms.
    Eigen::Vector3d a_origin = a_p + dw_p.cross(s.p);
    if constexpr (kVelocity) a_origin += w_p.cross(w_p.cross(s.p));
    s.acceleration.noalias() = s.R.transpose() * a_origin;
    s.alpha.noalias() = s.R.transpose() * dw_p;
    if constexpr (kVelocity) {
      s.omega.noalias() = s.R.transpose() * w_p;
      const double qd = v[b.q_index];
      if (b.prismatic) {
        s.acceleration += 2.0 * qd * s.omega.cross(b.axis);
      } else {
        s.alpha += qd * s.omega.cross(b.axis);
        s.omega += qd * b.axis;
      }
    } else {
      s.omega.setZero();
    }
    if constexpr (kAcceleration) {
      const double qdd = a[b.q_index];
      if (b.prismatic) {
        s.acceleration += qdd * b.axis;
      } else {
        s.alpha += qdd * b.axis;
      }
    }
    // The body's own force and moment about its origin: F = m a_c, n = I_c α + ω × I_c ω + c × F.
    Eigen::Vector3d a_com = s.acceleration + s.alpha.cross(b.com);
    if constexpr (kVelocity) a_com += s.omega.cross(s.omega.cross(b.com));
    s.force = b.mass * a_com;
    s.moment.noalias() = b.inertia_com * s.alpha;
    if constexpr (kVelocity) s.moment += s.omega.cross(b.inertia_com * s.omega);
    s.moment += b.com.cross(s.force);
  }
  for (int i = n - 1; i >= 0; --i) {
    const DynamicsBody& b = bodies[i];
    const DynamicsBodyState& s = state[i];  // force and moment now include every child's
    double t = b.prismatic ? b.axis.dot(s.force) : b.axis.dot(s.moment);
    if constexpr (kAcceleration) t += b.armature * a[b.q_index];
    tau[b.q_index] = t;
    if (b.parent < 0) continue;
    DynamicsBodyState& parent = state[b.parent];
    const Eigen::Vector3d f = s.R * s.force;
    parent.force += f;
    parent.moment.noalias() += s.R * s.moment;
    parent.moment += s.p.cross(f);
  }
}

// The moving bodies of `model` (see BodyNewtonEuler): one per movable joint, parents first.
void BuildBodies(const KinematicModel& model, std::vector<DynamicsBody>* bodies) {
  const std::vector<Joint>& joints = model.joints();
  // For each link: the body it moves with (-1: fixed to the root) and its pose in that body's
  // frame (the joint frame after M(q)).
  std::vector<int> body_of_link(model.num_links(), -1);
  std::vector<RigidTransform> X_BL(model.num_links());  // link in its body's frame (or in R)
  for (int j : model.topological_joints()) {
    const Joint& joint = joints[j];
    const int p = joint.parent_link, c = joint.child_link;
    if (!joint.is_movable()) {
      body_of_link[c] = body_of_link[p];
      X_BL[c] = X_BL[p] * joint.X_PJ * joint.X_JC;
      continue;
    }
    DynamicsBody b;
    b.q_index = joint.q_index;
    b.parent = body_of_link[p];
    b.prismatic = joint.type == JointType::kPrismatic;
    b.axis = joint.axis_J;
    b.aligned_axis = joint.aligned_axis;
    b.X_parent_joint = X_BL[p] * joint.X_PJ;
    b.armature = joint.armature;
    body_of_link[c] = static_cast<int>(bodies->size());
    X_BL[c] = joint.X_JC;
    bodies->push_back(b);
  }
  // Fold every link's mass into its body: mass, centre of mass and inertia about it, in the
  // body frame.
  std::vector<Eigen::Vector3d> first_moment(bodies->size(), Eigen::Vector3d::Zero());
  for (int l = 0; l < model.num_links(); ++l) {
    const int i = body_of_link[l];
    if (i < 0) continue;
    const LinkInertia& in = model.link(l).inertia;
    (*bodies)[i].mass += in.mass;
    first_moment[i] += in.mass * (X_BL[l] * in.com_L);
  }
  for (std::size_t i = 0; i < bodies->size(); ++i)
    if ((*bodies)[i].mass > 0.0) (*bodies)[i].com = first_moment[i] / (*bodies)[i].mass;
  for (int l = 0; l < model.num_links(); ++l) {
    const int i = body_of_link[l];
    if (i < 0) continue;
    const LinkInertia& in = model.link(l).inertia;
    DynamicsBody& b = (*bodies)[i];
    const Eigen::Vector3d d = X_BL[l] * in.com_L - b.com;
    b.inertia_com += X_BL[l].rotation * in.inertia_Cm_L * X_BL[l].rotation.transpose();
    b.inertia_com.diagonal().array() += in.mass * d.squaredNorm();
    b.inertia_com -= in.mass * d * d.transpose();
  }
}

}  // namespace

DynamicsData::DynamicsData(const KinematicModel& model)
    : kinematics(model),
      joint_motion(model.num_joints()),
      composite(model.num_links()),
      velocity(model.num_links()),
      momentum(model.num_links()),
      parent_movable(model.num_q(), -1),
      inertia_L(model.num_links()) {
  BuildBodies(model, &bodies);
  body_state.resize(bodies.size());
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
  (void)model;  // sizes only (the bodies were built from it)
  BodyNewtonEuler<true, true>(q, v, a, gravity_R, data, tau);
}

void NonlinearEffects(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Vector3d& gravity_R,
                      DynamicsData* data, Eigen::Ref<Eigen::VectorXd> tau) {
  assert(q.size() == model.num_q() && v.size() == model.num_q() && tau.size() == model.num_q());
  (void)model;
  BodyNewtonEuler<true, false>(q, v, v, gravity_R, data, tau);
}

void GravityTorques(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Vector3d& gravity_R, DynamicsData* data, Eigen::Ref<Eigen::VectorXd> tau) {
  assert(q.size() == model.num_q() && tau.size() == model.num_q());
  (void)model;
  BodyNewtonEuler<false, false>(q, q, q, gravity_R, data, tau);
}

void MassMatrix(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q, DynamicsData* data,
                Eigen::Ref<Eigen::MatrixXd> M) {
  assert(q.size() == model.num_q() && M.rows() == model.num_q() && M.cols() == model.num_q());
  UpdateMotion(model, q, data);
  UpdateRootInertias(model, data);
  const std::vector<Joint>& joints = model.joints();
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
