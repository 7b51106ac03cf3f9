#include "healthy_hand.h"

#include <algorithm>
#include <stdexcept>

#include "marionette/mujoco/body_pose.h"

namespace marionette {

HealthyHand::HealthyHand(Simulation* sim, const std::string& mocap_body, const std::string& grip_weld) : sim_(sim) {
  const mjModel* m = sim_->model();
  body_ = sim_->BodyId(mocap_body);
  mocap_ = m->body_mocapid[body_];
  if (mocap_ < 0) throw std::invalid_argument("HealthyHand: body '" + mocap_body + "' is not a mocap body");
  weld_ = mj_name2id(m, mjOBJ_EQUALITY, grip_weld.c_str());
  if (weld_ < 0 || m->eq_type[weld_] != mjEQ_WELD || m->eq_obj1id[weld_] != body_)
    throw std::invalid_argument("HealthyHand: the world needs a weld '" + grip_weld + "' from body '" + mocap_body + "'");
  object_ = m->eq_obj2id[weld_];
  sim_->model()->eq_active[weld_] = 0;
  from_ = to_ = pose();
}

Eigen::Isometry3d HealthyHand::pose() const {
  const mjData* d = sim_->data();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const double* q = d->mocap_quat + 4 * mocap_;
  X.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
  X.translation() = Eigen::Map<const Eigen::Vector3d>(d->mocap_pos + 3 * mocap_);
  return X;
}

void HealthyHand::MoveTo(const Eigen::Isometry3d& X_WH, double duration_s, double t) {
  from_ = pose();
  to_ = X_WH;
  start_s_ = t;
  end_s_ = t + std::max(duration_s, 1e-3);
}

void HealthyHand::Step(double t) {
  if (end_s_ < 0) return;
  const double u = std::clamp((t - start_s_) / (end_s_ - start_s_), 0.0, 1.0);
  const double s = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);  // minimum jerk
  mjData* d = sim_->data();
  const Eigen::Vector3d p = from_.translation() + s * (to_.translation() - from_.translation());
  const Eigen::Quaterniond q = Eigen::Quaterniond(from_.linear()).slerp(s, Eigen::Quaterniond(to_.linear()));
  Eigen::Map<Eigen::Vector3d>(d->mocap_pos + 3 * mocap_) = p;
  d->mocap_quat[4 * mocap_] = q.w();
  d->mocap_quat[4 * mocap_ + 1] = q.x();
  d->mocap_quat[4 * mocap_ + 2] = q.y();
  d->mocap_quat[4 * mocap_ + 3] = q.z();
}

void HealthyHand::Grasp() {
  mjModel* m = sim_->model();
  X_HO_ = pose().inverse() * BodyPose(sim_->data(), object_);
  mjtNum* data = m->eq_data + mjNEQDATA * weld_;
  data[0] = data[1] = data[2] = 0.0;
  const Eigen::Quaterniond q(X_HO_.linear());
  data[3] = X_HO_.translation().x(), data[4] = X_HO_.translation().y(), data[5] = X_HO_.translation().z();
  data[6] = q.w(), data[7] = q.x(), data[8] = q.y(), data[9] = q.z();
  m->eq_active[weld_] = 1;
}

void HealthyHand::Release() { sim_->model()->eq_active[weld_] = 0; }

bool HealthyHand::holding() const { return sim_->model()->eq_active[weld_] != 0; }

}  // namespace marionette
