#pragma once
// External joint torques and contact forces from joint torque sensing, without force sensors.
//
// MomentumObserver: the generalised-momentum residual (De Luca and Mattone 2003; Haddadin et al.
// 2017). With p = M(q) q̇ and ṗ = τ + Cᵀ(q, q̇) q̇ − g(q) + τ_ext,
//   r(t) = K_O ( p(t) − p(0) − ∫₀ᵗ (τ + Cᵀq̇ − g + r) ds ),
// so ṙ = K_O (τ_ext − r): each residual is τ_ext filtered by a first-order lag with bandwidth
// K_O (rad/s), with no joint accelerations needed. τ is what joint torque sensors between the
// gearbox and the link read (RobotIo's measured τ), so the rotor inertia (armature) is left out of
// p by default. Rows of joints without a sensor (pass τ = 0) are meaningless and are ignored by
// ContactForceEstimator when it is not given them.
//
// ContactForceEstimator: the forces at given points on given links (e.g. both end-effectors) that
// best explain a residual over chosen joint rows, r_rows ≈ Σ_c J_c,rowsᵀ F_c (damped least
// squares, F in the root frame).
//
// Model, data and sizes are fixed at construction (which validates them and throws
// std::invalid_argument); Update and Estimate neither allocate nor throw.

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "marionette/core/dynamics/rigid_body_dynamics.h"

namespace marionette {

struct MomentumObserverParams {
  double gain = 60.0;                           // K_O, 1/s (the estimate's bandwidth)
  Eigen::Vector3d gravity_R = kStandardGravity;
  bool include_armature = false;                // τ measured on the motor side: true
};

class MomentumObserver {
 public:
  MomentumObserver(const KinematicModel& model, const MomentumObserverParams& params);

  // Starts (or restarts) at this state with a zero residual.
  void Reset(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v);
  // One step of length dt (s) with the measured joint torques τ.
  void Update(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v,
              const Eigen::Ref<const Eigen::VectorXd>& tau, double dt);

  const Eigen::VectorXd& residual() const { return r_; }  // ≈ τ_ext, filtered (num_q)
  // The residual less the one at the last Tare(): removes what a constant sensor bias (or a
  // known load) adds. Call Tare() while nothing touches the robot.
  void Tare() { tare_ = r_; }
  const Eigen::VectorXd& external_torque() {
    external_ = r_ - tare_;
    return external_;
  }
  bool started() const { return started_; }
  const KinematicModel& model() const { return model_; }
  const MomentumObserverParams& params() const { return params_; }

 private:
  void Momentum(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v);

  const KinematicModel& model_;
  MomentumObserverParams params_;
  DynamicsData data_;
  Eigen::VectorXd p_, ctv_, g_, integral_, r_, armature_, tare_, external_;
  bool started_ = false;
};

// A point fixed on a link where an external force (with_moment: a wrench, i.e. a contact
// anywhere on that link, reduced to the point) may act.
struct ContactPoint {
  int link = -1;
  Eigen::Vector3d p_LP = Eigen::Vector3d::Zero();
  bool with_moment = false;
};

// Force and moment (about the contact point), root frame.
struct ContactWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // N·m (zero without with_moment)
};

class ContactForceEstimator {
 public:
  // `rows`: the q indices whose residuals are used (joints with torque sensors between the root
  // and the contacts); `damping`: Tikhonov term (N² scale) for poorly observable directions.
  ContactForceEstimator(const KinematicModel& model, std::vector<ContactPoint> contacts, std::vector<int> rows,
                        double damping = 1e-6);

  // Forces (root frame, N) at the contacts, in the order given, from the residual at the
  // configuration in `kinematics` (ForwardKinematics done).
  void Estimate(const KinematicData& kinematics, const Eigen::Ref<const Eigen::VectorXd>& residual,
                std::vector<ContactWrench>* wrenches);

 private:
  const KinematicModel& model_;
  std::vector<ContactPoint> contacts_;
  std::vector<int> rows_;
  double damping_;
  std::vector<int> offset_;               // first unknown of each contact
  Eigen::MatrixXd J_point_, A_, normal_;  // 6 x num_q, rows x unknowns, unknowns²
  Eigen::VectorXd b_, rhs_, x_;
  Eigen::LDLT<Eigen::MatrixXd> solver_;
};

}  // namespace marionette
