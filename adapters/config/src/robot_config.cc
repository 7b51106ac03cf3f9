#include "marionette/config/robot_config.h"

#include <set>
#include <stdexcept>

#include "yaml_fields.h"

namespace marionette {
namespace {

class Reader : public YamlFields {
 public:
  using YamlFields::YamlFields;
  using Sign = YamlFields::Sign;

  double Number(const YAML::Node& node, const std::string& field, bool positive) const {
    return YamlFields::Number(node, field, positive ? Sign::kPositive : Sign::kAny);
  }
  Eigen::VectorXd Vector(const YAML::Node& node, const std::string& field, std::size_t size, bool positive) const {
    return YamlFields::Vector(node, field, size, positive ? Sign::kPositive : Sign::kAny);
  }

  RobotConfig Read() {
    const YAML::Node root = LoadRoot();
    RobotConfig c;
    c.source = path();
    c.name = String(Required(root, "name", "name"), "name");
    c.root_body = String(Required(root, "root_body", "root_body"), "root_body");
    if (const YAML::Node base = root["base"]) {
      const YAML::Node joints = Required(base, "joints", "base.joints");
      if (!joints.IsSequence() || joints.size() != 3) Fail(joints, "base.joints", "expected [x joint, y joint, yaw joint]");
      for (int i = 0; i < 3; ++i) c.base_joints[i] = String(joints[i], "base.joints");
      c.base_velocity = Vector(Required(base, "max_velocity", "base.max_velocity"), "base.max_velocity", 3, true);
      c.base_acceleration =
          Vector(Required(base, "max_acceleration", "base.max_acceleration"), "base.max_acceleration", 3, true);
    }
    if (const YAML::Node gripper = root["gripper"]) {
      c.gripper_joint = String(Required(gripper, "joint", "gripper.joint"), "gripper.joint");
      c.gripper_closed = Number(Required(gripper, "closed", "gripper.closed"), "gripper.closed", false);
      c.gripper_open = Number(Required(gripper, "open", "gripper.open"), "gripper.open", false);
      if (c.gripper_open == c.gripper_closed) Fail(gripper, "gripper", "open and closed must differ");
    }
    const YAML::Node joints = Required(root, "joints", "joints");
    if (!joints.IsSequence() || joints.size() == 0) Fail(joints, "joints", "expected a non-empty list");
    std::set<std::string> names;
    for (std::size_t i = 0; i < joints.size(); ++i) {
      const YAML::Node j = joints[i];
      const std::string field = "joints[" + std::to_string(i) + "]";
      JointConfig jc;
      jc.name = String(Required(j, "name", field + ".name"), field + ".name");
      if (!names.insert(jc.name).second) Fail(j, field + ".name", "duplicate joint '" + jc.name + "'");
      jc.velocity = Number(Required(j, "velocity", field + ".velocity"), field + ".velocity", true);
      jc.acceleration = Number(Required(j, "acceleration", field + ".acceleration"), field + ".acceleration", true);
      jc.kp = Number(Required(j, "kp", field + ".kp"), field + ".kp", true);
      jc.kd = Number(Required(j, "kd", field + ".kd"), field + ".kd", false);
      if (const YAML::Node ik = j["ik"]) {
        try {
          jc.ik = ik.as<bool>();
        } catch (const YAML::Exception&) {
          Fail(ik, field + ".ik", "'" + Scalar(ik) + "' is not true/false");
        }
      }
      c.joints.push_back(jc);
    }
    if (const YAML::Node sensors = root["torque_sensors"]) {
      if (!sensors.IsMap()) Fail(sensors, "torque_sensors", "expected a mapping {noise_std, bias_max, resolution}");
      for (const auto& item : sensors) {
        const std::string key = item.first.as<std::string>();
        const std::string field = "torque_sensors." + key;
        const double value = YamlFields::Number(item.second, field, Sign::kNonNegative);
        if (key == "noise_std") {
          c.torque_sensor_noise_std = value;
        } else if (key == "bias_max") {
          c.torque_sensor_bias_max = value;
        } else if (key == "resolution") {
          c.torque_sensor_resolution = value;
        } else {
          Fail(item.first, field, "unknown key, expected noise_std, bias_max or resolution (N·m)");
        }
      }
    }
    if (const YAML::Node postures = root["postures"]) {
      if (!postures.IsMap()) Fail(postures, "postures", "expected a mapping name -> list of joint values");
      for (const auto& item : postures) {
        const std::string name = item.first.as<std::string>();
        c.postures[name] = Vector(item.second, "postures." + name, c.joints.size(), false);
      }
    }
    if (const YAML::Node ee = root["end_effectors"]) {
      if (!ee.IsMap()) Fail(ee, "end_effectors", "expected a mapping name -> {site: ...}");
      for (const auto& item : ee) {
        const std::string name = item.first.as<std::string>();
        c.end_effectors[name].site = String(Required(item.second, "site", "end_effectors." + name + ".site"),
                                            "end_effectors." + name + ".site");
      }
    }
    if (const YAML::Node sc = root["self_collision"]) {
      if (sc["safe_distance"]) c.self_collision_safe_distance = Number(sc["safe_distance"], "self_collision.safe_distance", false);
      if (sc["activation"]) c.self_collision_activation = Number(sc["activation"], "self_collision.activation", true);
      if (sc["gain"]) c.self_collision_gain = Number(sc["gain"], "self_collision.gain", true);
      if (const YAML::Node obstacles = sc["static_obstacles"]) {
        try {
          c.avoid_static_obstacles = obstacles.as<bool>();
        } catch (const YAML::Exception&) {
          Fail(obstacles, "self_collision.static_obstacles", "'" + Scalar(obstacles) + "' is not true/false");
        }
      }
      if (c.self_collision_activation <= c.self_collision_safe_distance)
        Fail(sc, "self_collision", "activation must be larger than safe_distance");
    }
    if (const YAML::Node ik = root["ik"]) {
      if (ik["damping"]) c.ik_damping = Number(ik["damping"], "ik.damping", true);
      if (ik["singular_threshold"]) c.ik_singular_threshold = Number(ik["singular_threshold"], "ik.singular_threshold", true);
      if (ik["position_margin"]) c.position_margin = Number(ik["position_margin"], "ik.position_margin", false);
      if (ik["velocity_fraction"]) {
        c.velocity_fraction = Number(ik["velocity_fraction"], "ik.velocity_fraction", true);
        if (c.velocity_fraction > 1.0) Fail(ik["velocity_fraction"], "ik.velocity_fraction", "expected a value in (0, 1]");
      }
    }
    return c;
  }

};

}  // namespace

const JointConfig* RobotConfig::FindJoint(const std::string& joint_name) const {
  for (const JointConfig& j : joints)
    if (j.name == joint_name) return &j;
  return nullptr;
}

int RobotConfig::JointIndex(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == joint_name) return static_cast<int>(i);
  throw std::invalid_argument("robot config " + source.string() + ": no joint '" + joint_name + "'");
}

const Eigen::VectorXd& RobotConfig::Posture(const std::string& posture_name) const {
  const auto it = postures.find(posture_name);
  if (it == postures.end())
    throw std::invalid_argument(source.string() + ": postures: no posture named '" + posture_name + "'");
  return it->second;
}

RobotConfig LoadRobotConfig(const std::filesystem::path& path) { return Reader(path).Read(); }

}  // namespace marionette
