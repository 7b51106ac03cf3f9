#include "screw_thread.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "marionette/mujoco/body_pose.h"

namespace marionette {
namespace {

constexpr double kSeatTime_s = 0.3;  // a cap engaged again is drawn onto the axis this long

}  // namespace

ScrewThread::ScrewThread(Simulation* sim, const std::string& bottle, const std::string& cap, const std::string& connects,
                         ScrewThreadParams params)
    : sim_(sim), params_(params) {
  const mjModel* m = sim_->model();
  bottle_ = sim_->BodyId(bottle);
  cap_ = sim_->BodyId(cap);
  const auto find = [&](const std::string& name, int type) {
    const int e = mj_name2id(m, mjOBJ_EQUALITY, name.c_str());
    if (e < 0 || m->eq_type[e] != type || m->eq_obj1id[e] != bottle_ || m->eq_obj2id[e] != cap_)
      throw std::invalid_argument("ScrewThread: the world needs a " + std::string(type == mjEQ_CONNECT ? "connect" : "weld") + " '" +
                                  name + "' from body '" + bottle + "' to body '" + cap + "'");
    return e;
  };
  connect_[0] = find(connects + "_a", mjEQ_CONNECT);
  connect_[1] = find(connects + "_b", mjEQ_CONNECT);
  friction_ = find(connects + "_friction", mjEQ_WELD);
  if (params_.pitch_m <= 0 || params_.turns <= 0 || params_.stop_nm_per_rad < 0)
    throw std::invalid_argument("ScrewThread: pitch_m > 0, turns > 0 and stop_nm_per_rad >= 0 expected");
  engaged_ = true;
  engagements_ = 1;
  angle_ = raw_ = last_twist_ = 0.0;  // the world's rest pose is closed
  Activate(true);
  Aim();
}

double ScrewThread::off_rad() const { return params_.turns * 2.0 * M_PI; }

double ScrewThread::thread_start_offset_m() const { return params_.closed_offset_m + params_.pitch_m * params_.turns; }

Eigen::Isometry3d ScrewThread::CapInBottle() const {
  const mjData* d = sim_->data();
  return BodyPose(d, bottle_).inverse() * BodyPose(d, cap_);
}

double ScrewThread::TwistAboutAxis() const {
  // The twist of a swing-twist decomposition about z: unaffected by a small tilt.
  const Eigen::Quaterniond q(CapInBottle().linear());
  return 2.0 * std::atan2(q.z(), q.w());
}

void ScrewThread::Activate(bool on) {
  mjModel* m = sim_->model();
  for (int e : connect_) m->eq_active[e] = on ? 1 : 0;
  m->eq_active[friction_] = on ? 1 : 0;
}

void ScrewThread::Aim() {
  // Two points of the axis, 1 cm either side of the cap's centre, where the thread holds them.
  // Just engaged, the points start where the cap's axis was and blend onto the bottle's axis
  // (no snap on a cap brought back a little off).
  const double height = params_.closed_offset_m + params_.pitch_m * angle_ / (2.0 * M_PI);
  const double blend = std::clamp((sim_->data()->time - engaged_at_s_) / kSeatTime_s, 0.0, 1.0);
  for (int k = 0; k < 2; ++k) {
    const double a = k == 0 ? -0.01 : 0.01;
    const Eigen::Vector3d nominal(0.0, 0.0, height + a);
    const Eigen::Vector3d p = blend >= 1.0 ? nominal : Eigen::Vector3d((1.0 - blend) * (seat_from_ * Eigen::Vector3d(0, 0, a)) + blend * nominal);
    mjtNum* data = sim_->model()->eq_data + mjNEQDATA * connect_[k];
    data[0] = p.x(), data[1] = p.y(), data[2] = p.z();  // in the bottle's frame
    data[3] = 0.0, data[4] = 0.0, data[5] = a;           // in the cap's frame
  }
  // The friction weld aims where the cap is: no stiffness, only the damping of relative motion.
  const Eigen::Isometry3d X_BC = CapInBottle();
  const Eigen::Quaterniond q(X_BC.linear());
  mjtNum* data = sim_->model()->eq_data + mjNEQDATA * friction_;
  data[0] = data[1] = data[2] = 0.0;
  data[3] = X_BC.translation().x(), data[4] = X_BC.translation().y(), data[5] = X_BC.translation().z();
  data[6] = q.w(), data[7] = q.x(), data[8] = q.y(), data[9] = q.z();
}

void ScrewThread::Torque(double tau) {
  mjData* d = sim_->data();
  const Eigen::Vector3d axis = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * bottle_).col(2);
  Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * cap_ + 3) = tau * axis;
  Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * bottle_ + 3) = -tau * axis;
}

void ScrewThread::Step() {
  if (engaged_) {
    const double twist = TwistAboutAxis();
    raw_ += std::remainder(twist - last_twist_, 2.0 * M_PI);
    last_twist_ = twist;
    if (raw_ > off_rad() + 0.1) {  // off
      engaged_ = false;
      ever_off_ = true;
      armed_ = false;
      Activate(false);
      Torque(0.0);
      return;
    }
    angle_ = std::clamp(raw_, 0.0, off_rad());
    Torque(raw_ < 0.0 ? -params_.stop_nm_per_rad * raw_ : 0.0);
    Aim();
    return;
  }
  // Off: does the cap sit on the neck at the thread's start again?
  const Eigen::Isometry3d X_BC = CapInBottle();
  const Eigen::Vector3d p = X_BC.translation();
  const double tilt = std::acos(std::clamp(X_BC.linear()(2, 2), -1.0, 1.0));
  // It engages again only once it has been away from the neck (lifted off, the bottle taken away).
  if (!armed_) {
    armed_ = p.head<2>().norm() > 0.01 || std::abs(p.z() - thread_start_offset_m()) > 0.01;
    return;
  }
  if (p.head<2>().norm() <= params_.engage_lateral_m && tilt <= params_.engage_tilt_rad &&
      std::abs(p.z() - thread_start_offset_m()) <= params_.engage_window_m) {
    engaged_ = true;
    ++engagements_;
    last_twist_ = TwistAboutAxis();
    angle_ = raw_ = off_rad();
    engaged_at_s_ = sim_->data()->time;
    seat_from_ = X_BC;
    Activate(true);
    Aim();
  }
}

}  // namespace marionette
