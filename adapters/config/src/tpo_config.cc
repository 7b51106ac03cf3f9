#include "marionette/config/tpo_config.h"

#include <set>
#include <stdexcept>

#include "yaml_fields.h"

namespace marionette {
namespace {

class TpoReader : public YamlFields {
 public:
  using YamlFields::YamlFields;

  double Positive(const YAML::Node& node, const std::string& field) const { return Number(node, field, Sign::kPositive); }
  double NonNegative(const YAML::Node& node, const std::string& field) const {
    return Number(node, field, Sign::kNonNegative);
  }
  std::string Text(const YAML::Node& node, const std::string& field) const { return String(node, field, true); }
  template <int N>
  Eigen::Matrix<double, N, 1> Fixed(const YAML::Node& node, const std::string& field) const {
    return Vector(node, field, N);
  }
  TpoAdmittanceConfig Admittance(const YAML::Node& node, const std::string& field, TpoAdmittanceConfig a) const {
    if (!node.IsMap()) Fail(node, field, "expected {mass, stiffness, damping}");
    for (const auto& item : node) {
      const std::string key = item.first.as<std::string>();
      if (key == "mass") a.mass = Positive(item.second, field + ".mass");
      else if (key == "stiffness") a.stiffness = NonNegative(item.second, field + ".stiffness");
      else if (key == "damping") a.damping = NonNegative(item.second, field + ".damping");
      else Fail(item.first, field, "unknown key '" + key + "' (expected mass, stiffness, damping)");
    }
    return a;
  }

  TpoVtrConfig Vtr(const YAML::Node& node, const std::set<std::string>& names) const {
    TpoVtrConfig v;
    v.present = true;
    v.line = node.Mark().line + 1;
    if (!node.IsMap()) Fail(node, "vtr", "expected a mapping (enabled, control_points, d, delta, ...)");
    for (const auto& item : node) {
      const std::string key = item.first.as<std::string>();
      const std::string field = "vtr." + key;
      const YAML::Node value = item.second;
      if (key == "enabled") {
        v.enabled = Bool(value, field);
      } else if (key == "control_points") {
        if (!value.IsSequence() || value.size() == 0) Fail(value, field, "expected a non-empty list of control point names");
        for (std::size_t k = 0; k < value.size(); ++k) {
          const std::string name = Text(value[k], field);
          if (!names.count(name)) Fail(value[k], field, "'" + name + "' is not a control point");
          v.control_points.push_back(name);
        }
      } else if (key == "d") {
        v.d = Vector(value, field, 3, Sign::kNonNegative);
      } else if (key == "delta") {
        v.delta = Vector(value, field, 3, Sign::kPositive);
      } else if (key == "normalised") {
        v.normalised = Bool(value, field);
      } else if (key == "base_gain") {
        v.base_gain = Vector(value, field, 3, Sign::kNonNegative);
      } else if (key == "planar_control_point" || key == "height_control_point") {
        const std::string name = Text(value, field);
        if (!names.count(name)) Fail(value, field, "'" + name + "' is not a control point");
        (key == "planar_control_point" ? v.planar_control_point : v.height_control_point) = name;
      } else {
        Fail(item.first, "vtr", "unknown key '" + key +
                                    "' (expected enabled, control_points, d, delta, normalised, base_gain, "
                                    "planar_control_point, height_control_point)");
      }
    }
    if (v.control_points.empty()) Fail(node, "vtr.control_points", "missing (the end-effectors to shape)");
    const char* axis[3] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
      if (v.d[i] - v.delta[i] < 0)
        Fail(node["d"] ? node["d"] : node, "vtr.d", std::string("d.") + axis[i] + " - delta." + axis[i] +
                                                        " < 0 (expected d >= delta: a VTR is never negative)");
      if (v.normalised && v.d[i] + v.delta[i] > 1)
        Fail(node["d"] ? node["d"] : node, "vtr.d", std::string("d.") + axis[i] + " + delta." + axis[i] +
                                                        " > 1 (expected thresholds within [0, 1] with normalised: true)");
    }
    return v;
  }

  bool Bool(const YAML::Node& node, const std::string& field) const {
    if (node.IsScalar()) {
      const std::string& t = node.Scalar();
      if (t == "true") return true;
      if (t == "false") return false;
    }
    Fail(node, field, "'" + Scalar(node) + "', expected true or false");
  }

  TpoConfig Read() {
    const YAML::Node root = LoadRoot();
    TpoConfig c;
    c.source = path();
    if (const YAML::Node suit = root["suit"]) {
      if (suit["k_cam"]) c.k_cam = Positive(suit["k_cam"], "suit.k_cam");
      if (suit["dead_zone_m"]) c.dead_zone_m = NonNegative(suit["dead_zone_m"], "suit.dead_zone_m");
      if (suit["filter_time_constant_s"])
        c.filter_time_constant_s = NonNegative(suit["filter_time_constant_s"], "suit.filter_time_constant_s");
      if (suit["stale_timeout_s"]) c.stale_timeout_s = Positive(suit["stale_timeout_s"], "suit.stale_timeout_s");
      if (suit["operator_to_robot_rpy"]) c.operator_to_robot_rpy = Fixed<3>(suit["operator_to_robot_rpy"], "suit.operator_to_robot_rpy");
    }
    if (root["stop_time_s"]) c.stop_time_s = Positive(root["stop_time_s"], "stop_time_s");
    if (!root["base_link"]) Fail(root, "base_link", "missing (expected the link whose yaw defines the base frame)");
    c.base_link = Text(root["base_link"], "base_link");
    const YAML::Node initial = root["initial_control_points"];
    if (!initial || !initial.IsMap() || !initial["left"] || !initial["right"])
      Fail(initial ? initial : root, "initial_control_points", "expected {left: NAME, right: NAME}");
    c.initial_control_point = {Text(initial["left"], "initial_control_points.left"),
                               Text(initial["right"], "initial_control_points.right")};
    if (const YAML::Node adm = root["admittance"]) {
      if (adm["default"]) c.admittance_default = Admittance(adm["default"], "admittance.default", c.admittance_default);
      if (const YAML::Node joints = adm["joints"]) {
        if (!joints.IsMap()) Fail(joints, "admittance.joints", "expected a mapping joint -> {mass, stiffness, damping}");
        for (const auto& item : joints) {
          const std::string name = item.first.as<std::string>();
          c.admittance_joints[name] = Admittance(item.second, "admittance.joints." + name, c.admittance_default);
        }
      }
      if (adm["equilibrium"]) c.equilibrium_posture = Text(adm["equilibrium"], "admittance.equilibrium");
    }
    const YAML::Node cps = root["control_points"];
    if (!cps || !cps.IsSequence() || cps.size() == 0)
      Fail(cps ? cps : root, "control_points", "expected a non-empty list");
    std::set<std::string> names;
    for (std::size_t i = 0; i < cps.size(); ++i) {
      const YAML::Node n = cps[i];
      const std::string field = "control_points[" + std::to_string(i) + "]";
      TpoControlPointConfig cp;
      cp.line = n.Mark().line + 1;
      if (!n["name"]) Fail(n, field + ".name", "missing");
      cp.name = Text(n["name"], field + ".name");
      if (!names.insert(cp.name).second) Fail(n["name"], field + ".name", "duplicate control point '" + cp.name + "'");
      if (!n["kind"]) Fail(n, field + ".kind", "missing (expected postural or cartesian)");
      const std::string kind = Text(n["kind"], field + ".kind");
      if (kind != "postural" && kind != "cartesian")
        Fail(n["kind"], field + ".kind", "'" + kind + "', expected postural or cartesian");
      cp.cartesian = kind == "cartesian";
      if (n["site"]) cp.site = Text(n["site"], field + ".site");
      if (n["link"]) cp.link = Text(n["link"], field + ".link");
      if (cp.site.empty() == cp.link.empty()) Fail(n, field, "give exactly one of 'site' or 'link'");
      if (n["point"]) cp.point = Fixed<3>(n["point"], field + ".point");
      const YAML::Node joints = n["joints"];
      if (!joints || !joints.IsSequence() || joints.size() == 0)
        Fail(joints ? joints : n, field + ".joints", "expected a non-empty list of joint names");
      for (std::size_t k = 0; k < joints.size(); ++k) cp.joints.push_back(Text(joints[k], field + ".joints"));
      if (n["twin"]) cp.twin = Text(n["twin"], field + ".twin");
      if (cp.cartesian) {
        if (n["linear_gain"]) cp.linear_gain = Fixed<3>(n["linear_gain"], field + ".linear_gain");
        if (n["yaw_gain"]) cp.yaw_gain = Number(n["yaw_gain"], field + ".yaw_gain");
        if (!n["task_rows"]) Fail(n, field + ".task_rows", "missing (6 weights: linear x y z, angular x y z)");
        cp.task_rows = Fixed<6>(n["task_rows"], field + ".task_rows");
        if (cp.linear_gain.isZero() && cp.yaw_gain == 0.0) Fail(n, field, "a Cartesian control point needs a gain");
      }
      c.control_points.push_back(cp);
    }
    for (const TpoControlPointConfig& cp : c.control_points)
      if (!cp.twin.empty() && !names.count(cp.twin))
        throw std::invalid_argument(path().string() + ":" + std::to_string(cp.line) + ": control point '" + cp.name +
                                    "': twin '" + cp.twin + "' is not a control point");
    if (const YAML::Node vtr = root["vtr"]) c.vtr = Vtr(vtr, names);
    for (const std::string& initial_name : c.initial_control_point)
      if (!names.count(initial_name))
        Fail(initial, "initial_control_points", "'" + initial_name + "' is not a control point");
    return c;
  }

};

}  // namespace

TpoConfig LoadTpoConfig(const std::filesystem::path& path) { return TpoReader(path).Read(); }

}  // namespace marionette
