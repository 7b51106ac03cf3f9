#include "marionette/missions/end_effector_forces.h"

namespace marionette {

EndEffectorForces::EndEffectorForces(SimulatedRobot* robot, std::vector<LinkFrame> points)
    : robot_(robot), points_(std::move(points)) {
  model_ = std::make_unique<KinematicModel>(robot_->model());
  Build();
}

void EndEffectorForces::SetModelMassError(double fraction, std::uint64_t seed) {
  model_ = std::make_unique<KinematicModel>(robot_->model());
  std::mt19937_64 rng(seed * 2654435761ull + 11);
  std::uniform_real_distribution<double> factor(1.0 - fraction, 1.0 + fraction);
  for (int l = 0; l < model_->num_links(); ++l)
    if (model_->link(l).inertia.mass > 0.0) model_->ScaleLinkInertia(l, factor(rng));
  Build();
}

void EndEffectorForces::Build() {
  observer_ = std::make_unique<MomentumObserver>(*model_, MomentumObserverParams{});
  std::vector<ContactPoint> contacts;
  for (const LinkFrame& p : points_) contacts.push_back({p.link, p.X_LP.translation, true});
  estimator_ = std::make_unique<ContactForceEstimator>(*model_, std::move(contacts), robot_->sensed_joints());
  wrenches_.assign(points_.size(), ContactWrench{});
}

void EndEffectorForces::Update() {
  robot_->MeasuredConfiguration(&q_);
  robot_->MeasuredVelocity(&v_);
  robot_->MeasuredJointTorques(&tau_);
  if (!observer_->started()) observer_->Reset(q_, v_);
  observer_->Update(q_, v_, tau_, robot_->dt());
  estimator_->Estimate(robot_->controller().data(), observer_->external_torque(), &wrenches_);
}

}  // namespace marionette
