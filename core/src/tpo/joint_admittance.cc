#include "marionette/core/tpo/joint_admittance.h"

#include <cmath>
#include <stdexcept>

namespace marionette {

void ValidateJointAdmittanceParams(const JointAdmittanceParams& params, const std::vector<std::string>& names) {
  const auto n = static_cast<Eigen::Index>(names.size());
  if (params.mass.size() != n || params.stiffness.size() != n || params.damping.size() != n ||
      params.q_eq.size() != n)
    throw std::invalid_argument("joint admittance: M, K, D and q_eq need " + std::to_string(n) + " entries");
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::string& name = names[static_cast<std::size_t>(i)];
    if (!(params.mass[i] > 0) || !std::isfinite(params.mass[i]))
      throw std::invalid_argument("joint '" + name + "': admittance mass " + std::to_string(params.mass[i]) +
                                  ", expected a finite value > 0");
    if (!(params.stiffness[i] >= 0) || !std::isfinite(params.stiffness[i]))
      throw std::invalid_argument("joint '" + name + "': admittance stiffness must be finite and >= 0");
    if (!(params.damping[i] >= 0) || !std::isfinite(params.damping[i]))
      throw std::invalid_argument("joint '" + name + "': admittance damping must be finite and >= 0");
    if (!std::isfinite(params.q_eq[i])) throw std::invalid_argument("joint '" + name + "': q_eq must be finite");
  }
}

void StepJointAdmittance(const JointAdmittanceParams& params, double dt, const Eigen::Ref<const Eigen::VectorXd>& q,
                         const Eigen::Ref<const Eigen::VectorXd>& tau, const std::vector<char>& active,
                         JointAdmittanceState* state) {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (!active[static_cast<std::size_t>(i)]) {
      state->qdot_ref[i] = 0.0;
      continue;
    }
    // [T eq. 4.5]
    const double qddot = (params.stiffness[i] * (params.q_eq[i] - q[i]) - params.damping[i] * state->qdot_ref[i] + tau[i]) /
                         params.mass[i];
    state->qdot_ref[i] += qddot * dt;
    state->q_ref[i] += state->qdot_ref[i] * dt;
  }
}

}  // namespace marionette
