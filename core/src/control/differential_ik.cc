#include "marionette/core/control/differential_ik.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

namespace marionette {

DifferentialIk::DifferentialIk(const KinematicModel& model, const DifferentialIkParams& params,
                               int max_tasks, int max_row_tasks)
    : model_(model),
      params_(params),
      max_tasks_(max_tasks),
      max_row_tasks_(max_row_tasks >= 0 ? max_row_tasks : max_tasks + model.num_q() + 32),
      tasks_(max_tasks) {
  const int n = model.num_q();
  const int max_rows = 6 * max_tasks + max_row_tasks_;
  posture_qdot_ = Eigen::VectorXd::Zero(n);
  posture_weights_ = Eigen::VectorXd::Zero(n);
  level_begin_.reserve(max_tasks + max_row_tasks_ + 1);
  J_all_.resize(max_rows, n);
  xdot_all_.resize(max_rows);
  J6_.resize(6, n);
  scratch_rows_.resize(3, n);
  A_.resize(kMaxLevelRows, n);
  AtU_.resize(n, kMaxLevelRows);
  e_.resize(kMaxLevelRows);
  y_.resize(kMaxLevelRows);
  scratch_q_.resize(n);
  scratch2_q_.resize(n);
  X_.resize(kMaxLevelRows, n);
  P_.resize(n, n);
  qdot_.resize(n);
  fixed_qdot_.resize(n);
  free_.resize(n);
  row_one_sided_.resize(max_rows);
  row_active_.resize(max_rows);
  order_.resize(max_tasks + max_row_tasks_);
  row_tasks_.resize(max_row_tasks_);
  row_task_rows_.resize(max_row_tasks_, n);
  llt_ = Eigen::LLT<LevelMatrix>(kMaxLevelRows);
}

bool DifferentialIk::AddTask(const CartesianTask& task) {
  if (num_tasks_ >= max_tasks_) return false;
  assert(task.link >= 0 && task.link < model_.num_links());
  int rows_at_priority = 0;
  for (int i = 0; i < num_tasks_; ++i)
    if (tasks_[i].priority == task.priority) rows_at_priority += (tasks_[i].weights.array() > 0).count();
  if (rows_at_priority + (task.weights.array() > 0).count() > kMaxLevelRows) return false;
  tasks_[num_tasks_++] = task;
  return true;
}

bool DifferentialIk::AddRowTask(int priority, const Eigen::Ref<const Eigen::RowVectorXd>& row, double value,
                                bool upper_bound_only) {
  if (num_row_tasks_ >= max_row_tasks_ || row.size() != model_.num_q()) return false;
  int rows_at_priority = 0;
  for (int i = 0; i < num_tasks_; ++i)
    if (tasks_[i].priority == priority) rows_at_priority += (tasks_[i].weights.array() > 0).count();
  for (int i = 0; i < num_row_tasks_; ++i)
    if (row_tasks_[i].priority == priority) ++rows_at_priority;
  if (rows_at_priority + 1 > kMaxLevelRows) return false;
  row_tasks_[num_row_tasks_] = {priority, value, upper_bound_only};
  row_task_rows_.row(num_row_tasks_) = row;
  ++num_row_tasks_;
  return true;
}

void DifferentialIk::SetPosture(const Eigen::Ref<const Eigen::VectorXd>& qdot_posture,
                                const Eigen::Ref<const Eigen::VectorXd>& weights) {
  posture_qdot_ = qdot_posture;
  posture_weights_ = weights.cwiseMax(0.0).cwiseMin(1.0);
}

void DifferentialIk::BuildRows(const KinematicData& data) {
  // Stable order by priority over Cartesian tasks (ids 0..) and row tasks (ids max_tasks_..);
  // insertion sort: few tasks, no allocation.
  const int count = num_tasks_ + num_row_tasks_;
  auto priority_of = [&](int id) { return id < max_tasks_ ? tasks_[id].priority : row_tasks_[id - max_tasks_].priority; };
  for (int i = 0; i < num_tasks_; ++i) order_[i] = i;
  for (int i = 0; i < num_row_tasks_; ++i) order_[num_tasks_ + i] = max_tasks_ + i;
  for (int i = 1; i < count; ++i)
    for (int k = i; k > 0 && priority_of(order_[k]) < priority_of(order_[k - 1]); --k) std::swap(order_[k], order_[k - 1]);
  num_rows_ = 0;
  level_begin_.clear();
  for (int i = 0; i < count; ++i) {
    const int id = order_[i];
    if (i == 0 || priority_of(id) != priority_of(order_[i - 1])) level_begin_.push_back(num_rows_);
    if (id >= max_tasks_) {
      const RowTask& task = row_tasks_[id - max_tasks_];
      J_all_.row(num_rows_) = row_task_rows_.row(id - max_tasks_);
      xdot_all_[num_rows_] = task.value;
      row_one_sided_[num_rows_] = task.upper_bound_only;
      row_active_[num_rows_] = !task.upper_bound_only;
      ++num_rows_;
      continue;
    }
    const CartesianTask& task = tasks_[id];
    PointJacobian(model_, data, task.link, task.p_LP, J6_);
    if (!task.R_RT.isIdentity(0.0)) {
      // Rows in the task frame: J_T = blockdiag(R_RTᵀ, R_RTᵀ) J.
      for (int half = 0; half < 2; ++half) {
        scratch_rows_.noalias() = task.R_RT.transpose() * J6_.middleRows<3>(3 * half);
        J6_.middleRows<3>(3 * half) = scratch_rows_;
      }
    }
    for (int r = 0; r < 6; ++r) {
      const double w = task.weights[r];
      if (!(w > 0.0)) continue;
      J_all_.row(num_rows_) = w * J6_.row(r);
      xdot_all_[num_rows_] = w * task.velocity[r];
      row_one_sided_[num_rows_] = task.upper_bound_only;
      row_active_[num_rows_] = !task.upper_bound_only;
      ++num_rows_;
    }
  }
  level_begin_.push_back(num_rows_);
}

double DifferentialIk::SolveCascade(IkResult* result) {
  const int n = model_.num_q();
  // Start from the saturated joints' fixed velocities; the free joints span the search space.
  // The projector P onto what is left for lower levels starts diagonal (the free joints) and is
  // only formed as a dense matrix when a level above another one needs it: after each level,
  // P_new = P − Xᵀ X (rows of X span the level's row space), and the last level's X is applied
  // to the posture vector directly.
  for (int i = 0; i < n; ++i) qdot_[i] = free_[i] ? 0.0 : fixed_qdot_[i];
  bool p_diagonal = true;
  int x_rows = 0;  // rows of the last level's X (held in X_) not yet folded into P
  const double lambda2_max = params_.damping * params_.damping;
  const double eps2 = params_.singular_threshold * params_.singular_threshold;
  double max_error = 0.0;
  double min_sigma = std::numeric_limits<double>::infinity();
  const int num_levels = static_cast<int>(level_begin_.size()) - 1;
  for (int level = 0; level < num_levels; ++level) {
    const int r0 = level_begin_[level];
    const int m = level_begin_[level + 1] - r0;
    if (m == 0) continue;
    // Fold the previous level into P before using it.
    if (x_rows > 0) {
      if (p_diagonal) {
        P_.setZero();
        for (int i = 0; i < n; ++i) P_(i, i) = free_[i] ? 1.0 : 0.0;
        p_diagonal = false;
      }
      P_.noalias() -= X_.topRows(x_rows).transpose() * X_.topRows(x_rows);
      x_rows = 0;
    }
    const auto J = J_all_.middleRows(r0, m);
    const auto xdot = xdot_all_.segment(r0, m);
    // This level sees only the null space of the levels above: A = J P.
    auto A = A_.topRows(m);
    if (p_diagonal) {
      for (int i = 0; i < n; ++i) {
        if (free_[i]) A.col(i) = J.col(i);
        else A.col(i).setZero();
      }
    } else {
      A.noalias() = J * P_;
    }
    auto e = e_.head(m);
    e = xdot;
    e.noalias() -= J * qdot_;
    // Inactive inequality rows take no part (zero rows give zero singular values).
    for (int r = 0; r < m; ++r) {
      if (!row_active_[r0 + r]) {
        A.row(r).setZero();
        e[r] = 0.0;
      }
    }
    AAt_.resize(m, m);
    AAt_.noalias() = A * A.transpose();
    // Fast path: Cholesky of A Aᵀ, accepted when the smallest eigenvalue (inverse iteration,
    // an estimate from above) is clear of the damping region.
    llt_.compute(AAt_);
    double lambda_min = 0.0;
    if (llt_.info() == Eigen::Success) {
      v_.setConstant(m, 1.0 / std::sqrt(static_cast<double>(m)));
      double rayleigh = 0.0;
      for (int it = 0; it < 8; ++it) {
        w_ = llt_.solve(v_);
        rayleigh = v_.dot(w_);
        v_ = w_ / w_.norm();
      }
      lambda_min = rayleigh > 0 ? 1.0 / rayleigh : 0.0;
    }
    if (llt_.info() == Eigen::Success && lambda_min > 4.0 * eps2 && std::isfinite(lambda_min)) {
      min_sigma = std::min(min_sigma, std::sqrt(lambda_min));
      // Δq̇ = Aᵀ (A Aᵀ)⁻¹ e ; A⁺A = Aᵀ (A Aᵀ)⁻¹ A = Xᵀ X with X = L⁻¹ A.
      w_ = llt_.solve(e);
      qdot_.noalias() += A.transpose() * w_;
      auto X = X_.topRows(m);
      X = A;
      llt_.matrixL().solveInPlace(X);
      x_rows = m;
    } else {
      eigen_solver_.compute(AAt_);
      const auto& U = eigen_solver_.eigenvectors();
      const auto& s2 = eigen_solver_.eigenvalues();
      // Damped least squares: Δq̇ = Aᵀ U diag(1 / (σ² + λ²(σ))) Uᵀ e, λ² ramps in below ε.
      auto y = y_.head(m);
      y.noalias() = U.transpose() * e;
      for (int k = 0; k < m; ++k) {
        const double sigma2 = std::max(s2[k], 0.0);
        min_sigma = std::min(min_sigma, std::sqrt(sigma2));
        const double lambda2 = sigma2 < eps2 ? lambda2_max * (1.0 - sigma2 / eps2) : 0.0;
        const double denominator = sigma2 + lambda2;
        y[k] = denominator > params_.rank_tolerance ? y[k] / denominator : 0.0;
      }
      auto AtU = AtU_.leftCols(m);
      AtU.noalias() = A.transpose() * U;
      qdot_.noalias() += AtU * y;
      // Exact row space over the kept directions: X rows = (Aᵀ u_k)ᵀ / σ_k.
      for (int k = 0; k < m; ++k) {
        if (s2[k] > params_.rank_tolerance) X_.row(x_rows++) = AtU.col(k).transpose() / std::sqrt(s2[k]);
      }
    }
    e = xdot;
    e.noalias() -= J * qdot_;
    for (int r = 0; r < m; ++r) {
      if (!row_active_[r0 + r]) e[r] = 0.0;
    }
    max_error = std::max(max_error, e.norm());
  }
  // Posture in the remaining null space: Δq̇ = (P − XᵀX) W (q̇_posture − q̇).
  scratch_q_ = posture_weights_.cwiseProduct(posture_qdot_ - qdot_);
  if (p_diagonal) {
    for (int i = 0; i < n; ++i)
      if (!free_[i]) scratch_q_[i] = 0.0;
  } else {
    scratch2_q_.noalias() = P_ * scratch_q_;
    scratch_q_ = scratch2_q_;
  }
  if (x_rows > 0) {
    auto Xv = y_.head(x_rows);
    Xv.noalias() = X_.topRows(x_rows) * scratch_q_;
    scratch_q_.noalias() -= X_.topRows(x_rows).transpose() * Xv;
  }
  qdot_ += scratch_q_;
  result->min_singular_value = std::isfinite(min_sigma) ? min_sigma : 0.0;
  return max_error;
}

double DifferentialIk::SolveWithSaturation(const Eigen::Ref<const Eigen::VectorXd>& lower,
                                           const Eigen::Ref<const Eigen::VectorXd>& upper, IkResult* result) {
  const int n = model_.num_q();
  // Joints with an empty interval are fixed from the start.
  for (int i = 0; i < n; ++i) {
    free_[i] = (upper[i] - lower[i]) > 1e-12;
    fixed_qdot_[i] = 0.5 * (lower[i] + upper[i]);
  }
  double error = 0.0;
  for (int round = 0; round <= n; ++round) {
    error = SolveCascade(result);
    // The free joint most out of bounds, relative to its interval width, gets saturated.
    int worst = -1;
    double worst_violation = 1e-9;
    for (int i = 0; i < n; ++i) {
      if (!free_[i]) continue;
      const double span = upper[i] - lower[i];
      const double width = std::isfinite(span) ? std::max(span, 1e-9) : 1.0;
      const double violation = std::max(qdot_[i] - upper[i], lower[i] - qdot_[i]) / width;
      if (violation > worst_violation) {
        worst_violation = violation;
        worst = i;
      }
    }
    if (worst < 0) break;
    free_[worst] = 0;
    fixed_qdot_[worst] = std::clamp(qdot_[worst], lower[worst], upper[worst]);
    if (result->saturated_joints++ == 0) result->first_saturated_q = worst;
  }
  return error;
}

IkResult DifferentialIk::Solve(const KinematicData& data, const Eigen::Ref<const Eigen::VectorXd>& lower,
                               const Eigen::Ref<const Eigen::VectorXd>& upper,
                               Eigen::Ref<Eigen::VectorXd> qdot) {
  const int n = model_.num_q();
  assert(lower.size() == n && upper.size() == n && qdot.size() == n);
  IkResult result;
  BuildRows(data);
  const bool finite_input = J_all_.topRows(num_rows_).allFinite() && xdot_all_.head(num_rows_).allFinite() &&
                            posture_qdot_.allFinite() && !lower.hasNaN() && !upper.hasNaN();
  if (!finite_input) {
    // Hold still, as far as finite bounds allow.
    for (int i = 0; i < n; ++i) {
      const double lo = std::isfinite(lower[i]) ? lower[i] : 0.0;
      const double hi = std::isfinite(upper[i]) ? upper[i] : 0.0;
      qdot[i] = std::clamp(0.0, std::min(lo, hi), std::max(lo, hi));
    }
    result.status = IkStatus::kNonFinite;
    return result;
  }
  // Active-set rounds for inequality rows: activate each violated one and solve again.
  double error = SolveWithSaturation(lower, upper, &result);
  for (int round = 0; round < num_rows_; ++round) {
    bool activated = false;
    for (int r = 0; r < num_rows_; ++r) {
      if (row_one_sided_[r] && !row_active_[r] && J_all_.row(r).dot(qdot_) > xdot_all_[r] + 1e-9) {
        row_active_[r] = 1;
        activated = true;
      }
    }
    if (!activated) break;
    result.saturated_joints = 0;
    error = SolveWithSaturation(lower, upper, &result);
  }
  for (int i = 0; i < n; ++i) qdot[i] = std::clamp(qdot_[i], lower[i], upper[i]);
  result.max_task_error = error;
  result.status = result.saturated_joints > 0 ? IkStatus::kSaturated : IkStatus::kOk;
  return result;
}

}  // namespace marionette
