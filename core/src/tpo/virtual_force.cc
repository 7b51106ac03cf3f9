#include "marionette/core/tpo/virtual_force.h"

#include <cmath>

namespace marionette {

Eigen::Vector3d ApplyDeadZone(const Eigen::Vector3d& r, double radius) {
  const double norm = r.norm();
  if (norm <= radius) return Eigen::Vector3d::Zero();
  return r * ((norm - radius) / norm);
}

bool UpdateVirtualForce(const VirtualForceParams& params, double t, const RigidTransform& X_OI,
                        VirtualForceState* state) {
  if (!X_OI.AllFinite() || !std::isfinite(t)) return false;
  const double dt = t - state->last_sample_t;
  state->last_sample_t = t;
  state->stale = false;
  if (state->reset_pending || !state->has_reference) {
    state->X_O_ref = X_OI;
    state->has_reference = true;
    state->reset_pending = false;
    state->r_filtered.setZero();
  }
  // ^ref T_i = (^O T_ref)^-1 ^O T_i ; r is its translation.
  const Eigen::Vector3d r = state->X_O_ref.rotation.transpose() * (X_OI.translation - state->X_O_ref.translation);
  // First-order low-pass (exact discretisation for the actual sample interval).
  const double tau = params.filter_time_constant_s;
  const double alpha = (tau <= 0.0 || !(dt > 0.0)) ? 1.0 : 1.0 - std::exp(-std::min(dt, 1.0) / tau);
  state->r_filtered += alpha * (r - state->r_filtered);
  // f = k_cam s(r), then into the robot base frame.
  state->f_B = params.R_BR * (params.k_cam * ApplyDeadZone(state->r_filtered, params.dead_zone_m));
  return true;
}

bool CheckStale(const VirtualForceParams& params, double now, VirtualForceState* state) {
  if (now - state->last_sample_t > params.stale_timeout_s) {
    state->stale = true;
    state->f_B.setZero();
    state->r_filtered.setZero();
  }
  return state->stale;
}

}  // namespace marionette
