#include "marionette/core/dynamics/momentum_observer.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace marionette {

MomentumObserver::MomentumObserver(const KinematicModel& model, const MomentumObserverParams& params)
    : model_(model), params_(params), data_(model) {
  if (!(params.gain > 0) || !std::isfinite(params.gain))
    throw std::invalid_argument("momentum observer: gain " + std::to_string(params.gain) + ", expected a finite number > 0 (1/s)");
  if (!params.gravity_R.allFinite()) throw std::invalid_argument("momentum observer: gravity has a non-finite value");
  model.CheckDynamics();
  const int n = model.num_q();
  p_ = ctv_ = g_ = integral_ = r_ = armature_ = tare_ = external_ = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) armature_[i] = model.joint(model.movable_joints()[i]).armature;
}

void MomentumObserver::Momentum(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v) {
  GeneralizedMomentum(model_, q, v, &data_, p_, ctv_);
  if (!params_.include_armature) p_ -= armature_.cwiseProduct(v);
}

void MomentumObserver::Reset(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v) {
  Momentum(q, v);
  integral_ = -p_;  // so that p − p(0) − ∫ starts at zero: the integral absorbs p(0)
  r_.setZero();
  started_ = true;
}

void MomentumObserver::Update(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v,
                              const Eigen::Ref<const Eigen::VectorXd>& tau, double dt) {
  if (!started_) {
    Reset(q, v);
    return;
  }
  Momentum(q, v);
  GravityTorques(model_, q, params_.gravity_R, &data_, g_);
  // ∫ (τ + Cᵀq̇ − g + r) dt, with p(0) folded in (Reset), then r = K_O (p − that).
  integral_ += dt * (tau + ctv_ - g_ + r_);
  r_ = params_.gain * (p_ - integral_);
}

ContactForceEstimator::ContactForceEstimator(const KinematicModel& model, std::vector<ContactPoint> contacts,
                                             std::vector<int> rows, double damping)
    : model_(model), contacts_(std::move(contacts)), rows_(std::move(rows)), damping_(damping) {
  if (contacts_.empty()) throw std::invalid_argument("contact force estimator: no contact points");
  for (const ContactPoint& c : contacts_)
    if (c.link < 0 || c.link >= model.num_links() || !c.p_LP.allFinite())
      throw std::invalid_argument("contact force estimator: contact on link " + std::to_string(c.link) +
                                  ", expected a link index below " + std::to_string(model.num_links()) +
                                  " and a finite point");
  for (int row : rows_)
    if (row < 0 || row >= model.num_q())
      throw std::invalid_argument("contact force estimator: joint row " + std::to_string(row) + " outside 0.." +
                                  std::to_string(model.num_q() - 1));
  int k = 0;
  for (const ContactPoint& c : contacts_) {
    offset_.push_back(k);
    k += c.with_moment ? 6 : 3;
  }
  if (static_cast<int>(rows_.size()) < k)
    throw std::invalid_argument("contact force estimator: " + std::to_string(rows_.size()) + " joint rows for " +
                                std::to_string(k) + " force and moment components, expected at least as many rows");
  if (!(damping_ >= 0)) throw std::invalid_argument("contact force estimator: damping must be >= 0");
  J_point_.resize(6, model.num_q());
  A_.resize(static_cast<int>(rows_.size()), k);
  normal_.resize(k, k);
  b_.resize(static_cast<int>(rows_.size()));
  rhs_.resize(k);
  x_.resize(k);
  solver_ = Eigen::LDLT<Eigen::MatrixXd>(k);
}

void ContactForceEstimator::Estimate(const KinematicData& kinematics, const Eigen::Ref<const Eigen::VectorXd>& residual,
                                     std::vector<ContactWrench>* wrenches) {
  // r_rows = A x with A = [J_1,rowsᵀ ... J_k,rowsᵀ] (linear rows, and angular ones for wrenches).
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    PointJacobian(model_, kinematics, contacts_[c].link, contacts_[c].p_LP, J_point_);
    const int width = contacts_[c].with_moment ? 6 : 3;
    for (std::size_t r = 0; r < rows_.size(); ++r)
      for (int i = 0; i < width; ++i) A_(static_cast<int>(r), offset_[c] + i) = J_point_(i, rows_[r]);
  }
  for (std::size_t r = 0; r < rows_.size(); ++r) b_[static_cast<int>(r)] = residual[rows_[r]];
  normal_.noalias() = A_.transpose() * A_;
  normal_.diagonal().array() += damping_;
  rhs_.noalias() = A_.transpose() * b_;
  solver_.compute(normal_);
  x_ = solver_.solve(rhs_);
  wrenches->resize(contacts_.size());
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    (*wrenches)[c].force = x_.segment<3>(offset_[c]);
    (*wrenches)[c].moment = contacts_[c].with_moment ? Eigen::Vector3d(x_.segment<3>(offset_[c] + 3)) : Eigen::Vector3d::Zero();
  }
}

}  // namespace marionette
