#pragma once
// Joint mass-spring-damper admittance of TPO postural motion [T eq. 4.5], per joint i:
//   q̈_ref(t) = M_i⁻¹ ( K_i (q_eq,i − q_i(t)) − D_i q̇_ref(t−1) + τ_i )
//   q̇_ref(t) = q̇_ref(t−1) + q̈_ref(t) Δt
//   q_ref(t) = q_ref(t−1) + q̇_ref(t) Δt
// M, K, D diagonal (M > 0, K >= 0 — 0 removes the elastic return —, D >= 0), q_eq the
// equilibrium. Only joints with `active` set are integrated; the others keep q̇_ref = 0.
// No allocation, no throw (sizes are checked when the params are validated).

#include <string>
#include <vector>

#include <Eigen/Core>

namespace marionette {

struct JointAdmittanceParams {
  Eigen::VectorXd mass;       // M (N·m·s²/rad or kg), > 0
  Eigen::VectorXd stiffness;  // K (N·m/rad or N/m), >= 0
  Eigen::VectorXd damping;    // D (N·m·s/rad or N·s/m), >= 0
  Eigen::VectorXd q_eq;       // equilibrium (rad or m)
};

// Throws std::invalid_argument naming the joint (from `names`) and the bad value.
void ValidateJointAdmittanceParams(const JointAdmittanceParams& params, const std::vector<std::string>& names);

struct JointAdmittanceState {
  Eigen::VectorXd q_ref;     // rad or m
  Eigen::VectorXd qdot_ref;  // rad/s or m/s
};

// One step of [T eq. 4.5] for the joints where active[i] != 0.
void StepJointAdmittance(const JointAdmittanceParams& params, double dt, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& tau, const std::vector<char>& active,
                         JointAdmittanceState* state);

}  // namespace marionette
