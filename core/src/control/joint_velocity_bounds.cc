#include "marionette/core/control/joint_velocity_bounds.h"

#include <algorithm>
#include <cmath>

namespace marionette {

void ComputeJointVelocityBounds(const JointBoundsParams& params,
                                const Eigen::Ref<const Eigen::VectorXd>& q_min,
                                const Eigen::Ref<const Eigen::VectorXd>& q_max,
                                const Eigen::Ref<const Eigen::VectorXd>& v_max,
                                const Eigen::Ref<const Eigen::VectorXd>& a_max,
                                const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& qdot_previous,
                                Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) {
  const double dt = params.dt;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double v = v_max[i];
    const double a = a_max[i];
    // Distances to the (margin-shrunk) limits; negative when outside.
    const double d_up = (q_max[i] - params.position_margin) - q[i];
    const double d_lo = q[i] - (q_min[i] + params.position_margin);
    double hi = v;
    double lo = -v;
    if (std::isfinite(d_up)) {
      hi = std::min(hi, d_up / dt);
      if (std::isfinite(a) && d_up > 0) hi = std::min(hi, std::sqrt(2.0 * a * d_up));
    }
    if (std::isfinite(d_lo)) {
      lo = std::max(lo, -d_lo / dt);
      if (std::isfinite(a) && d_lo > 0) lo = std::max(lo, -std::sqrt(2.0 * a * d_lo));
    }
    // Outside a limit: allow only returning inside, at no more than the velocity limit.
    hi = std::max(hi, std::min(0.0, v));
    lo = std::min(lo, std::max(0.0, -v));
    if (std::isfinite(v)) {
      hi = std::clamp(hi, -v, v);
      lo = std::clamp(lo, -v, v);
    }
    // Acceleration bound, unless it conflicts with the position bounds.
    if (std::isfinite(a)) {
      const double acc_hi = qdot_previous[i] + a * dt;
      const double acc_lo = qdot_previous[i] - a * dt;
      const double new_hi = std::min(hi, acc_hi);
      const double new_lo = std::max(lo, acc_lo);
      if (new_lo <= new_hi) {
        hi = new_hi;
        lo = new_lo;
      } else if (acc_lo > hi) {
        lo = hi;  // decelerate as hard as the position bound requires
      } else {
        hi = lo;
      }
    }
    if (lo > hi) lo = hi = 0.5 * (lo + hi);
    lower[i] = lo;
    upper[i] = hi;
  }
}

}  // namespace marionette
