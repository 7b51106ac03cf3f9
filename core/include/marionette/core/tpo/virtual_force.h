#pragma once
// TPO Suit processing for one input [T 4.2.1]:
//   ^ref T_i = (^O T_ref)⁻¹ · ^O T_i ,  r = translation of ^ref T_i
//   f = k_cam · s(r)
// s(·): a first-order low-pass filter on r (time constant `filter_time_constant_s`, smoothing
// erratic arm motions) followed by a spherical dead zone of radius `dead_zone_m` around the
// reference that maps to zero (outside it the displacement is shifted by the radius, so the
// force grows continuously from zero). The result is expressed in the robot base frame
// through R_BR (reference-frame axes → robot base axes; identity when the operator faces the
// same way as the robot).
// A sample older than `stale_timeout_s` makes the force zero until a fresh sample arrives.
// No allocation, no throw.

#include <Eigen/Core>

#include "marionette/core/kinematics/rigid_transform.h"

namespace marionette {

struct VirtualForceParams {
  double k_cam = 1.8;                  // N/m, virtual spring stiffness [T 4.3]
  double dead_zone_m = 0.02;           // m, radius of the zero-force sphere
  double filter_time_constant_s = 0.05;  // s, 0 = no smoothing
  double stale_timeout_s = 0.1;        // s without a sample -> zero force
  Eigen::Matrix3d R_BR = Eigen::Matrix3d::Identity();  // reference axes in robot base axes
};

struct VirtualForceState {
  bool has_reference = false;
  bool reset_pending = true;           // next sample becomes the reference
  RigidTransform X_O_ref;              // reference pose in the tracker origin frame
  Eigen::Vector3d r_filtered = Eigen::Vector3d::Zero();  // m, in the reference frame
  double last_sample_t = -1.0e9;       // s
  bool stale = true;
  Eigen::Vector3d f_B = Eigen::Vector3d::Zero();  // N, force in the robot base frame
};

// The next sample sets the reference (activation, operator reset).
inline void RequestReferenceReset(VirtualForceState* state) { state->reset_pending = true; }

// Processes one tracker sample; returns false (state unchanged) if the pose is not finite.
bool UpdateVirtualForce(const VirtualForceParams& params, double t, const RigidTransform& X_OI,
                        VirtualForceState* state);

// Marks the input stale (force zero) when no sample came for stale_timeout_s. Returns whether
// it is stale now.
bool CheckStale(const VirtualForceParams& params, double now, VirtualForceState* state);

// s(r) without the filter: the dead zone alone (used by UpdateVirtualForce, exposed for tests).
Eigen::Vector3d ApplyDeadZone(const Eigen::Vector3d& r, double radius);

}  // namespace marionette
