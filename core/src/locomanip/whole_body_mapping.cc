#include "marionette/core/locomanip/whole_body_mapping.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace marionette::locomanip {
namespace {

void CheckIndex(int q, int n, const char* what, bool optional) {
  if ((q < 0 && !optional) || q >= n)
    throw std::invalid_argument(std::string("WholeBodyMapping: ") + what + " index " + std::to_string(q) +
                                " outside the model's " + std::to_string(n) + " joints");
}

}  // namespace

WholeBodyMapping::WholeBodyMapping(const KinematicModel& model, WholeBodyMap map)
    : model_(model), map_(std::move(map)), prescribed_qdot_(Eigen::VectorXd::Zero(model.num_q())),
      J_(6, model.num_q()) {
  const int n = model.num_q();
  for (int q : map_.base_q) CheckIndex(q, n, "base", true);
  CheckIndex(map_.pelvis_q, n, "pelvis", true);
  CheckIndex(map_.head_pitch_q, n, "head pitch", true);
  for (int side = 0; side < 2; ++side) {
    for (int q : map_.arm_q[side]) CheckIndex(q, n, "arm joint", false);
    if (map_.ee_link[side] >= model.num_links())
      throw std::invalid_argument("WholeBodyMapping: end-effector link outside the model");
  }
  for (int q : map_.held_q) CheckIndex(q, n, "held joint", false);
}

void WholeBodyMapping::Apply(const CapabilityController& controller, double base_yaw, WholeBodyController* wbc) {
  prescribed_qdot_.setZero();
  auto prescribe = [&](int q, double qdot) {
    if (q < 0) return;
    const double v = std::isfinite(qdot) ? qdot : 0.0;
    prescribed_qdot_[q] = v;
    wbc->PrescribeJointVelocity(q, v);
  };
  // Base: planar or yaw (never both: the controller preempts), else held.
  const CapabilityCommand& planar = controller.Command(Capability::kBasePlanar);
  const CapabilityCommand& yaw = controller.Command(Capability::kBaseYaw);
  const CapabilityCommand* base = planar.active ? &planar : (yaw.active ? &yaw : nullptr);
  double vx = 0, vy = 0, wz = 0;
  if (base) {
    vx = base->twist_B[0];
    vy = base->twist_B[1];
    wz = base->twist_B[5];
  }
  const double c = std::cos(base_yaw), s = std::sin(base_yaw);
  prescribe(map_.base_q[0], c * vx - s * vy);
  prescribe(map_.base_q[1], s * vx + c * vy);
  prescribe(map_.base_q[2], wz);
  const CapabilityCommand& squat = controller.Command(Capability::kSquat);
  prescribe(map_.pelvis_q, squat.active ? squat.rate : 0.0);
  const CapabilityCommand& gaze = controller.Command(Capability::kGaze);
  prescribe(map_.head_pitch_q, gaze.active ? gaze.rate : 0.0);
  for (int q : map_.held_q) prescribe(q, 0.0);

  const Capability arms[2] = {Capability::kLeftArm, Capability::kRightArm};
  for (int side = 0; side < 2; ++side) {
    const CapabilityCommand& arm = controller.Command(arms[side]);
    if (!arm.active || map_.ee_link[side] < 0) {
      for (int q : map_.arm_q[side]) prescribe(q, 0.0);
    }
  }
  Eigen::Matrix3d R_WB;
  R_WB << c, -s, 0, s, c, 0, 0, 0, 1;
  for (int side = 0; side < 2; ++side) {
    const CapabilityCommand& arm = controller.Command(arms[side]);
    if (!arm.active || map_.ee_link[side] < 0) continue;
    // The end-effector's motion from the prescribed joints (base, squat, torso), world frame.
    PointJacobian(model_, wbc->data(), map_.ee_link[side], map_.p_LE[side], J_);
    const Eigen::Matrix<double, 6, 1> carried = J_ * prescribed_qdot_;
    CartesianTask task;
    task.priority = map_.arm_task_priority;
    task.link = map_.ee_link[side];
    task.p_LP = map_.p_LE[side];
    task.R_RT = R_WB;
    task.velocity.head<3>() = R_WB.transpose() * carried.head<3>() + arm.twist_B.head<3>();
    task.velocity.tail<3>() = R_WB.transpose() * carried.tail<3>() + arm.twist_B.tail<3>();
    for (int k = 0; k < 6; ++k) task.weights[k] = arm.constrained[k] ? 1.0 : 0.0;
    wbc->ik().AddTask(task);
  }
}

}  // namespace marionette::locomanip
