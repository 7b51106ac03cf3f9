#include "object_operator.h"

#include <cmath>
#include <limits>

#include "marionette/config/tpo_config.h"
#include "marionette/operator_input/csv_pose_source.h"
#include "marionette/operator_input/udp_pose_source.h"

namespace marionette {

VirtualForceParams SuitParams(const std::filesystem::path& tpo_yaml) {
  const TpoConfig c = LoadTpoConfig(tpo_yaml);
  VirtualForceParams p;
  p.k_cam = c.k_cam;
  p.dead_zone_m = c.dead_zone_m;
  p.filter_time_constant_s = c.filter_time_constant_s;
  p.stale_timeout_s = c.stale_timeout_s;
  p.R_BR = RotationFromRpy(c.operator_to_robot_rpy.x(), c.operator_to_robot_rpy.y(), c.operator_to_robot_rpy.z());
  return p;
}

ObjectOperator::ObjectOperator(const MissionOptions& options, const VirtualForceParams& suit, const BimanualConfig& config)
    : suit_(suit), config_(config) {
  if (options.operator_input.empty()) {
    auto person = std::make_unique<SimulatedOperator>(OperatorModelParams{}, options.seed * 7919 + 17);
    simulated_ = person.get();
    source_ = std::move(person);
  } else if (options.operator_input.rfind("udp:", 0) == 0) {
    UdpPoseSourceParams udp;
    std::string address;
    if (!ParseAddressPort(std::string_view(options.operator_input).substr(4), &address, &udp.port))
      throw std::invalid_argument("--operator " + options.operator_input + ": expected udp:PORT or udp:ADDRESS:PORT");
    if (!address.empty()) udp.bind_address = address;
    source_ = std::make_unique<UdpPoseSource>(udp);
  } else {
    source_ = std::make_unique<CsvPoseSource>(options.operator_input);
  }
  samples_.reserve(64);
  events_.reserve(16);
}

ObjectOperator::~ObjectOperator() = default;

void ObjectOperator::Observe(double now, const Eigen::Vector3d& object_W, const Eigen::Vector3d& base_pose) {
  if (!simulated_) return;
  OperatorView view;
  view.base_yaw = base_pose.z();
  view.R_WB = Eigen::AngleAxisd(base_pose.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  view.point_W = object_W;
  simulated_->Observe(now, InputSide::kRight, view);
  view.point_W = Eigen::Vector3d(base_pose.x(), base_pose.y(), 0.0);
  simulated_->Observe(now, InputSide::kLeft, view);
}

void ObjectOperator::SetBaseTarget(const Eigen::Vector2d& base_W) {
  if (!simulated_) return;
  WristGoal goal{WristGoal::Kind::kPoint, Eigen::Vector3d(base_W.x(), base_W.y(), 0.0)};
  goal.mask = Eigen::Vector3d(1, 1, 0);
  goal.min_pull_m = 0.03;
  simulated_->SetGoal(InputSide::kLeft, goal);
}

void ObjectOperator::SetTarget(const Eigen::Vector3d& target_W, const Eigen::Vector3d& mask) {
  if (!simulated_) return;
  WristGoal goal{WristGoal::Kind::kPoint, target_W};
  goal.mask = mask;
  goal.min_pull_m = 0.03;
  simulated_->SetGoal(InputSide::kRight, goal);
}

void ObjectOperator::ClearTarget() {
  if (!simulated_) return;
  simulated_->SetGoal(InputSide::kRight, WristGoal{});
  simulated_->SetGoal(InputSide::kLeft, WristGoal{});
}

double ObjectOperator::PerceivedError() const {
  return simulated_ ? simulated_->PerceivedError(InputSide::kRight) : std::numeric_limits<double>::infinity();
}

bool ObjectOperator::Poll(double now) {
  now_ = now;
  samples_.clear();
  events_.clear();
  const bool more = source_->Poll(now, &samples_, &events_);
  for (const WristPoseSample& s : samples_) UpdateVirtualForce(suit_, s.t, s.X_OI, &force_[Index(s.side)]);
  for (VirtualForceState& f : force_) CheckStale(suit_, now, &f);
  return more;
}

Eigen::Vector3d ObjectOperator::ObjectVelocity(const Eigen::Matrix3d& R_WB) const {
  const VirtualForceState& f = force_[Index(InputSide::kRight)];
  if (f.stale) return Eigen::Vector3d::Zero();
  Eigen::Vector3d v = R_WB * (config_.transport_gain * f.f_B);
  const double n = v.norm();
  if (n > config_.transport_max_speed) v *= config_.transport_max_speed / n;
  return v;
}

Eigen::Vector2d ObjectOperator::BaseVelocity(const Eigen::Matrix3d& R_WB) const {
  const VirtualForceState& f = force_[Index(InputSide::kLeft)];
  if (f.stale) return Eigen::Vector2d::Zero();
  const Eigen::Vector3d v = R_WB * (config_.base_gain * Eigen::Vector3d(f.f_B.x(), f.f_B.y(), 0.0));
  return v.head<2>();
}

}  // namespace marionette
