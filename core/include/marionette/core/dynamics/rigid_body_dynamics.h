#pragma once
// Rigid-body dynamics of a KinematicModel, Pinocchio-style: free functions over the model and a
// DynamicsData that holds every per-configuration quantity, allocated once per model.
//
//   M(q) q̈ + C(q, q̇) q̇ + g(q) = τ + τ_ext
//
// - InverseDynamics (recursive Newton–Euler): τ = M q̈ + C q̇ + g.
// - MassMatrix (composite rigid body algorithm): M, symmetric positive definite.
// - NonlinearEffects: C q̇ + g;  GravityTorques: g.
// - GeneralizedMomentum: p = M q̇ and Cᵀ q̇, what a momentum observer integrates
//   (ṗ = τ + τ_ext + Cᵀq̇ − g). Cᵀq̇ is exact, from the subtrees' spatial momenta: with C chosen
//   so that Ṁ − 2C is skew (Christoffel), (Cᵀq̇)_i = Ṡ_iᵀ h_i, h_i the momentum of the subtree
//   moved by joint i, Ṡ_i = v_i × S_i.
//
// Conventions
// - Results are in the root frame R (the root link's frame, fixed in an inertial frame).
//   Spatial velocities are [ω; v_o] with v_o the velocity of the body point at the frame's
//   origin, spatial forces [n_o; f]. InverseDynamics and NonlinearEffects run the classical
//   Newton–Euler recursion over one body per movable joint (rigidly attached links folded in,
//   each body in its joint's frame); MassMatrix, GravityTorques and GeneralizedMomentum run in R. A floating base is a chain of joints
//   from the root (MJCF slides and hinges, or a planar base x, y, yaw) like every other joint.
// - `gravity_R`: the gravitational acceleration in R (default (0, 0, −9.81)).
// - Joint armature (Joint::armature) adds armature_i · q̈_i to τ_i and armature_i to M_ii, as in
//   MuJoCo; joint friction and damping are not part of the model.
// - Link masses, centres of mass and inertias come from Link::inertia (URDF <inertial>, MJCF
//   body inertials); KinematicModel::CheckDynamics says whether every joint moves some mass.
//
// None of these functions allocate or throw once DynamicsData exists; sizes are checked with
// assertions (q, q̇, q̈, τ: num_q; M: num_q × num_q).

#include <vector>

#include <Eigen/Core>

#include "marionette/core/kinematics/forward_kinematics.h"
#include "marionette/core/kinematics/kinematic_model.h"

namespace marionette {

inline const Eigen::Vector3d kStandardGravity(0.0, 0.0, -9.81);

// A spatial motion or force vector in the root frame: angular part first.
struct SpatialVector {
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();
};

// A link's spatial inertia about the root origin, in compact form: mass m, first moment
// h = m·c (c: centre of mass in R), rotational inertia about R's origin.
struct SpatialInertia {
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotational = Eigen::Matrix3d::Zero();
};

// A moving body: the child link of one movable joint with every link rigidly attached below
// it, in the joint's frame after its motion (constants built from the model).
struct DynamicsBody {
  int q_index = -1;
  int parent = -1;  // parent body (index into DynamicsData::bodies), -1: the root
  bool prismatic = false;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the body frame
  int aligned_axis = -1;                             // Joint::aligned_axis
  RigidTransform X_parent_joint;  // the joint frame at q = 0 in the parent body's frame (or R)
  double armature = 0.0;
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();             // in the body frame
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();     // about the centre of mass
};

// Per-cycle state of a moving body in its own frame: pose in the parent, ω, α, the classical
// acceleration of its origin, and (backward pass) the force and moment its subtree needs.
struct DynamicsBodyState {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega = Eigen::Vector3d::Zero(), alpha = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
};

struct DynamicsData {
  explicit DynamicsData(const KinematicModel& model);

  KinematicData kinematics;                // link poses, joint axes (ForwardKinematics)
  std::vector<SpatialVector> joint_motion;  // S_j per joint (zero for fixed joints), in R
  std::vector<SpatialInertia> composite;    // per link, about R's origin: the link and everything below it (MassMatrix)
  std::vector<SpatialVector> velocity;      // per link, in R (GeneralizedMomentum)
  std::vector<SpatialVector> momentum;      // per link, in R: the subtree's spatial momentum
  std::vector<int> parent_movable;          // per movable joint (q order): nearest movable ancestor's q index, or -1
  std::vector<SpatialInertia> inertia_L;    // per link, constant: about the link origin, in the link frame
  // Newton–Euler over the moving bodies (InverseDynamics, NonlinearEffects).
  std::vector<DynamicsBody> bodies;  // constant, parents first
  std::vector<DynamicsBodyState> body_state;
};

// τ = M(q) q̈ + C(q, q̇) q̇ + g(q) (recursive Newton–Euler).
void InverseDynamics(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& a,
                     const Eigen::Vector3d& gravity_R, DynamicsData* data, Eigen::Ref<Eigen::VectorXd> tau);

// C(q, q̇) q̇ + g(q).
void NonlinearEffects(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Vector3d& gravity_R,
                      DynamicsData* data, Eigen::Ref<Eigen::VectorXd> tau);

// g(q): the torques that hold the robot still against gravity.
void GravityTorques(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Vector3d& gravity_R, DynamicsData* data, Eigen::Ref<Eigen::VectorXd> tau);

// M(q), full (both triangles filled), armature on the diagonal (composite rigid body algorithm).
void MassMatrix(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q, DynamicsData* data,
                Eigen::Ref<Eigen::MatrixXd> M);

// p = M(q) q̇ and Cᵀ(q, q̇) q̇ (see the top of this file), in one O(n) pass.
void GeneralizedMomentum(const KinematicModel& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& v, DynamicsData* data,
                         Eigen::Ref<Eigen::VectorXd> p, Eigen::Ref<Eigen::VectorXd> coriolis_transpose_v);

}  // namespace marionette
