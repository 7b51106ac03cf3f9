#include "bimanual_grasp_phases.h"

#include <algorithm>
#include <cmath>

namespace marionette {
namespace {

constexpr double kSideGap = 0.02;          // m between each hand and its face before the squeeze
constexpr double kSideTolerance = 0.01;    // m: near enough to the faces (the squeeze closes the rest)
constexpr double kAheadClearance = 0.15;   // m in front of the object's face while widening
constexpr double kHeightTolerance = 0.03;  // m, the hands' height at the sides (the faces are tall)
constexpr double kLiftSpeed = 0.04;        // m/s
constexpr double kLowerSpeed = 0.03;       // m/s
constexpr double kOpenSpeed = 0.05;        // m/s
constexpr double kSettled = 0.03;          // the squeeze has settled within this of f̄ ...
constexpr double kSettledMin_n = 0.3;      // ... or within this (light objects)
constexpr double kSettleHold_s = 0.5;      // ... for this long
constexpr double kReachedHold_s = 0.3;     // the initial squeeze is held this long before lifting
constexpr double kPressShare = 0.5;        // press it flat: stop when the support pushes this of m̄ g
constexpr double kPressDepth = 0.05;       // ... or the hands went this far down
constexpr double kPressSpeed = 0.02;       // m/s
constexpr double kRestingShare = 0.1;      // put down: the hands carry less than this of m̄ g (an object
                                           // landing on an edge turns flat first)

Eigen::Vector3d Clamp(const Eigen::Vector3d& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm ? Eigen::Vector3d(v * (max_norm / n)) : v;
}

// Runs while `condition` holds for `hold_s` (true) — a debounced test, one per phase.
class Debounce {
 public:
  explicit Debounce(double hold_s) : hold_s_(hold_s) {}
  bool Update(bool condition, double now) {
    if (!condition) since_ = -1.0;
    else if (since_ < 0) since_ = now;
    return condition && now - since_ >= hold_s_;
  }

 private:
  double hold_s_, since_ = -1.0;
};

}  // namespace

BimanualGraspPhases::BimanualGraspPhases(BimanualRig* rig, const Eigen::Vector3d& half_size, double initial_force_n,
                                         double grasp_above, int marker_id)
    : rig_(rig),
      half_size_(half_size),
      grasp_above_(grasp_above),
      marker_id_(marker_id),
      initial_force_(initial_force_n),
      f_target_(initial_force_n),
      law_(rig->config().grasp),
      estimator_(rig->config().grasp.gravity) {}

Eigen::Vector2d BimanualGraspPhases::NormalForces() const {
  const Eigen::Matrix3d R = ObjectFrame(rig_->left_position(), rig_->right_position());
  return Eigen::Vector2d(rig_->left_force().dot(R.col(1)), -rig_->right_force().dot(R.col(1)));
}

void BimanualGraspPhases::Squeeze(BimanualCommand* c, const Eigen::Vector3d& xdot, bool stiff) {
  const HandVelocities v = law_.Velocities(xdot, f_target_, rig_->left_force(), rig_->right_force(),
                                           rig_->left_position(), rig_->right_position(), rig_->R_WB(), stiff);
  c->left = v.left;
  c->right = v.right;
  c->hold_orientation = true;  // held with feedback while the object is in the hands
}

bool BimanualGraspPhases::Approach(const std::string& name, double ahead, double gap, double speed, double tolerance) {
  const BimanualConfig& cfg = rig_->config();
  return rig_->RunPhase(name, 25.0, [&](BimanualCommand* c) {
    const Eigen::Vector3d centre = object_->centre_W + Eigen::Vector3d(0, 0, grasp_above_) - ahead * rig_->R_WB().col(0);
    const Eigen::Vector3d& axis = object_->grasp_axis_W;
    const Eigen::Vector3d x_B = rig_->R_WB().col(0);
    const Eigen::Vector3d gl = centre + axis * (half_size_.y() + cfg.left_contact_offset_m + gap) - x_B * cfg.left_contact_ahead_m;
    const Eigen::Vector3d gr = centre - axis * (half_size_.y() + cfg.right_contact_offset_m + gap) - x_B * cfg.right_contact_ahead_m;
    const Eigen::Vector3d el = gl - rig_->left_position(), er = gr - rig_->right_position();
    auto there = [&](const Eigen::Vector3d& e) { return e.head<2>().norm() < tolerance && std::abs(e.z()) < kHeightTolerance; };
    if (there(el) && there(er)) return true;
    *c = rig_->SplitWithVtr(Clamp(cfg.approach_gain * el, speed), Clamp(cfg.approach_gain * er, speed));
    return false;
  });
}

bool BimanualGraspPhases::FindAndReach() {
  int cycle = 0;
  rig_->RunPhase("find the marker", 3.0, [&](BimanualCommand*) {
    if (cycle++ % 50 == 0) object_ = rig_->LookForObject(half_size_, marker_id_);
    return object_ && object_->detections >= 5;
  });
  if (!object_) return false;
  const BimanualConfig& cfg = rig_->config();
  // Widen first, in front of the object; then forward beside it; then in to its faces.
  Approach("open the arms in front of the object", half_size_.x() + kAheadClearance, cfg.widen_m, cfg.approach_speed, 0.03);
  Approach("hands wide of the object's sides", 0.0, cfg.widen_m, cfg.approach_speed, 0.015);
  // Zero the force estimate here, the hands surely free (sensor bias, model error at about
  // the grasp posture): at the faces a hand whose shape does not follow a turned object may
  // already touch it.
  rig_->Hold("settle the hands", 0.6);
  rig_->TareForces();
  return Approach("hands at the object's sides", 0.0, kSideGap, 0.5 * cfg.approach_speed, kSideTolerance);
}

bool BimanualGraspPhases::Grasp() {
  f_target_ = initial_force_;
  Debounce reached(kReachedHold_s);
  const double& now = rig_->robot().sim().data()->time;
  rig_->RunPhase("squeeze to the initial force", 10.0, [&](BimanualCommand* c) {
    if (reached.Update(NormalForces().minCoeff() >= 0.95 * f_target_, now)) return true;
    Squeeze(c, Eigen::Vector3d::Zero(), false);
    return false;
  });
  law_.Start(rig_->left_position(), rig_->right_position(), rig_->R_WB());
  const double z0 = 0.5 * (rig_->left_position().z() + rig_->right_position().z());
  rig_->RunPhase("lift", 5.0, [&](BimanualCommand* c) {
    if (0.5 * (rig_->left_position().z() + rig_->right_position().z()) - z0 >= rig_->config().lift_m) return true;
    Squeeze(c, Eigen::Vector3d(0, 0, kLiftSpeed), true);
    return false;
  });
  const double until = now + 0.5;
  return rig_->RunPhase("let it settle in the hands", 1.5, [&](BimanualCommand* c) {
    Squeeze(c, Eigen::Vector3d::Zero(), true);
    return now >= until;
  });
}

bool BimanualGraspPhases::Weigh() {
  estimator_.Reset();
  weighing_ = true;
  const int samples = rig_->config().mass_samples;
  const bool ok = rig_->RunPhase("estimate the mass", 2.0 + samples * rig_->robot().dt(), [&](BimanualCommand* c) {
    estimator_.Add(rig_->left_force(), rig_->right_force());
    Squeeze(c, Eigen::Vector3d::Zero(), true);
    return estimator_.samples() >= samples;
  });
  weighing_ = false;
  return ok;
}

bool BimanualGraspPhases::SqueezeAsRequired() {
  const BimanualConfig& cfg = rig_->config();
  f_required_ = RequiredGraspForce(cfg.grasp, estimator_.mass_kg());
  const double& now = rig_->robot().sim().data()->time;
  const double start = now;
  Debounce settled(kSettleHold_s);
  const bool ok = rig_->RunPhase("squeeze with the required force", cfg.force_ramp_s + 20.0, [&](BimanualCommand* c) {
    const double s = cfg.force_ramp_s > 0 ? std::min(1.0, (now - start) / cfg.force_ramp_s) : 1.0;
    f_target_ = initial_force_ + s * (f_required_ - initial_force_);
    const double error = (NormalForces().array() - f_required_).abs().maxCoeff();
    holding_at_target_ = s >= 1.0 && error <= std::max(kSettled * f_required_, kSettledMin_n);
    if (settled.Update(holding_at_target_, now)) return true;
    Squeeze(c, Eigen::Vector3d::Zero(), true);
    return false;
  });
  holding_at_target_ = false;
  return ok;
}

bool BimanualGraspPhases::Carry(const std::string& name, double timeout_s, const std::function<Eigen::Vector3d()>& velocity,
                                const std::function<bool()>& done, const std::function<Eigen::Vector2d()>& base_velocity) {
  holding_at_target_ = true;
  const bool ok = rig_->RunPhase(name, timeout_s, [&](BimanualCommand* c) {
    if (done()) return true;
    // ẋ* = W ẋ with the worse arm's weight per axis, ν = (I − W) ẋ to the base (planar).
    const Eigen::Matrix3d R = rig_->R_WB();
    const Eigen::Vector3d xdot_B = R.transpose() * velocity();
    const Eigen::Vector3d w = rig_->left_weights().cwiseMin(rig_->right_weights());
    const VtrSplit split = SplitByVtr(w, xdot_B);
    Eigen::Vector3d nu_B = split.base;
    const double nu_z = nu_B.z();
    nu_B.z() = 0.0;  // the pelvis stays: z goes to the arms
    const Eigen::Vector3d arm_W = R * (split.arm + Eigen::Vector3d(0, 0, nu_z));
    Eigen::Vector3d nu_W = R * nu_B;
    if (base_velocity) nu_W.head<2>() += base_velocity();
    Squeeze(c, arm_W + nu_W, true);
    c->base_xy = nu_W.head<2>();
    return false;
  });
  holding_at_target_ = false;
  return ok;
}

bool BimanualGraspPhases::HoldStill(const std::string& name, double seconds) {
  const double& now = rig_->robot().sim().data()->time;
  const double until = now + seconds;
  return rig_->RunPhase(name, seconds + 1.0, [&](BimanualCommand* c) {
    Squeeze(c, Eigen::Vector3d::Zero(), true);
    return now >= until;
  });
}

bool BimanualGraspPhases::PutDown(const std::function<Eigen::Vector3d()>& guide, double lowest_hand_z) {
  Debounce resting(0.1);
  const double& now = rig_->robot().sim().data()->time;
  const double weight = estimator_.mass_kg() * rig_->config().grasp.gravity;
  auto down = [&](BimanualCommand* c, double speed) {
    Eigen::Vector3d xdot(0, 0, -speed);
    if (guide) xdot.head<2>() += guide().head<2>();
    Squeeze(c, xdot, true);
  };
  auto load = [&] { return -(rig_->left_force().z() + rig_->right_force().z()); };
  rig_->RunPhase("put it down", 15.0, [&](BimanualCommand* c) {
    if (resting.Update(load() < kRestingShare * weight, now)) return true;
    if (std::min(rig_->left_position().z(), rig_->right_position().z()) <= lowest_hand_z) return true;
    down(c, kLowerSpeed);
    return false;
  });
  // Into a deep container the hands let go from here: pressing a block that hangs tilted flat
  // would push the hands into the walls; let go, it tips flat by itself.
  if (std::isfinite(lowest_hand_z)) return true;
  // Held at two points an object may hang tilted about the grip axis and land on an edge: the
  // hands go on down (it pivots flat on the support) until they would have to slide down its
  // faces (the support pushes back with more than kPressShare of its weight) or kPressDepth.
  const double z0 = rig_->left_position().z() + rig_->right_position().z();
  return rig_->RunPhase("press it flat", 4.0, [&](BimanualCommand* c) {
    const double lowered = 0.5 * (z0 - rig_->left_position().z() - rig_->right_position().z());
    if (-load() > kPressShare * weight || lowered >= kPressDepth) return true;
    down(c, kPressSpeed);
    return false;
  });
}

bool BimanualGraspPhases::Release() {
  const double& now = rig_->robot().sim().data()->time;
  const double until = now + 1.5;
  rig_->RunPhase("let go", 2.5, [&](BimanualCommand* c) {
    const Eigen::Matrix3d R = ObjectFrame(rig_->left_position(), rig_->right_position());
    c->left = kOpenSpeed * R.col(1);
    c->right = -kOpenSpeed * R.col(1);
    return now >= until;
  });
  return rig_->Hold("hands still", 1.0);
}

}  // namespace marionette
