#include "marionette/core/autonomy/vtr.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace marionette {
namespace {

// Eigenvalues below this (m²/rad²) count as a lost direction.
constexpr double kSingular = 1e-12;

}  // namespace

void ValidateVtrThresholds(const VtrThresholds& t) {
  const char* axis[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(t.d[i]) || !std::isfinite(t.delta[i]))
      throw std::invalid_argument(std::string("VTR thresholds: ") + axis[i] + " has a non-finite value");
    if (!(t.delta[i] > 0))
      throw std::invalid_argument(std::string("VTR thresholds: delta.") + axis[i] + " = " + std::to_string(t.delta[i]) +
                                  ", expected > 0");
    if (t.d[i] - t.delta[i] < 0)
      throw std::invalid_argument(std::string("VTR thresholds: d.") + axis[i] + " - delta." + axis[i] + " = " +
                                  std::to_string(t.d[i] - t.delta[i]) + ", expected >= 0 (a VTR is never negative)");
  }
}

Eigen::Vector3d VelocityTransmissionRatios(const Eigen::Ref<const Eigen::MatrixXd>& J) {
  Eigen::Matrix3d JJt;
  JJt.noalias() = J * J.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(JJt);
  // [(J Jᵀ)⁻¹]_ii = Σ_k U_ik² / λ_k; a lost direction (λ_k → 0) makes every axis with a
  // component along it unreachable.
  Eigen::Vector3d beta;
  for (int i = 0; i < 3; ++i) {
    double inverse_ii = 0.0;
    bool lost = false;
    for (int k = 0; k < 3; ++k) {
      const double u2 = eig.eigenvectors()(i, k) * eig.eigenvectors()(i, k);
      if (eig.eigenvalues()[k] <= kSingular) {
        lost = lost || u2 > 1e-12;
        continue;
      }
      inverse_ii += u2 / eig.eigenvalues()[k];
    }
    beta[i] = lost || inverse_ii <= 0.0 ? 0.0 : 1.0 / std::sqrt(inverse_ii);
  }
  return beta;
}

double VtrWeight(double beta, double d, double delta) {
  if (beta >= d + delta) return 1.0;
  if (beta <= d - delta) return 0.0;
  const double s = (beta - (d - delta)) / (2.0 * delta);
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

Eigen::Vector3d VtrWeights(const Eigen::Vector3d& beta, const VtrThresholds& t) {
  return {VtrWeight(beta.x(), t.d.x(), t.delta.x()), VtrWeight(beta.y(), t.d.y(), t.delta.y()),
          VtrWeight(beta.z(), t.d.z(), t.delta.z())};
}

VtrSplit SplitByVtr(const Eigen::Vector3d& weights, const Eigen::Vector3d& input) {
  VtrSplit split;
  split.arm = weights.cwiseProduct(input);
  split.base = input - split.arm;
  return split;
}

ManipulabilityEllipsoid Ellipsoid(const Eigen::Ref<const Eigen::MatrixXd>& J) {
  Eigen::Matrix3d JJt;
  JJt.noalias() = J * J.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(JJt);
  ManipulabilityEllipsoid e;
  e.semi_axes = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  e.axes = eig.eigenvectors();
  return e;
}

}  // namespace marionette
