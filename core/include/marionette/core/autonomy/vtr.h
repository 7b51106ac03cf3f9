#pragma once
// Manipulability-aware sharing of one Cartesian input between an arm and the mobile base
// (thesis §6.2): the velocity transmission ratio (VTR) of the end-effector along x, y, z and the
// weights that split the input.
//
//   β_i = ( [(J Jᵀ)⁻¹]_ii )^(−1/2),  J the 3×N linear Jacobian of the end-effector,
//   w_i = 1 if β_i ≥ d_i + Δ_i;  ξ(β_i) if d_i − Δ_i < β_i < d_i + Δ_i;  0 if β_i ≤ d_i − Δ_i,
//
// ξ a smooth step (quintic, C²: zero slope and curvature at both thresholds). β_i is how much
// end-effector speed along axis i one unit of joint speed buys (the distance from the centre of
// the manipulability ellipsoid uᵀ(J Jᵀ)⁻¹u ≤ 1 to its surface along u = e_i); it falls to 0 at a
// singularity that blocks axis i. W = diag(w) then splits an input u (force or velocity):
//   postural:  τ = Jᵀ W f,  base ν = K_ν (I − W) f;   Cartesian: ẋ* = W ẋ,  ν = (I − W) ẋ.
// The axes are those of the frame J is expressed in (the mobile base's, so that (I − W) u is a
// base command). The normalised VTR (β divided by the robot's largest) makes thresholds
// robot-independent: pass it with thresholds in [0, 1].
//
// Nothing here allocates or throws once the thresholds are validated.

#include <Eigen/Core>

namespace marionette {

struct VtrThresholds {
  Eigen::Vector3d d = Eigen::Vector3d::Constant(0.45);      // centre of the transition, per axis
  Eigen::Vector3d delta = Eigen::Vector3d::Constant(0.10);  // half width, per axis (> 0)
};

// Throws std::invalid_argument naming the axis when d − Δ < 0, Δ <= 0 or a value is not finite.
void ValidateVtrThresholds(const VtrThresholds& thresholds);

// β along x, y, z of the frame J (3 x N) is expressed in. 0 along an axis J cannot move.
Eigen::Vector3d VelocityTransmissionRatios(const Eigen::Ref<const Eigen::MatrixXd>& J_linear);

// w for one axis (see above).
double VtrWeight(double beta, double d, double delta);
Eigen::Vector3d VtrWeights(const Eigen::Vector3d& beta, const VtrThresholds& thresholds);

// u split into what the arm does (W u) and what the base does ((I − W) u).
struct VtrSplit {
  Eigen::Vector3d arm = Eigen::Vector3d::Zero();
  Eigen::Vector3d base = Eigen::Vector3d::Zero();
};
VtrSplit SplitByVtr(const Eigen::Vector3d& weights, const Eigen::Vector3d& input);

// The manipulability ellipsoid uᵀ(J Jᵀ)⁻¹u ≤ 1: semi-axes (lengths √λ of J Jᵀ, ascending) and
// their directions (columns), for drawing.
struct ManipulabilityEllipsoid {
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};
ManipulabilityEllipsoid Ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J_linear);

}  // namespace marionette
