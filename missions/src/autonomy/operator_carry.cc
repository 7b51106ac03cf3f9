#include "operator_carry.h"

#include <cmath>

namespace marionette {
namespace {

constexpr double kRaised = 0.02;        // m: at the carrying height
constexpr double kNearTarget = 0.12;    // m: the base has brought the object this near
constexpr double kArrived = 0.015;      // m, the person's "it is there"
constexpr double kArrivedHold_s = 0.5;
constexpr double kSwingSettle_s = 2.0;  // s held still before the put-down

}  // namespace

bool OperatorCarry(BimanualGraspPhases* grasp, ObjectOperator* person, BimanualRig* rig,
                   const OperatorCarryPlan& plan) {
  SimulatedRobot& robot = rig->robot();
  const double& now = robot.sim().data()->time;
  const Eigen::Vector3d& to = plan.carry_to;
  const Eigen::Vector2d from_base = plan.object().head<2>() - robot.state().base_pose.head<2>();
  auto velocity = [&] {
    person->Poll(now);
    const Eigen::Vector3d v = person->ObjectVelocity(rig->R_WB());
    if (plan.object_velocity) *plan.object_velocity = v;
    return v;
  };
  auto base_velocity = [&] {
    Eigen::Vector2d v = person->BaseVelocity(rig->R_WB());
    if (v.norm() > plan.max_base_speed) v *= plan.max_base_speed / v.norm();
    return v;
  };
  if (plan.carrying) *plan.carrying = true;
  if (plan.raise_first) {
    person->SetTarget(to, Eigen::Vector3d(0, 0, 1));
    grasp->Carry("raise it", 30.0, velocity,
                 [&] { return person->simulated() && std::abs(to.z() - plan.object().z()) < kRaised; });
    person->ClearTarget();
  }
  if ((to - plan.object()).head<2>().norm() > kNearTarget) {
    person->SetBaseTarget(to.head<2>() - from_base);
    grasp->Carry("drive the base towards the target", 60.0, velocity,
                 [&] { return person->simulated() && (to - plan.object()).head<2>().norm() < kNearTarget; },
                 base_velocity);
    person->ClearTarget();
  }
  person->SetTarget(to);
  double arrived_since = -1.0;
  grasp->Carry(
      "carry over the target", 60.0, velocity,
      [&] {
        if (!person->simulated()) return false;  // a recording ends the carry when it ends (timeout)
        const bool there = person->PerceivedError() < kArrived;
        if (!there) arrived_since = -1.0;
        else if (arrived_since < 0) arrived_since = now;
        return there && now - arrived_since >= kArrivedHold_s;
      },
      base_velocity);
  if (plan.carrying) *plan.carrying = false;
  grasp->HoldStill("let it stop swinging", kSwingSettle_s);
  person->SetTarget(to, Eigen::Vector3d(1, 1, 0));
  grasp->PutDown(velocity, plan.release_hand_z);
  person->ClearTarget();
  if (plan.object_velocity) plan.object_velocity->setZero();
  return grasp->Release();
}

}  // namespace marionette
