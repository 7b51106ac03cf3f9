#include "marionette/core/planning/pose_ik.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/SVD>

namespace marionette {
namespace {

Eigen::Matrix<double, 6, 1> PoseError(const RigidTransform& X_RP, const RigidTransform& X_RG) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = X_RG.translation - X_RP.translation;
  e.tail<3>() = RotationVector(X_RG.rotation * X_RP.rotation.transpose());
  return e;
}

}  // namespace

double MinSingularValue(const KinematicModel& model, const KinematicData& data, const std::vector<int>& q_indices,
                        int link, const RigidTransform& X_LP) {
  Eigen::MatrixXd J_full(6, model.num_q()), J(6, q_indices.size());
  PointJacobian(model, data, link, X_LP.translation, J_full);
  for (std::size_t k = 0; k < q_indices.size(); ++k) J.col(k) = J_full.col(q_indices[k]);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  return svd.singularValues().size() ? svd.singularValues().minCoeff() : 0.0;
}

PoseIk::PoseIk(const KinematicModel& model, std::vector<int> q_indices, int link, const RigidTransform& X_LP,
               const PoseIkParams& params)
    : model_(model), q_(std::move(q_indices)), link_(link), X_LP_(X_LP), params_(params), data_(model),
      rng_state_(params.seed) {
  if (link < 0 || link >= model.num_links()) throw std::invalid_argument("PoseIk: link " + std::to_string(link) + " is not in the model");
  if (q_.empty()) throw std::invalid_argument("PoseIk: at least one joint expected");
  for (int q : q_)
    if (q < 0 || q >= model.num_q()) throw std::invalid_argument("PoseIk: q index " + std::to_string(q) + " is not in the model");
  if (params.max_iterations < 1 || params.restarts < 0 || params.enough_solutions < 1 || !(params.position_tolerance > 0) ||
      !(params.rotation_tolerance > 0) || !(params.damping > 0) || !(params.max_step > 0))
    throw std::invalid_argument(
        "PoseIk: max_iterations >= 1, restarts >= 0, enough_solutions >= 1, tolerances, damping and max_step > 0 expected");
  lower_ = model.LowerLimits();
  upper_ = model.UpperLimits();
  for (int q : q_)
    if (!std::isfinite(lower_[q]) || !std::isfinite(upper_[q]))
      lower_[q] = -M_PI, upper_[q] = M_PI;  // continuous joints: random starts in one turn
  J_full_.resize(6, model.num_q());
  J_.resize(6, q_.size());
}

bool PoseIk::Converge(const RigidTransform& X_RG, Eigen::VectorXd* q) {
  const double lambda2 = params_.damping * params_.damping;
  for (int it = 0; it < params_.max_iterations; ++it) {
    ForwardKinematics(model_, *q, &data_);
    const Eigen::Matrix<double, 6, 1> e = PoseError(FramePose(data_, link_, X_LP_), X_RG);
    if (e.head<3>().norm() <= params_.position_tolerance && e.tail<3>().norm() <= params_.rotation_tolerance) return true;
    PointJacobian(model_, data_, link_, X_LP_.translation, J_full_);
    for (std::size_t k = 0; k < q_.size(); ++k) J_.col(k) = J_full_.col(q_[k]);
    const Eigen::Matrix<double, 6, 6> A = J_ * J_.transpose() + lambda2 * Eigen::Matrix<double, 6, 6>::Identity();
    Eigen::VectorXd dq = J_.transpose() * A.ldlt().solve(e);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (!std::isfinite(largest)) return false;
    if (largest > params_.max_step) dq *= params_.max_step / largest;
    for (std::size_t k = 0; k < q_.size(); ++k) (*q)[q_[k]] = std::clamp((*q)[q_[k]] + dq[k], lower_[q_[k]], upper_[q_[k]]);
  }
  return false;
}

PoseIkStatus PoseIk::Solve(const Eigen::VectorXd& q_start, const RigidTransform& X_RG,
                           const std::function<bool(const Eigen::VectorXd&)>& accept, Eigen::VectorXd* q_goal) {
  if (q_start.size() != model_.num_q() || !q_start.allFinite() || !X_RG.AllFinite()) return PoseIkStatus::kUnreachable;
  std::mt19937_64 rng(rng_state_);
  rng_state_ = rng();  // the next Solve draws other starts, still deterministic
  std::vector<Eigen::VectorXd> found;
  solutions_found_ = 0;
  bool converged_any = false;
  double best = std::numeric_limits<double>::infinity();
  int accepted = 0;
  for (int attempt = 0; attempt <= params_.restarts && accepted < params_.enough_solutions; ++attempt) {
    Eigen::VectorXd q = q_start;
    if (attempt > 0)
      for (int j : q_) q[j] = std::uniform_real_distribution<double>(lower_[j], upper_[j])(rng);
    if (!Converge(X_RG, &q)) continue;
    converged_any = true;
    bool seen = false;
    for (const Eigen::VectorXd& f : found)
      if ((f - q).cwiseAbs().maxCoeff() < params_.distinct_rad) seen = true;
    if (seen) continue;
    found.push_back(q);
    ++solutions_found_;
    ForwardKinematics(model_, q, &data_);
    if (MinSingularValue(model_, data_, q_, link_, X_LP_) < params_.min_singular_value) continue;
    if (accept && !accept(q)) continue;
    ++accepted;
    if (attempt == 0) {  // reached continuously from the start
      *q_goal = q;
      return PoseIkStatus::kSolved;
    }
    const double distance = (q - q_start).cwiseAbs().maxCoeff();
    if (distance < best) {
      best = distance;
      *q_goal = q;
    }
  }
  if (std::isfinite(best)) return PoseIkStatus::kSolved;
  return converged_any ? PoseIkStatus::kRejected : PoseIkStatus::kUnreachable;
}

}  // namespace marionette
