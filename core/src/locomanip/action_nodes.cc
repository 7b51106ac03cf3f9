#include "marionette/core/locomanip/action_nodes.h"

#include <cmath>
#include <string>

namespace marionette::locomanip {
namespace {

using bt::InputPort;
using bt::NodeConfig;
using bt::NodeStatus;
using bt::PortsList;

// "min;max" as two numbers with min <= max.
bool ParseRange(const std::string& text, double* lo, double* hi) {
  const auto v = ParseNumberList(text);
  if (!v || v->size() != 2 || (*v)[0] > (*v)[1]) return false;
  *lo = (*v)[0];
  *hi = (*v)[1];
  return true;
}

class CapabilityAction final : public bt::StatefulActionNode {
 public:
  CapabilityAction(const std::string& name, const NodeConfig& config, CapabilityController* controller, Capability capability)
      : StatefulActionNode(name, config), controller_(controller), capability_(capability) {}

  static PortsList ProvidedPorts() {
    return {InputPort<std::string>("command_mode", std::string("Track"), "Track | Reach"),
            InputPort<std::string>("linear_mode", std::string("Set"), "Set | Keep | None"),
            InputPort<std::string>("angular_mode", std::string("None"), "Set | Keep | None"),
            InputPort<std::string>("goal_frame", std::string("laser_spot"), "frame to pursue (grippers: open | close)"),
            InputPort<std::string>("final_goal_distance", std::string("0;0;0"), "offset x;y;z in the base frame, m"),
            InputPort<std::string>("final_ref_orientation", std::string("0;0;0"), "roll;pitch;yaw (rad) or w;x;y;z"),
            InputPort<double>("linear_error_norm", 0.02, "m"),
            InputPort<double>("angular_error_norm", 0.05, "rad")};
  }

 private:
  NodeStatus OnStart() override {
    ActionRequest r;
    r.capability = capability_;
    const auto text = [&](const char* port) { return GetInput<std::string>(port).value(); };
    const auto command = ParseCommandMode(text("command_mode"));
    const auto linear = ParseAxisMode(text("linear_mode"));
    const auto angular = ParseAxisMode(text("angular_mode"));
    const auto offset = ParseVector3(text("final_goal_distance"));
    const auto orientation = ParseOrientation(text("final_ref_orientation"));
    if (!command) throw bt::NodeExecutionError(*this, "command_mode: expected Track or Reach");
    if (!linear || !angular) throw bt::NodeExecutionError(*this, "linear_mode/angular_mode: expected Set, Keep or None");
    if (!offset) throw bt::NodeExecutionError(*this, "final_goal_distance: expected \"x;y;z\"");
    if (!orientation) throw bt::NodeExecutionError(*this, "final_ref_orientation: expected \"roll;pitch;yaw\" or \"w;x;y;z\"");
    r.command_mode = *command;
    r.linear_mode = *linear;
    r.angular_mode = *angular;
    r.goal_frame = text("goal_frame");
    r.final_goal_distance = *offset;
    r.final_ref_orientation = *orientation;
    r.linear_error_norm = GetInput<double>("linear_error_norm").value();
    r.angular_error_norm = GetInput<double>("angular_error_norm").value();
    id_ = controller_->Submit(r);  // 0: refused (the request is invalid for this capability)
    return id_ == 0 ? NodeStatus::kFailure : NodeStatus::kRunning;
  }

  NodeStatus OnRunning() override {
    switch (controller_->Status(id_)) {
      case RequestStatus::kRunning: return NodeStatus::kRunning;
      case RequestStatus::kSucceeded: return NodeStatus::kSuccess;
      default: return NodeStatus::kFailure;
    }
  }

  void OnHalted() override {
    controller_->Abort(id_);
    id_ = 0;
  }

  CapabilityController* controller_;
  Capability capability_;
  int id_ = 0;
};

class GoalCondition : public bt::ConditionNode {
 public:
  GoalCondition(const std::string& name, const NodeConfig& config, CapabilityController* controller)
      : ConditionNode(name, config), controller_(controller) {}

 protected:
  bool Goal(Eigen::Vector3d* p_B) const { return controller_->GoalInBase(GetInput<std::string>("goal_frame").value(), p_B); }
  double squat_height() const { return controller_->squat_height(); }
  void Range(const char* port, double* lo, double* hi) const {
    if (!ParseRange(GetInput<std::string>(port).value(), lo, hi))
      throw bt::NodeExecutionError(*this, std::string(port) + ": expected \"min;max\" with min <= max");
  }

 private:
  CapabilityController* controller_;
};

class IsGoalInArmXYRange final : public GoalCondition {
 public:
  using GoalCondition::GoalCondition;
  static PortsList ProvidedPorts() {
    return {InputPort<std::string>("goal_frame", std::string("laser_spot"), ""),
            InputPort<std::string>("x_range", std::string("0.3;0.9"), "base frame, m"),
            InputPort<std::string>("y_range", std::string("-0.6;0.6"), "base frame, m")};
  }

 private:
  NodeStatus Tick() override {
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    Range("x_range", &x0, &x1);
    Range("y_range", &y0, &y1);
    Eigen::Vector3d p;
    return Goal(&p) && p.x() >= x0 && p.x() <= x1 && p.y() >= y0 && p.y() <= y1 ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }
};

class IsGoalInArmZRange final : public GoalCondition {
 public:
  using GoalCondition::GoalCondition;
  static PortsList ProvidedPorts() {
    return {InputPort<std::string>("goal_frame", std::string("laser_spot"), ""),
            InputPort<std::string>("z_range", std::string("0.7;1.5"), "m, height in the reference frame"),
            InputPort<std::string>("reference", std::string("base"),
                                   "base (height above the base frame) | squat (height above the squat frame: squatting moves the range)")};
  }

 private:
  NodeStatus Tick() override {
    double z0 = 0, z1 = 0;
    Range("z_range", &z0, &z1);
    const std::string reference = GetInput<std::string>("reference").value();
    if (reference != "base" && reference != "squat")
      throw bt::NodeExecutionError(*this, "reference: expected base or squat, got '" + reference + "'");
    Eigen::Vector3d p;
    if (!Goal(&p)) return NodeStatus::kFailure;
    const double z = reference == "squat" ? p.z() - squat_height() : p.z();
    return z >= z0 && z <= z1 ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }
};

class IsGoalInFront final : public GoalCondition {
 public:
  using GoalCondition::GoalCondition;
  static PortsList ProvidedPorts() {
    return {InputPort<std::string>("goal_frame", std::string("laser_spot"), ""),
            InputPort<double>("offset", 0.0, "rad, direction of the cone's axis"),
            InputPort<double>("yaw_error", 0.1, "rad, half-width of the cone")};
  }

 private:
  NodeStatus Tick() override {
    const double offset = GetInput<double>("offset").value(), half = GetInput<double>("yaw_error").value();
    Eigen::Vector3d p;
    if (!Goal(&p) || p.head<2>().norm() < 1e-6) return NodeStatus::kFailure;
    const double e = std::remainder(std::atan2(p.y(), p.x()) - offset, 2.0 * 3.14159265358979323846);
    return std::abs(e) <= half ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }
};

class UserRequesting final : public bt::ConditionNode {
 public:
  using ConditionNode::ConditionNode;
  static PortsList ProvidedPorts() {
    return {InputPort<std::string>("request", std::string("any"),
                                   "grasp | open | track | stop, compared with the blackboard's user_request; any: any "
                                   "request except stop and none")};
  }

 private:
  NodeStatus Tick() override {
    const std::string want = GetInput<std::string>("request").value();
    const auto have = config().blackboard->Get<std::string>("@user_request");
    if (!have) return NodeStatus::kFailure;
    const std::string& request = *have;
    if (want == "any") return !request.empty() && request != "none" && request != "stop" ? NodeStatus::kSuccess : NodeStatus::kFailure;
    return request == want ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }
};

}  // namespace

void RegisterLocomanipNodes(bt::Factory& factory, CapabilityController& controller) {
  for (int k = 0; k < kNumCapabilities; ++k) {
    const Capability c = static_cast<Capability>(k);
    factory.RegisterNodeType<CapabilityAction>(ToString(c), &controller, c);
  }
  factory.RegisterNodeType<IsGoalInArmXYRange>("IsGoalInArmXYRange", &controller);
  factory.RegisterNodeType<IsGoalInArmZRange>("IsGoalInArmZRange", &controller);
  factory.RegisterNodeType<IsGoalInFront>("IsGoalInFront", &controller);
  factory.RegisterNodeType<UserRequesting>("UserRequesting");
}

}  // namespace marionette::locomanip
