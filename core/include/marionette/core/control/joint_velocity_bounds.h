#pragma once
// Joint velocity bounds that make the hard joint limits impossible to exceed.
//
// For each joint i, the commanded velocity for the next control period dt must lie in
// [lower_i, upper_i], the intersection of
//   - the velocity limit:            |q̇_i| <= v_max,i
//   - the position limit in one step: q_i + q̇_i dt within [q_min,i + margin, q_max,i - margin]
//   - a braking distance:            |q̇_i| <= sqrt(2 a_max,i d_i) towards a limit at distance d_i
//   - the acceleration limit:        |q̇_i - q̇_prev,i| <= a_max,i dt
// When the acceleration bound conflicts with the position bounds (the joint is already moving
// too fast towards a limit) the position bounds win. A joint outside its limits gets bounds that
// only allow motion back inside. The result always satisfies lower <= upper. No allocation.

#include <Eigen/Core>

namespace marionette {

struct JointBoundsParams {
  double dt = 1e-3;              // control period, s
  double position_margin = 1e-3; // rad or m kept from each position limit
};

// All vectors have size num_q; infinite limits are allowed (then that bound is inactive).
void ComputeJointVelocityBounds(const JointBoundsParams& params,
                                const Eigen::Ref<const Eigen::VectorXd>& q_min,
                                const Eigen::Ref<const Eigen::VectorXd>& q_max,
                                const Eigen::Ref<const Eigen::VectorXd>& v_max,
                                const Eigen::Ref<const Eigen::VectorXd>& a_max,
                                const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& qdot_previous,
                                Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper);

}  // namespace marionette
